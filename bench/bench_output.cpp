// Output-side costs of a light curve: photometry per epoch, progress ticks, streaming the
// CSV/JSON rows, the PNG plot. Prints figures; optional argv[1]: folder to keep the files in.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_flags.hpp"
#include "dynamics/core/progress.hpp"
#include "renderer/photometry/band.hpp"
#include "renderer/photometry/magnitude.hpp"
#include "server/output/lightcurve_writer.hpp"
#include "server/plots/plots_module.hpp"

using namespace glint;
using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

long rss_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

server::LightCurveRow row(std::uint64_t i, const render::Band& v, const render::Band& r) {
  server::LightCurveRow x;
  x.index = i;
  x.t_s = 5.0 * static_cast<double>(i);
  x.epoch = parse_iso8601_utc("2005-04-20T03:00:00Z") + x.t_s;
  x.phase_angle_deg = 30.0 + 1e-3 * static_cast<double>(i);
  x.range_m = 3.7e7 + 10.0 * static_cast<double>(i);
  x.az_deg = 170.0;
  x.el_deg = 40.0;
  x.airmass = 1.0 / std::sin(40.0 * M_PI / 180.0);
  x.sun_dir_body = {0.6, 0.8, 0.0};
  x.obs_dir_body = {std::cos(0.01 * static_cast<double>(i)), std::sin(0.01 * static_cast<double>(i)), 0.0};
  x.q_BN = {std::cos(0.002 * static_cast<double>(i)), 0.0, 0.0, std::sin(0.002 * static_cast<double>(i))};
  for (const render::Band* b : {&v, &r}) {
    render::PhotometryInput in;
    in.intensity_m2 = 0.5 + 0.3 * std::sin(2 * M_PI * x.t_s / 420.0);
    in.intensity_sigma_m2 = 0.002;
    in.range_m = x.range_m;
    in.airmass = x.airmass;
    auto m = render::apparent_magnitude(*b, in);
    server::BandSample s{m->mag, m->sigma_mag, in.intensity_m2, in.intensity_sigma_m2, m->extinction_mag};
    x.bands.push_back(s);
  }
  return x;
}
}  // namespace

static int run(int argc, char** argv) {
  namespace fs = std::filesystem;
  const std::string dir = argc > 1 ? argv[1] : (fs::temp_directory_path() / "glint_bench_output").string();
  auto bands = render::load_bands(GLINT_ASSETS_DIR);
  const auto& v = render::find_band(bands, "V");
  const auto& r = render::find_band(bands, "R");

  {  // photometry
    render::PhotometryInput in;
    in.intensity_m2 = 0.4;
    in.range_m = 3.7e7;
    in.airmass = 1.3;
    const int n = 2'000'000;
    double sink = 0;
    auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) {
      in.intensity_m2 = 0.4 + 1e-9 * i;
      sink += render::apparent_magnitude(v, in)->mag;
    }
    std::printf("photometry: %.1f ns per apparent_magnitude (checksum %.3f)\n", seconds_since(t0) / n * 1e9,
                sink / n);
  }
  {  // progress ticks, lines mode to /dev/null
    std::FILE* null = std::fopen("/dev/null", "w");
    for (int threads : {1, 2}) {
      Progress::Options o;
      o.mode = Progress::Mode::lines;
      const std::uint64_t per = 5'000'000;
      Progress p("bench", per * threads, o, null);
      auto t0 = Clock::now();
      std::vector<std::thread> ts;
      for (int t = 0; t < threads; ++t)
        ts.emplace_back([&] {
          for (std::uint64_t i = 0; i < per; ++i) p.tick();
        });
      for (auto& t : ts) t.join();
      std::printf("progress: %.1f ns per tick with %d thread(s)\n", seconds_since(t0) / per * 1e9, threads);
    }
    std::fclose(null);
  }
  for (std::uint64_t n : {10'000ull, 100'000ull}) {  // streaming writers
    const long rss0 = rss_kb();
    server::LightCurveWriterOptions o;
    o.out_dir = dir;
    o.collect_plot_series = false;
    server::LightCurveWriter w({{"V", "R"}, {}}, o);
    auto t0 = Clock::now();
    for (std::uint64_t i = 0; i < n; ++i) w.push(row(i, v, r));
    w.finish(server::make_run_metadata({}));
    const double s = seconds_since(t0);
    std::printf("writer: %llu rows (CSV+JSON, 2 bands) in %.3f s = %.0f rows/s, %.1f MB CSV, RSS growth %ld kB\n",
                static_cast<unsigned long long>(n), s, static_cast<double>(n) / s,
                static_cast<double>(fs::file_size(w.csv_path())) / 1e6, rss_kb() - rss0);
  }
  for (std::uint64_t n : {720ull, 10'000ull}) {  // plot
    server::PlotSeries p;
    p.title = "bench: synthetic tumbler";
    p.start_utc = "2005-04-20T03:00:00Z";
    p.bands = {"V", "R"};
    p.mag.resize(2);
    for (std::uint64_t i = 0; i < n; ++i) {
      double t = 3600.0 * static_cast<double>(i) / static_cast<double>(n);
      p.t_s.push_back(t);
      std::uint32_t f = (t > 1500 && t < 1800) ? server::kFlagUmbra : 0u;
      if (t < 200) f |= server::kFlagDaylight;
      p.flags.push_back(f);
      double m = 11 + std::sin(2 * M_PI * t / 420.0);
      p.mag[0].push_back((f & server::kUnobservableFlags) ? NAN : m);
      p.mag[1].push_back((f & server::kUnobservableFlags) ? NAN : m - 0.4);
    }
    auto t0 = Clock::now();
    server::plots().write_lightcurve_png(p, dir + "/lightcurve_" + std::to_string(n) + ".png", {});
    std::printf("plot: %llu epochs rendered and written in %.3f s\n", static_cast<unsigned long long>(n),
                seconds_since(t0));
  }
  if (argc <= 1) fs::remove_all(dir);
  return 0;
}

int main(int argc, char** argv) {
  return glint::bench::guarded_main(argv[0], [&] { return run(argc, argv); });
}
