#include "server/plots/plot_lightcurve.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dynamics/core/error.hpp"
#include "renderer/film/image_io.hpp"
#include "server/output/lightcurve_row.hpp"

namespace glint::server {

namespace {
const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kWhite(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

struct Span {
  std::uint32_t mask;
  const char* label;
  cv::Scalar colour;  // BGR
};
// Drawn in this order, each blended over the previous ones.
const Span kSpans[] = {
    {kFlagDaylight, "daylight", cv::Scalar(150, 225, 255)},
    {kFlagBelowHorizon | kFlagBelowMinElevation, "below horizon / min. elevation", cv::Scalar(120, 170, 200)},
    {kFlagPenumbra, "penumbra", cv::Scalar(205, 205, 205)},
    {kFlagUmbra, "umbra", cv::Scalar(120, 120, 120)},
};

std::string tick_text(double v, double step) {
  int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 6), v == 0 ? 0.0 : v);
  return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale, int thickness = 1,
          const cv::Scalar& colour = kBlack) {
  cv::putText(img, s, p, kFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Size text_size(const std::string& s, double scale, int thickness = 1) {
  int base = 0;
  return cv::getTextSize(s, kFont, scale, thickness, &base);
}
}  // namespace

int PlotFrame::x(double t) const {
  return area.x + static_cast<int>(std::lround((t - t0_s) / (t1_s - t0_s) * area.width));
}
int PlotFrame::y(double mag) const {
  return area.y + static_cast<int>(std::lround((mag - mag_top) / (mag_bottom - mag_top) * area.height));
}

cv::Scalar band_colour(const std::string& b) {
  if (b == "U") return {200, 0, 140};
  if (b == "B") return {220, 80, 0};
  if (b == "V") return {40, 150, 0};
  if (b == "R") return {0, 0, 210};
  if (b == "I") return {0, 0, 110};
  if (b == "g") return {150, 150, 0};
  if (b == "r") return {0, 120, 255};
  if (b == "i") return {30, 60, 140};
  if (b == "z") return {90, 90, 90};
  if (b == "clear") return {0, 0, 0};
  return {160, 0, 160};
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return ticks;
}

PlotImage render_lightcurve_plot(const PlotSeries& s, const PlotOptions& opt) {
  const std::size_t n = s.t_s.size();
  if (s.mag.size() != s.bands.size() || s.flags.size() != n)
    throw InternalError("render_lightcurve_plot: series sizes disagree");
  for (const auto& m : s.mag)
    if (m.size() != n) throw InternalError("render_lightcurve_plot: series sizes disagree");
  if (opt.width < 400 || opt.height < 300) throw InternalError("render_lightcurve_plot: image too small");

  PlotImage out;
  out.image = cv::Mat(opt.height, opt.width, CV_8UC3, kWhite);
  cv::Mat& img = out.image;
  PlotFrame& f = out.frame;
  f.area = cv::Rect(95, 60, opt.width - 95 - 30, opt.height - 60 - 110);

  // Axis ranges.
  f.t0_s = n ? s.t_s.front() : 0.0;
  f.t1_s = n ? s.t_s.back() : 1.0;
  if (!(f.t1_s > f.t0_s)) f.t1_s = f.t0_s + 1.0;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& m : s.mag)
    for (double v : m)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  const bool any = std::isfinite(lo);
  if (!any) lo = 0.0, hi = 1.0;
  if (hi - lo < 0.1) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.05, hi = mid + 0.05;
  }
  const double pad = 0.06 * (hi - lo);
  f.mag_top = lo - pad;  // bright up: the smallest magnitude at the top
  f.mag_bottom = hi + pad;

  std::string unit = opt.time_unit;
  const double span = f.t1_s - f.t0_s;
  if (unit == "auto") unit = span > 3 * 3600.0 ? "h" : span > 600.0 ? "min" : "s";
  const double unit_s = unit == "h" ? 3600.0 : unit == "min" ? 60.0 : 1.0;
  if (unit != "s" && unit != "min" && unit != "h")
    throw InternalError("render_lightcurve_plot: time_unit must be auto, s, min or h");

  // Shaded spans: each epoch covers half the gap to its neighbours.
  auto edge = [&](std::size_t i, bool left) {
    if (n == 1) return left ? f.t0_s : f.t1_s;
    if (left) return i == 0 ? s.t_s[0] : 0.5 * (s.t_s[i - 1] + s.t_s[i]);
    return i + 1 == n ? s.t_s[n - 1] : 0.5 * (s.t_s[i] + s.t_s[i + 1]);
  };
  std::vector<const Span*> present;
  for (const Span& sp : kSpans) {
    cv::Mat layer = img.clone();
    bool drawn = false;
    for (std::size_t i = 0; i < n;) {
      if (!(s.flags[i] & sp.mask)) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < n && (s.flags[j + 1] & sp.mask)) ++j;
      int x0 = std::max(f.area.x, f.x(edge(i, true))), x1 = std::min(f.area.br().x, f.x(edge(j, false)));
      cv::rectangle(layer, cv::Point(x0, f.area.y), cv::Point(std::max(x1, x0 + 1), f.area.br().y), sp.colour,
                    cv::FILLED);
      drawn = true;
      i = j + 1;
    }
    if (drawn) {
      cv::addWeighted(layer, 0.55, img, 0.45, 0.0, img);
      present.push_back(&sp);
    }
  }

  // Grid and ticks.
  const auto tt = nice_ticks(f.t0_s / unit_s, f.t1_s / unit_s, 10);
  const auto mt = nice_ticks(f.mag_top, f.mag_bottom, 8);
  for (double v : tt) {
    int x = f.x(v * unit_s);
    cv::line(img, {x, f.area.y}, {x, f.area.br().y}, kGrid, 1);
    cv::line(img, {x, f.area.br().y}, {x, f.area.br().y + 6}, kBlack, 1);
    std::string t = tick_text(v, tt.size() > 1 ? tt[1] - tt[0] : 1.0);
    auto sz = text_size(t, 0.5);
    text(img, t, {x - sz.width / 2, f.area.br().y + 24}, 0.5);
  }
  for (double v : mt) {
    int y = f.y(v);
    cv::line(img, {f.area.x, y}, {f.area.br().x, y}, kGrid, 1);
    cv::line(img, {f.area.x - 6, y}, {f.area.x, y}, kBlack, 1);
    std::string t = tick_text(v, mt.size() > 1 ? mt[1] - mt[0] : 1.0);
    auto sz = text_size(t, 0.5);
    text(img, t, {f.area.x - 10 - sz.width, y + sz.height / 2}, 0.5);
  }

  // Curves: polylines broken where there is no magnitude; isolated points as dots.
  cv::Mat clip = img(f.area);
  const cv::Point off(-f.area.x, -f.area.y);
  for (std::size_t b = 0; b < s.bands.size(); ++b) {
    const cv::Scalar c = band_colour(s.bands[b]);
    const auto& m = s.mag[b];
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(m[i])) continue;
      cv::Point p(f.x(s.t_s[i]), f.y(m[i]));
      const bool prev = i > 0 && std::isfinite(m[i - 1]);
      const bool next = i + 1 < n && std::isfinite(m[i + 1]);
      if (next) cv::line(clip, p + off, cv::Point(f.x(s.t_s[i + 1]), f.y(m[i + 1])) + off, c, 2, cv::LINE_AA);
      if (!prev && !next) cv::circle(clip, p + off, 3, c, cv::FILLED, cv::LINE_AA);
    }
  }
  cv::rectangle(img, f.area, kBlack, 1);
  if (!any) {
    const std::string t = "no observable epochs";
    auto sz = text_size(t, 0.8, 2);
    text(img, t, {f.area.x + (f.area.width - sz.width) / 2, f.area.y + f.area.height / 2}, 0.8, 2,
         cv::Scalar(60, 60, 60));
  }

  // Labels and title.
  std::string xl = std::string("time since start [") + unit + "]";
  if (!s.start_utc.empty()) xl += "   (start " + s.start_utc + ")";
  auto xs = text_size(xl, 0.6);
  text(img, xl, {f.area.x + (f.area.width - xs.width) / 2, f.area.br().y + 52}, 0.6);
  {
    const std::string yl = "apparent magnitude (bright up)";
    auto ys = text_size(yl, 0.6);
    cv::Mat label(ys.height + 10, ys.width + 4, CV_8UC3, kWhite);
    text(label, yl, {2, ys.height + 2}, 0.6);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    int y0 = std::max(0, f.area.y + (f.area.height - rotated.rows) / 2);
    int x0 = 12;
    if (y0 + rotated.rows <= img.rows) rotated.copyTo(img(cv::Rect(x0, y0, rotated.cols, rotated.rows)));
  }
  const std::string title = s.title.empty() ? "Glint light curve" : s.title;
  auto ts = text_size(title, 0.8, 2);
  text(img, title, {(opt.width - ts.width) / 2, 38}, 0.8, 2);

  // Legend below the axis label: bands, then shaded spans present.
  int lx = f.area.x, ly = opt.height - 22;
  for (const auto& b : s.bands) {
    cv::line(img, {lx, ly - 5}, {lx + 28, ly - 5}, band_colour(b), 3, cv::LINE_AA);
    text(img, b, {lx + 34, ly}, 0.55);
    lx += 34 + text_size(b, 0.55).width + 24;
  }
  for (const Span* sp : present) {
    cv::Mat swatch = img(cv::Rect(lx, ly - 14, 22, 14));
    cv::Mat fill(swatch.size(), CV_8UC3, sp->colour);
    cv::addWeighted(fill, 0.55, swatch, 0.45, 0.0, swatch);
    cv::rectangle(img, cv::Rect(lx, ly - 14, 22, 14), kBlack, 1);
    text(img, sp->label, {lx + 28, ly}, 0.5);
    lx += 28 + text_size(sp->label, 0.5).width + 22;
  }
  return out;
}

void write_lightcurve_png(const PlotSeries& series, const std::string& path, const PlotOptions& options) {
  PlotImage p = render_lightcurve_plot(series, options);
  GLINT_CHECK(p.image.type() == CV_8UC3 && p.image.isContinuous(), "write_lightcurve_png: expected a continuous BGR image");
  render::write_png(path, p.image.cols, p.image.rows, 3, p.image.data);
}

}  // namespace glint::server
