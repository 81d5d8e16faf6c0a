#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "dynamics/core/error.hpp"
#include "server/output/lightcurve_row.hpp"
#include "server/plots/plot_lightcurve.hpp"

using namespace glint::server;

namespace {
// One hour at 5 s cadence of a tumbler (7 min period) in V and R, with an umbra span, a
// penumbra ramp and a below-horizon tail: what the GOES demo looks like.
PlotSeries synthetic() {
  PlotSeries s;
  s.title = "synthetic tumbler, V and R";
  s.start_utc = "2005-04-20T03:00:00Z";
  s.bands = {"V", "R"};
  s.mag.resize(2);
  for (int i = 0; i <= 720; ++i) {
    double t = 5.0 * i;
    std::uint32_t f = 0;
    if (t >= 1500 && t < 1800) f |= kFlagUmbra;
    if ((t >= 1400 && t < 1500) || (t >= 1800 && t < 1900)) f |= kFlagPenumbra;
    if (t >= 3300) f |= kFlagBelowHorizon;
    double base = 11.0 + 1.2 * std::sin(2 * M_PI * t / 420.0) + 0.4 * std::sin(2 * M_PI * t / 97.0);
    double glint = -2.5 * std::exp(-std::pow((std::fmod(t, 420.0) - 200.0) / 8.0, 2));
    double nu = (f & kFlagPenumbra) ? (t < 1500 ? (1500 - t) / 100 : (t - 1800) / 100) : 1.0;
    bool unobs = f & (kFlagUmbra | kFlagBelowHorizon);
    double m = base + glint - 2.5 * std::log10(std::max(nu, 1e-3));
    s.t_s.push_back(t);
    s.flags.push_back(f);
    s.mag[0].push_back(unobs ? NAN : m);
    s.mag[1].push_back(unobs ? NAN : m - 0.45);
  }
  return s;
}
}  // namespace

TEST_CASE("Nice ticks use 1-2-5 steps and cover the range", "[plot]") {
  auto t = nice_ticks(0, 60, 10);
  REQUIRE(t.size() == 7);  // raw step 6 -> 10 (the next 1-2-5 step up)
  CHECK(t.front() == 0);
  CHECK(t.back() == Approx(60));
  t = nice_ticks(9.3, 13.1, 8);  // step 0.5
  CHECK(t.front() == Approx(9.5));
  CHECK(t[1] - t[0] == Approx(0.5));
}

TEST_CASE("Light-curve plot: bright up, curves in band colours, shaded umbra", "[plot]") {
  PlotSeries s = synthetic();
  PlotImage p = render_lightcurve_plot(s);
  REQUIRE(p.image.cols == 1200);
  REQUIRE(p.image.rows == 700);
  const PlotFrame& f = p.frame;
  CHECK(f.y(10.0) < f.y(12.0));  // brighter (smaller) magnitudes higher up
  CHECK(f.mag_top < f.mag_bottom);
  // The V curve passes through its data points in the V colour (BGR 40,150,0), within the
  // 2-px line width: look for it in a 5x5 window around an epoch well away from others.
  auto near_colour = [&](int i, int band, cv::Scalar c) {
    cv::Point q(f.x(s.t_s[i]), f.y(s.mag[band][i]));
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        cv::Vec3b px = p.image.at<cv::Vec3b>(q.y + dy, q.x + dx);
        if (std::abs(px[0] - c[0]) < 40 && std::abs(px[1] - c[1]) < 40 && std::abs(px[2] - c[2]) < 40) return true;
      }
    return false;
  };
  const std::string path = (std::filesystem::temp_directory_path() / "glint_test_lightcurve.png").string();
  write_lightcurve_png(s, path);
  CHECK(near_colour(100, 0, band_colour("V")));  // t = 500 s, away from glints
  CHECK(near_colour(610, 1, band_colour("R")));
  // Umbra span (t 1500-1800 s) is shaded grey in the middle of the plotting area.
  cv::Vec3b mid = p.image.at<cv::Vec3b>(f.area.y + f.area.height / 2, f.x(1650.0));
  CHECK(mid[0] < 200);
  CHECK(std::abs(mid[0] - mid[2]) < 10);  // grey
  // Outside the spans the background stays white.
  cv::Vec3b bg = p.image.at<cv::Vec3b>(f.area.y + 3, f.x(700.0) + 3);
  CHECK((bg[0] > 200 && bg[1] > 200 && bg[2] > 200));

  cv::Mat back = cv::imread(path);
  REQUIRE(!back.empty());
  CHECK(cv::norm(back, p.image, cv::NORM_INF) == 0);  // PNG is lossless
  if (!std::getenv("GLINT_KEEP_PLOT")) std::filesystem::remove(path);
}

TEST_CASE("A plot with no observable epoch still draws", "[plot]") {
  PlotSeries s;
  s.bands = {"V"};
  s.mag = {{NAN, NAN}};
  s.t_s = {0, 10};
  s.flags = {kFlagDaylight, kFlagDaylight};
  PlotImage p = render_lightcurve_plot(s);
  CHECK(p.image.cols == 1200);
  s.flags.pop_back();
  CHECK_THROWS_AS(render_lightcurve_plot(s), glint::InternalError);
}
