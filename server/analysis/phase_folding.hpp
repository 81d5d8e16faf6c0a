#pragma once
// Period searches by folding, robust for non-sinusoidal curves and sparse sampling
// (thesis §6.1: "minimum dispersion phase-folding").
//  * PDM (Stellingwerf 1978): theta = pooled variance within phase bins / total variance.
//  * String length (Lafler & Kinman 1965): sum of squared steps between phase-sorted samples
//    over the total sum of squares.
// Both are minimised over periods uniform in frequency between p_min and p_max.
#include <vector>

#include "server/analysis/time_series.hpp"

namespace glint::analysis {

struct FoldSearch {
  std::vector<double> period_s;
  std::vector<double> statistic;  ///< theta (PDM) or Lafler-Kinman Theta; lower is better
  double best_period_s = 0.0;
  double best_statistic = 0.0;
};

struct FoldOptions {
  double p_min_s = 0.0, p_max_s = 0.0;  ///< required, 0 < p_min < p_max
  std::size_t count = 2000;             ///< trial periods
  int bins = 10;                        ///< PDM phase bins
};

FoldSearch pdm_search(const TimeSeries& series, const FoldOptions& options);
FoldSearch string_length_search(const TimeSeries& series, const FoldOptions& options);

/// PDM theta at one period.
double pdm_theta(const TimeSeries& series, double period_s, int bins);
/// Phase in [0, 1) of every sample for `period_s` (origin at the first sample).
std::vector<double> fold_phases(const TimeSeries& series, double period_s);

}  // namespace glint::analysis
