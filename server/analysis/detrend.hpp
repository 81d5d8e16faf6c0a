#pragma once
// Low-order polynomial detrending in time: removes the slow phase-angle trend of a light
// curve (thesis §6.1.2, Fig. 6.3: the trend makes a spurious low-frequency peak beside f_psi).
// Order 0 removes the (weighted) mean only.
#include <vector>

#include "server/analysis/time_series.hpp"

namespace glint::analysis {

struct Trend {
  std::vector<double> coefficients;  ///< of the polynomial in x = (t - t_mid) / (T/2), ascending order
  double t_mid_s = 0.0, half_span_s = 1.0;
  double eval(double t_s) const;
};

/// Weighted least-squares polynomial of `order` (0..5) through the series.
Trend fit_trend(const TimeSeries& series, int order);
/// The series minus its fitted trend.
TimeSeries detrend(const TimeSeries& series, int order, Trend* trend = nullptr);

}  // namespace glint::analysis
