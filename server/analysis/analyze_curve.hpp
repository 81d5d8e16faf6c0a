#pragma once
// The whole frequency analysis of one light curve, as `glint analyze` and every survey curve
// run it: quantity (magnitude or flux) -> polynomial detrend -> prewhitened peaks with the
// iterated multi-frequency fit -> harmonic labels from the true periods when known -> PDM and
// string-length period searches -> ranked (P_phi, P_psi) candidates from the peaks alone.
//
// | option          | default        | meaning                                              |
// |-----------------|----------------|------------------------------------------------------|
// | quantity        | "mag"          | analyse magnitudes or relative flux 10^(-0.4 (m - median)) |
// | detrend_order   | 2              | polynomial order removed first (-1: none, 0: mean)   |
// | peaks           | PeakOptions{}  | estimator, count, grid, FAP threshold                |
// | p_phi_s, p_psi_s| none           | true periods: label every peak a f_phi + b f_psi      |
// | label_order     | 8              | max |a|, |b| of the labels                           |
// | fold            | true           | run PDM and string length around the dominant period |
// | pair_candidates | 5              | (P_phi, P_psi) candidates ranked (0: skip)           |
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "server/analysis/detrend.hpp"
#include "server/analysis/harmonics.hpp"
#include "server/analysis/peaks.hpp"
#include "server/analysis/phase_folding.hpp"

namespace glint::analysis {

struct AnalysisOptions {
  std::string quantity = "mag";
  int detrend_order = 2;
  PeakOptions peaks;
  std::optional<double> p_phi_s, p_psi_s;
  int label_order = 8;
  bool fold = true;
  std::size_t pair_candidates = 5;
  double pair_min_ratio = 1.0;
};

struct LabelledPeak {
  Peak peak;
  std::optional<HarmonicLabel> label;
};

struct CurveAnalysis {
  std::string quantity;
  std::size_t samples = 0;
  double baseline_s = 0.0, cadence_s = 0.0;
  bool even = false;
  TimeSeries series;     ///< the analysed quantity after detrending
  Trend trend;
  PeakResult result;
  std::vector<LabelledPeak> peaks;  ///< ranked by amplitude
  std::optional<Spectrum> fft;      ///< for even sampling
  std::optional<FoldSearch> pdm, string_length;
  std::vector<PeriodPair> pairs;
  bool significant() const { return !peaks.empty() && peaks.front().peak.significant; }
};

/// Label tolerance: half the resolution 1/T, or 3 sigma of the fitted frequency if larger.
double label_tolerance_hz(const CurveAnalysis& a, const Peak& p);

CurveAnalysis analyze_series(const TimeSeries& series, const AnalysisOptions& options);
nlohmann::json to_json(const CurveAnalysis& analysis, bool with_spectra = false);

}  // namespace glint::analysis
