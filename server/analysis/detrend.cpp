#include "server/analysis/detrend.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "dynamics/core/error.hpp"

namespace glint::analysis {

double Trend::eval(double t_s) const {
  const double x = (t_s - t_mid_s) / half_span_s;
  double v = 0.0;
  for (std::size_t k = coefficients.size(); k-- > 0;) v = v * x + coefficients[k];
  return v;
}

Trend fit_trend(const TimeSeries& s, int order) {
  if (order < 0 || order > 5) throw InputError(ErrorCode::invalid_value, "detrend", "order must be 0..5, got " + std::to_string(order));
  Trend tr;
  const std::size_t n = s.size();
  // With fewer samples than coefficients the fit is undetermined: lower the order.
  const int k = std::min<int>(order, static_cast<int>(n) - 1);
  if (n == 0) return tr;
  tr.t_mid_s = 0.5 * (s.t_s.front() + s.t_s.back());
  tr.half_span_s = std::max(0.5 * s.baseline_s(), 1e-9);
  Eigen::MatrixXd a(n, k + 1);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double w = s.weighted() ? 1.0 / s.sigma[i] : 1.0;
    const double x = (s.t_s[i] - tr.t_mid_s) / tr.half_span_s;
    double p = 1.0;
    for (int j = 0; j <= k; ++j, p *= x) a(i, j) = w * p;
    b(i) = w * s.y[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  tr.coefficients.assign(c.data(), c.data() + c.size());
  return tr;
}

TimeSeries detrend(const TimeSeries& s, int order, Trend* trend) {
  Trend tr = fit_trend(s, order);
  TimeSeries out = s;
  for (std::size_t i = 0; i < s.size(); ++i) out.y[i] -= tr.eval(s.t_s[i]);
  if (trend) *trend = std::move(tr);
  return out;
}

}  // namespace glint::analysis
