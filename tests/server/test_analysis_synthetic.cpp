// Frequency analysis on synthetic light curves whose frequencies are known by construction.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "dynamics/core/error.hpp"
#include "server/analysis/analyze_curve.hpp"
#include "server/analysis/detrend.hpp"
#include "server/analysis/fourier_fit.hpp"
#include "server/analysis/harmonics.hpp"
#include "server/analysis/peaks.hpp"
#include "server/analysis/phase_folding.hpp"

using namespace glint::analysis;

namespace {
constexpr double kTwoPi = 2.0 * M_PI;
// GOES-like tumbler of the thesis Fig. 6.2: P_phi = 7.04 min, P_psi = 25.83 min.
const double f_phi = 1.0 / (7.04 * 60.0), f_psi = 1.0 / (25.83 * 60.0);

struct Component {
  double f_hz, amplitude, phase;
};

// 10 s cadence over `hours`, a gap from 40% to 55% of the span, Gaussian noise.
TimeSeries synth(const std::vector<Component>& comps, double noise, double hours = 2.0, bool gap = true,
                 unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  TimeSeries s;
  const double span = hours * 3600.0;
  for (double t = 0.0; t <= span; t += 10.0) {
    if (gap && t > 0.40 * span && t < 0.55 * span) continue;
    double y = 12.0 + 2e-5 * t;  // a slow trend, as the phase angle gives
    for (const auto& c : comps) y += c.amplitude * std::sin(kTwoPi * c.f_hz * t + c.phase);
    s.t_s.push_back(t);
    s.y.push_back(y + noise * n01(rng));
  }
  return s;
}
}  // namespace

TEST_CASE("prewhitening recovers tumbling harmonics within the resolution and labels them", "[analysis]") {
  const std::vector<Component> comps = {{2 * f_phi, 0.40, 0.3}, {4 * f_phi, 0.25, 1.1}, {f_phi + f_psi, 0.15, 2.0}};
  const TimeSeries s = synth(comps, 0.03);
  AnalysisOptions o;
  o.p_phi_s = 1.0 / f_phi;
  o.p_psi_s = 1.0 / f_psi;
  const CurveAnalysis a = analyze_series(s, o);
  REQUIRE(a.peaks.size() >= 3);
  const char* want[] = {"2f_phi", "4f_phi", "f_phi+f_psi"};
  for (int i = 0; i < 3; ++i) {
    const auto& p = a.peaks[i];
    INFO("rank " << i << " f=" << p.peak.frequency_hz << " sigma=" << p.peak.frequency_sigma_hz);
    CHECK(std::abs(p.peak.frequency_hz - comps[i].f_hz) < 0.2 / s.baseline_s());
    // The fitted sigma is honest: the error is within 4 sigma.
    CHECK(std::abs(p.peak.frequency_hz - comps[i].f_hz) < 4.0 * p.peak.frequency_sigma_hz);
    CHECK(p.peak.amplitude == Approx(comps[i].amplitude).margin(0.02));
    CHECK(p.peak.significant);
    REQUIRE(p.label);
    CHECK(p.label->text() == want[i]);
    CHECK(p.label->matched);
  }
}

TEST_CASE("the FFT estimator finds the same peaks on even sampling", "[analysis]") {
  const std::vector<Component> comps = {{2 * f_phi, 0.40, 0.3}, {f_psi, 0.2, 0.5}};
  const TimeSeries s = synth(comps, 0.02, 1.0, false);
  PeakOptions po;
  po.estimator = Estimator::fft;
  const PeakResult r = extract_peaks(detrend(s, 1), po);
  REQUIRE(r.peaks.size() >= 2);
  CHECK(std::abs(r.peaks[0].frequency_hz - comps[0].f_hz) < 0.2 / s.baseline_s());
  CHECK(std::abs(r.peaks[1].frequency_hz - comps[1].f_hz) < 0.3 / s.baseline_s());
  SECTION("and refuses uneven sampling") {
    const TimeSeries g = synth(comps, 0.02, 1.0, true);
    CHECK_THROWS_AS(extract_peaks(g, po), glint::InputError);
  }
}

TEST_CASE("a glint train gives harmonics of its repetition frequency only", "[analysis]") {
  // Narrow specular flashes (width ~P/40) twice per precession period on a diffuse sinusoid.
  TimeSeries s;
  const double P = 1.0 / f_phi;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  for (double t = 0.0; t <= 7200.0; t += 10.0) {
    const double ph = std::fmod(t, P) / P;
    double y = 12.0 + 0.2 * std::sin(kTwoPi * t / P);
    for (double c : {0.2, 0.7}) y -= 1.5 * std::exp(-0.5 * std::pow((ph - c) / 0.025, 2));
    s.t_s.push_back(t);
    s.y.push_back(y + 0.02 * n01(rng));
  }
  AnalysisOptions o;
  o.peaks.max_peaks = 6;
  o.p_phi_s = P;
  o.p_psi_s = 1.0 / f_psi;
  const CurveAnalysis a = analyze_series(s, o);
  REQUIRE(a.peaks.size() >= 4);
  for (const auto& p : a.peaks) {
    if (!p.peak.significant) continue;
    // Multiples of f_phi only (a narrow flash has high harmonics, beyond the |a| <= 8 labels).
    const double n = std::round(p.peak.frequency_hz / f_phi);
    INFO("f=" << p.peak.frequency_hz << " = " << p.peak.frequency_hz / f_phi << " f_phi");
    CHECK(n >= 1.0);
    CHECK(std::abs(p.peak.frequency_hz - n * f_phi) < 0.5 / 7200.0);
    if (n <= 8) CHECK(p.label->text() == (n == 1 ? std::string("f_phi") : std::to_string(int(n)) + "f_phi"));
  }
}

TEST_CASE("PDM finds the full period of a two-humped curve where the periodogram peaks at twice the frequency", "[analysis]") {
  TimeSeries s;
  const double P = 900.0;
  for (double t = 0.0; t <= 3 * 3600.0; t += 10.0) {
    const double ph = std::fmod(t, P) / P;
    // Two unequal humps: the second harmonic dominates, the fundamental is weak.
    s.t_s.push_back(t);
    s.y.push_back(std::exp(-0.5 * std::pow((ph - 0.25) / 0.07, 2)) + 0.6 * std::exp(-0.5 * std::pow((ph - 0.75) / 0.10, 2)));
  }
  const PeakResult r = extract_peaks(s);
  REQUIRE(!r.peaks.empty());
  CHECK(std::abs(r.peaks[0].frequency_hz - 2.0 / P) < 0.2 / s.baseline_s());
  FoldOptions fo;
  fo.p_min_s = 300.0;
  fo.p_max_s = 2000.0;
  fo.count = 3000;
  fo.bins = 20;
  const FoldSearch pdm = pdm_search(s, fo);
  CHECK(pdm.best_period_s == Approx(P).epsilon(0.005));
  CHECK(pdm.best_statistic < 0.1);
  CHECK(pdm_theta(s, P / 2.0, 20) > 2.0 * pdm.best_statistic);  // folding on half the period mixes the humps
  const FoldSearch sl = string_length_search(s, fo);
  CHECK(sl.best_period_s == Approx(P).epsilon(0.005));
}

TEST_CASE("the fitted frequency sigma agrees with the Montgomery & O'Donoghue closed form", "[analysis]") {
  // sigma_f = sqrt(6/N) sigma_noise / (pi A T) for one sinusoid in white noise.
  const double A = 0.1, noise = 0.05, f = 3.1e-3;
  const TimeSeries s = synth({{f, A, 0.2}}, noise, 1.0, false, 11);
  const SinusoidFit fit = fit_sinusoids(detrend(s, 1), {f * 1.002});
  REQUIRE(fit.terms.size() == 1);
  const double expect = std::sqrt(6.0 / s.size()) * noise / (M_PI * A * s.baseline_s());
  CHECK(fit.terms[0].frequency_sigma_hz == Approx(expect).epsilon(0.15));
  CHECK(fit.terms[0].amplitude_sigma == Approx(std::sqrt(2.0 / s.size()) * noise).epsilon(0.15));
  CHECK(fit.converged);
}

TEST_CASE("harmonic labels prefer the lowest order within the tolerance", "[analysis]") {
  const double tol = 1e-5;
  CHECK(label_frequency(2 * f_phi, f_phi, f_psi, tol).text() == "2f_phi");
  CHECK(label_frequency(f_phi - f_psi, f_phi, f_psi, tol).text() == "f_phi-f_psi");
  CHECK(label_frequency(2 * f_psi + 1e-7, f_phi, f_psi, tol).text() == "2f_psi");
  const HarmonicLabel far = label_frequency(0.3, f_phi, f_psi, tol);
  CHECK_FALSE(far.matched);
  CHECK(std::abs(far.residual_hz) > tol);
}

TEST_CASE("the inverse ranks the true (P_phi, P_psi) among the candidates that explain every peak", "[analysis]") {
  const std::vector<double> peaks = {2 * f_phi, 4 * f_phi, f_phi + f_psi, f_psi};
  PeriodPairOptions o;
  o.tolerance_hz = 0.5 / 3600.0 / 4.0;
  o.max_candidates = 10;
  o.fourier_order = 0;
  o.dominant_prior = {{"2f_phi", 0.6}, {"4f_phi", 0.3}};
  const auto c = rank_period_pairs(peaks, TimeSeries{}, o);
  REQUIRE(!c.empty());
  CHECK(c[0].explained == 4);
  bool found = false;
  for (std::size_t i = 0; i < std::min<std::size_t>(c.size(), 3); ++i)
    if (std::abs(c[i].p_phi_s * f_phi - 1.0) < 1e-3 && std::abs(c[i].p_psi_s * f_psi - 1.0) < 1e-3) found = true;
  CHECK(found);
}

TEST_CASE("degenerate curves: constant gives no significant peak, two points are an input error", "[analysis]") {
  TimeSeries c;
  for (int i = 0; i < 100; ++i) {
    c.t_s.push_back(10.0 * i);
    c.y.push_back(12.0);
  }
  const CurveAnalysis a = analyze_series(c, AnalysisOptions{});
  CHECK_FALSE(a.significant());
  CHECK(to_json(a)["note"] == "no significant peak");
  TimeSeries two{{0.0, 10.0}, {12.0, 12.5}, {}};
  CHECK_THROWS_AS(analyze_series(two, AnalysisOptions{}), glint::InputError);
  TimeSeries bad = c;
  bad.y[5] = std::nan("");
  CHECK_THROWS_AS(analyze_series(bad, AnalysisOptions{}), glint::InputError);
  TimeSeries noise;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  for (int i = 0; i < 360; ++i) {
    noise.t_s.push_back(10.0 * i);
    noise.y.push_back(n01(rng));
  }
  CHECK_FALSE(analyze_series(noise, AnalysisOptions{}).significant());
}

TEST_CASE("detrending removes a polynomial exactly", "[analysis]") {
  TimeSeries s;
  for (int i = 0; i < 50; ++i) {
    const double t = 100.0 + 7.0 * i;
    s.t_s.push_back(t);
    s.y.push_back(3.0 - 1e-3 * t + 2e-6 * t * t);
  }
  const TimeSeries d = detrend(s, 2);
  for (double v : d.y) CHECK(std::abs(v) < 1e-10);
}

TEST_CASE("no peak is reported below one cycle per baseline, however the fit wanders", "[analysis]") {
  // A partial cycle over the window is trend, not a period. The GLS grid starts at 1/T, but
  // the iterated fit once moved such an edge pick to 0.08/T with a 63-mag amplitude (a 1-h
  // GOES 8 survey curve). Slow terms at a few fractions of a cycle, with and without gaps.
  for (double slow_cycles : {0.2, 0.4, 0.6, 0.8})
    for (bool gap : {false, true}) {
      const double hours = 1.0, T_nominal = hours * 3600.0;
      const std::vector<Component> comps = {{2 * f_phi, 0.5, 0.3}, {slow_cycles / T_nominal, 2.0, 1.0}};
      const TimeSeries s = synth(comps, 0.02, hours, gap);
      PeakOptions o;
      o.stop_at_insignificant = false;
      const PeakResult r = extract_peaks(s, o);
      REQUIRE(!r.peaks.empty());
      // The periodic term is still found, at its frequency and amplitude.
      const bool found = std::any_of(r.peaks.begin(), r.peaks.end(), [&](const Peak& p) {
        return std::abs(p.frequency_hz - 2 * f_phi) < 0.2 / s.baseline_s() && std::abs(p.amplitude - 0.5) < 0.05;
      });
      CHECK(found);
      for (const auto& p : r.peaks) {
        INFO("slow " << slow_cycles << " cycles, gap " << gap << ": peak at " << p.frequency_hz * s.baseline_s()
                     << " cycles per baseline, amplitude " << p.amplitude);
        CHECK(p.frequency_hz >= 0.98 / s.baseline_s());
      }
    }
}
