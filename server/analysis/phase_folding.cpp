#include "server/analysis/phase_folding.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dynamics/core/error.hpp"

namespace glint::analysis {
namespace {

void check(const TimeSeries& s, const FoldOptions& o) {
  if (s.size() < 4) throw InputError(ErrorCode::invalid_value, "phase folding", "needs at least 4 samples");
  if (!(o.p_min_s > 0.0 && o.p_max_s > o.p_min_s))
    throw InputError(ErrorCode::invalid_value, "phase folding", "needs 0 < p_min < p_max");
  if (o.count < 2 || o.bins < 2) throw InputError(ErrorCode::invalid_value, "phase folding", "needs count >= 2 and bins >= 2");
}

double total_ss(const TimeSeries& s) {
  const double mean = std::accumulate(s.y.begin(), s.y.end(), 0.0) / static_cast<double>(s.size());
  double ss = 0.0;
  for (double v : s.y) ss += (v - mean) * (v - mean);
  return ss;
}

template <class Stat>
FoldSearch search(const TimeSeries& s, const FoldOptions& o, Stat&& stat) {
  check(s, o);
  FoldSearch r;
  const double f_hi = 1.0 / o.p_min_s, f_lo = 1.0 / o.p_max_s;
  r.best_statistic = 1e300;
  for (std::size_t k = 0; k < o.count; ++k) {
    const double f = f_lo + (f_hi - f_lo) * static_cast<double>(k) / static_cast<double>(o.count - 1);
    const double p = 1.0 / f, v = stat(p);
    r.period_s.push_back(p);
    r.statistic.push_back(v);
    if (v < r.best_statistic) {
      r.best_statistic = v;
      r.best_period_s = p;
    }
  }
  return r;
}

}  // namespace

std::vector<double> fold_phases(const TimeSeries& s, double period_s) {
  std::vector<double> ph(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = (s.t_s[i] - s.t_s.front()) / period_s;
    ph[i] = x - std::floor(x);
  }
  return ph;
}

double pdm_theta(const TimeSeries& s, double period_s, int bins) {
  const double ss = total_ss(s);
  if (!(ss > 0.0)) return 1.0;
  std::vector<double> sum(bins, 0.0), sum2(bins, 0.0);
  std::vector<std::size_t> n(bins, 0);
  const std::vector<double> ph = fold_phases(s, period_s);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int b = std::min(bins - 1, static_cast<int>(ph[i] * bins));
    sum[b] += s.y[i];
    sum2[b] += s.y[i] * s.y[i];
    ++n[b];
  }
  double within = 0.0;
  std::size_t dof = 0;
  for (int b = 0; b < bins; ++b) {
    if (n[b] < 2) continue;
    within += sum2[b] - sum[b] * sum[b] / static_cast<double>(n[b]);
    dof += n[b] - 1;
  }
  if (dof == 0) return 1.0;
  const double s2_within = within / static_cast<double>(dof);
  const double s2_total = ss / static_cast<double>(s.size() - 1);
  return s2_within / s2_total;
}

FoldSearch pdm_search(const TimeSeries& s, const FoldOptions& o) {
  return search(s, o, [&](double p) { return pdm_theta(s, p, o.bins); });
}

FoldSearch string_length_search(const TimeSeries& s, const FoldOptions& o) {
  const double ss = total_ss(s);
  std::vector<std::size_t> order(s.size());
  return search(s, o, [&](double p) {
    if (!(ss > 0.0)) return 1.0;
    const std::vector<double> ph = fold_phases(s, p);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ph[a] < ph[b]; });
    double len = 0.0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const double d = s.y[order[(i + 1) % order.size()]] - s.y[order[i]];  // wraps phase 1 -> 0
      len += d * d;
    }
    return len / ss;
  });
}

}  // namespace glint::analysis
