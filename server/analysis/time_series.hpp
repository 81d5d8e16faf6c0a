#pragma once
// The input of every frequency-analysis routine: samples y(t) at arbitrary times, optionally
// with 1-sigma errors. Times are seconds from any origin; frequencies everywhere are in Hz.
#include <vector>

namespace glint::analysis {

struct TimeSeries {
  std::vector<double> t_s;    ///< [s] sample times, strictly increasing
  std::vector<double> y;      ///< the quantity (magnitude or flux), same length
  std::vector<double> sigma;  ///< 1-sigma of y (same length) or empty for equal weights

  std::size_t size() const { return t_s.size(); }
  double baseline_s() const { return t_s.empty() ? 0.0 : t_s.back() - t_s.front(); }
  bool weighted() const { return !sigma.empty(); }
};

/// Median spacing of consecutive samples [s] (0 for fewer than two samples).
double median_cadence_s(const TimeSeries& series);
/// True when every spacing is within 1e-6 relative of the median (FFT applicable).
bool evenly_sampled(const TimeSeries& series);
/// Throws InputError (code "invalid_series", where `where`) unless the times are finite and
/// strictly increasing, y finite, and sigma empty or positive and finite, all of one length.
void check_series(const TimeSeries& series, const char* where);

}  // namespace glint::analysis
