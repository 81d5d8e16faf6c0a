// Survey benchmark. Prints:
//  1. analysis alone: the survey's per-curve analysis (detrend, GLS, prewhitening of 5 peaks,
//     iterated fit, labels) on 400 synthetic GOES-like curves of 553 epochs (1.53 h at 10 s,
//     glints, noise, a gap) — median of 3 runs, serial and over the cores;
//  2. with a survey file argument: the whole survey (render + analysis + I/O), its split and
//     the peak RSS. Usage: bench_survey [SURVEY.json OUT_DIR [threads]]
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>
#include <vector>

#include "bench/bench_flags.hpp"
#include "server/analysis/analyze_curve.hpp"
#include "server/survey/run_survey.hpp"

using namespace glint;
using Clock = std::chrono::steady_clock;

namespace {

analysis::TimeSeries synthetic_curve(int k) {
  std::mt19937_64 rng(1000 + k);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double f_phi = 1.0 / 422.4, f_psi = 1.0 / 1549.8;
  const double a2 = 0.2 + 0.6 * u(rng), a4 = 0.5 * u(rng), ax = 0.3 * u(rng), ph = 6.28 * u(rng);
  analysis::TimeSeries s;
  for (int i = 0; i <= 552; ++i) {
    const double t = 10.0 * i;
    if (t > 2500 && t < 2700) continue;  // a gap
    double m = 14.0 - 2e-4 * t + a2 * std::sin(2 * M_PI * 2 * f_phi * t + ph) + a4 * std::sin(2 * M_PI * 4 * f_phi * t) +
               ax * std::sin(2 * M_PI * (f_phi + f_psi) * t);
    const double g = std::fmod(t * f_phi + 0.3 * k, 1.0);
    m -= 1.5 * std::exp(-0.5 * std::pow((g - 0.5) / 0.01, 2));  // a glint once per precession
    s.t_s.push_back(t);
    s.y.push_back(m + 0.02 * n01(rng));
    s.sigma.push_back(0.02);
  }
  return s;
}

double cpu_s() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double analyse_all(const std::vector<analysis::TimeSeries>& curves, int threads) {
  analysis::AnalysisOptions o;
  o.peaks.max_peaks = 5;
  o.p_phi_s = 422.4;
  o.p_psi_s = 1549.8;
  o.fold = false;
  o.pair_candidates = 0;
  const auto t0 = Clock::now();
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int w = 0; w < threads; ++w)
    pool.emplace_back([&] {
      for (std::size_t k; (k = next.fetch_add(1)) < curves.size();) analysis::analyze_series(curves[k], o);
    });
  for (auto& t : pool) t.join();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median3(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

static int run(int argc, char** argv) {
  std::vector<analysis::TimeSeries> curves;
  const int n_curves = std::getenv("BENCH_CURVES") ? glint::bench::int_flag("BENCH_CURVES", std::getenv("BENCH_CURVES")) : 400;
  const int repeats = std::getenv("BENCH_REPEATS") ? glint::bench::int_flag("BENCH_REPEATS", std::getenv("BENCH_REPEATS")) : 3;
  for (int k = 0; k < n_curves; ++k) curves.push_back(synthetic_curve(k));
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<double> serial, parallel, cpu;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = cpu_s();
    serial.push_back(analyse_all(curves, 1));
    cpu.push_back(cpu_s() - c0);
    parallel.push_back(analyse_all(curves, cores));
  }
  std::printf("analysis alone, %d curves x %zu samples, 5 peaks each: median of %d %.2f s serial, %.2f s on %d threads\n",
              n_curves, curves[0].size(), repeats, median3(serial), median3(parallel), cores);
  std::printf("  CPU time of the serial run (what a shared machine's wall time hides): median %.2f s\n", median3(cpu));
  if (argc >= 3) {
    const server::SurveySpec spec = server::load_survey_file(argv[1]);
    server::SurveyRunOptions o;
    o.out_dir = argv[2];
    o.assets_dir = GLINT_ASSETS_DIR;
    o.threads = argc >= 4 ? glint::bench::int_flag("threads", argv[3]) : 0;
    o.progress = Progress::Mode::lines;
    std::filesystem::remove_all(o.out_dir);
    const server::SurveyRunReport r = server::run_survey(spec, o);
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("survey %s: %zu curves, %llu epochs, wall %.1f s (%.3f s/curve)\n", argv[1], r.curves,
                static_cast<unsigned long long>(r.epochs), r.wall_s, r.wall_s / std::max<std::size_t>(r.curves, 1));
    std::printf("  summed over workers: setup %.1f s, render %.1f s, analysis %.2f s, I/O %.2f s; peak RSS %.0f MB\n",
                r.setup_s, r.render_s, r.analysis_s, r.io_s, ru.ru_maxrss / 1024.0);
  }
  return 0;
}

int main(int argc, char** argv) {
  return glint::bench::guarded_main(argv[0], [&] { return run(argc, argv); });
}
