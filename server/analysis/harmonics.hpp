#pragma once
// Tumbling harmonics (thesis eq. 6.2): light-curve frequencies are f = a f_phi + b f_psi.
//  * label_frequency: the forward direction, for a curve whose true periods are known — the
//    lowest-order (|a| + |b|) combination with |a|, |b| <= max_order within the tolerance, or
//    else the nearest one, marked unmatched.
//  * rank_period_pairs: the inverse (thesis ch. 7) — from observed peaks alone, the candidate
//    (P_phi, P_psi) pairs that explain them, ranked: most peaks explained, then the
//    survey-derived prior of the dominant peak's label if one is given, then the lowest total
//    harmonic order, then the rms of the eq. 6.3 fit.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "server/analysis/time_series.hpp"

namespace glint::analysis {

struct HarmonicLabel {
  int a = 0, b = 0;
  double frequency_hz = 0.0;  ///< a f_phi + b f_psi
  double residual_hz = 0.0;   ///< observed - labelled
  bool matched = false;       ///< |residual| <= tolerance
  std::string text() const;   ///< "2f_phi", "f_phi+f_psi", "-f_phi+3f_psi", "0"
};

HarmonicLabel label_frequency(double f_hz, double f_phi_hz, double f_psi_hz, double tolerance_hz,
                              int max_order = 8);

struct PeriodPairOptions {
  int hypothesis_order = 4;     ///< |a|, |b| tried when solving for a pair from two peaks
  int max_order = 8;            ///< |a|, |b| allowed when explaining the other peaks
  double tolerance_hz = 0.0;    ///< required (e.g. half the resolution 1/T)
  double min_ratio = 1.0;       ///< P_psi / P_phi lower bound (SAM: 1; eq. 6.5/6.6 tighter)
  double max_ratio = 50.0;
  std::size_t max_candidates = 10;
  int fourier_order = 2;        ///< m of the eq. 6.3 fit used to break ties (0: skip)
  /// Optional prior: probability of each dominant-peak label (from a survey histogram).
  std::map<std::string, double> dominant_prior;
};

struct PeriodPair {
  double p_phi_s = 0.0, p_psi_s = 0.0;
  int explained = 0;        ///< peaks within tolerance of a harmonic
  int total_order = 0;      ///< sum of |a| + |b| over the explained peaks
  double prior = 0.0;       ///< prior of the dominant peak's label (0 without a prior)
  double rms = 0.0;         ///< eq. 6.4 residual of the eq. 6.3 fit (0 if skipped)
  std::vector<HarmonicLabel> labels;  ///< one per input peak
};

/// `peaks_hz` largest first. `series` (may be empty) feeds the eq. 6.3 tie-breaker.
std::vector<PeriodPair> rank_period_pairs(const std::vector<double>& peaks_hz, const TimeSeries& series,
                                          const PeriodPairOptions& options);

}  // namespace glint::analysis
