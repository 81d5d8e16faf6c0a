#include "server/analysis/harmonics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <tuple>

#include "dynamics/core/error.hpp"
#include "server/analysis/fourier_fit.hpp"

namespace glint::analysis {
namespace {

std::string term(int c, const char* name, bool first) {
  std::string s;
  if (c < 0) s = "-";
  else if (!first) s = "+";
  if (std::abs(c) != 1) s += std::to_string(std::abs(c));
  return s + name;
}

}  // namespace

std::string HarmonicLabel::text() const {
  if (a == 0 && b == 0) return "0";
  std::string s;
  if (a != 0) s += term(a, "f_phi", true);
  if (b != 0) s += term(b, "f_psi", a == 0);
  return s;
}

HarmonicLabel label_frequency(double f, double f_phi, double f_psi, double tol, int max_order) {
  if (!(f_phi > 0.0) || !(f_psi > 0.0)) throw InputError(ErrorCode::invalid_value, "harmonics", "f_phi and f_psi must be positive");
  HarmonicLabel best, nearest;
  bool have_best = false, have_nearest = false;
  for (int a = -max_order; a <= max_order; ++a)
    for (int b = -max_order; b <= max_order; ++b) {
      const double fab = a * f_phi + b * f_psi;
      if (fab < 0.0) continue;  // -fab is the same line as (-a, -b)
      HarmonicLabel l;
      l.a = a;
      l.b = b;
      l.frequency_hz = fab;
      l.residual_hz = f - fab;
      const int order = std::abs(a) + std::abs(b);
      if (!have_nearest || std::abs(l.residual_hz) < std::abs(nearest.residual_hz)) {
        nearest = l;
        have_nearest = true;
      }
      if (std::abs(l.residual_hz) <= tol) {
        l.matched = true;
        const int best_order = std::abs(best.a) + std::abs(best.b);
        if (!have_best || order < best_order ||
            (order == best_order && std::abs(l.residual_hz) < std::abs(best.residual_hz))) {
          best = l;
          have_best = true;
        }
      }
    }
  return have_best ? best : nearest;
}

std::vector<PeriodPair> rank_period_pairs(const std::vector<double>& peaks, const TimeSeries& series,
                                          const PeriodPairOptions& o) {
  if (!(o.tolerance_hz > 0.0)) throw InputError(ErrorCode::invalid_value, "harmonics", "tolerance must be positive");
  const std::size_t n = std::min<std::size_t>(peaks.size(), 6);
  std::vector<PeriodPair> cands;
  std::set<std::pair<long long, long long>> seen;
  const int H = o.hypothesis_order;
  auto consider = [&](double f_phi, double f_psi) {
    if (!(f_phi > 0.0 && f_psi > 0.0)) return;
    const double ratio = f_phi / f_psi;  // P_psi / P_phi
    if (ratio < o.min_ratio || ratio > o.max_ratio) return;
    // Pairs closer than a fraction of the tolerance are one candidate.
    const auto key = std::make_pair(std::llround(f_phi / (0.25 * o.tolerance_hz)), std::llround(f_psi / (0.25 * o.tolerance_hz)));
    if (!seen.insert(key).second) return;
    PeriodPair c;
    c.p_phi_s = 1.0 / f_phi;
    c.p_psi_s = 1.0 / f_psi;
    for (std::size_t i = 0; i < n; ++i) {
      HarmonicLabel l = label_frequency(peaks[i], f_phi, f_psi, o.tolerance_hz, o.max_order);
      if (l.matched) {
        ++c.explained;
        c.total_order += std::abs(l.a) + std::abs(l.b);
      }
      c.labels.push_back(l);
    }
    if (!o.dominant_prior.empty() && !c.labels.empty() && c.labels[0].matched) {
      auto it = o.dominant_prior.find(c.labels[0].text());
      c.prior = it == o.dominant_prior.end() ? 0.0 : it->second;
    }
    cands.push_back(std::move(c));
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (int a1 = -H; a1 <= H; ++a1)
        for (int b1 = -H; b1 <= H; ++b1)
          for (int a2 = -H; a2 <= H; ++a2)
            for (int b2 = -H; b2 <= H; ++b2) {
              const int det = a1 * b2 - a2 * b1;
              if (det == 0) continue;
              consider((peaks[i] * b2 - peaks[j] * b1) / det, (a1 * peaks[j] - a2 * peaks[i]) / det);
            }
  auto better = [](const PeriodPair& x, const PeriodPair& y) {
    return std::make_tuple(-x.explained, -x.prior, x.total_order, x.p_phi_s) <
           std::make_tuple(-y.explained, -y.prior, y.total_order, y.p_phi_s);
  };
  std::sort(cands.begin(), cands.end(), better);
  if (cands.size() > 3 * o.max_candidates) cands.resize(3 * o.max_candidates);
  if (o.fourier_order > 0 && series.size() > 0) {
    for (auto& c : cands) c.rms = fit_two_period_series(series, 1.0 / c.p_phi_s, 1.0 / c.p_psi_s, o.fourier_order).rms;
    std::stable_sort(cands.begin(), cands.end(), [](const PeriodPair& x, const PeriodPair& y) {
      return std::make_tuple(-x.explained, -x.prior, x.total_order, x.rms) <
             std::make_tuple(-y.explained, -y.prior, y.total_order, y.rms);
    });
  }
  if (cands.size() > o.max_candidates) cands.resize(o.max_candidates);
  return cands;
}

}  // namespace glint::analysis
