#include "server/analysis/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dynamics/core/error.hpp"

namespace glint::analysis {

double median_cadence_s(const TimeSeries& s) {
  if (s.size() < 2) return 0.0;
  std::vector<double> d(s.size() - 1);
  for (std::size_t i = 1; i < s.size(); ++i) d[i - 1] = s.t_s[i] - s.t_s[i - 1];
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

bool evenly_sampled(const TimeSeries& s) {
  const double dt = median_cadence_s(s);
  if (dt <= 0.0) return false;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (std::abs(s.t_s[i] - s.t_s[i - 1] - dt) > 1e-6 * dt) return false;
  return true;
}

void check_series(const TimeSeries& s, const char* where) {
  auto fail = [&](const std::string& m) { throw InputError(ErrorCode::invalid_value, where, m); };
  auto fail_increasing = [&](const std::string& m) { throw InputError(ErrorCode::not_increasing, where, m); };
  if (s.y.size() != s.t_s.size()) fail("times and values differ in length");
  if (!s.sigma.empty() && s.sigma.size() != s.t_s.size()) fail("sigma differs in length from the times");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.t_s[i]) || !std::isfinite(s.y[i]))
      fail("sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(s.t_s[i] > s.t_s[i - 1]))
      fail_increasing("times must increase strictly (sample " + std::to_string(i) + ")");
    if (!s.sigma.empty() && !(s.sigma[i] > 0.0 && std::isfinite(s.sigma[i])))
      fail("sigma of sample " + std::to_string(i) + " must be positive and finite");
  }
}

}  // namespace glint::analysis
