#include "renderer/material/wrinkle_slopes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dynamics/core/constants.hpp"

namespace glint::render {

namespace {

constexpr int kCosBins = 256;  // bins of cos φ on [−1, 1]; X's bin is then 1/256 (σ·X: < 4·10⁻⁴ in slope)

// Probability mass of a sum of `n` cosines on bins of width 2/kCosBins centred at
// −n + (i + ½)·2/kCosBins … : convolution of bin masses (the bin-centre sum lands on a
// bin centre of the sum's grid after the half-bin shift is carried along).
std::vector<double> cosine_sum_mass() {
  std::vector<double> one(kCosBins);
  for (int i = 0; i < kCosBins; ++i) {  // arcsine law: P(a < cos φ < b) = (asin b − asin a)/π
    const double a = -1.0 + 2.0 * i / kCosBins, b = -1.0 + 2.0 * (i + 1) / kCosBins;
    one[static_cast<size_t>(i)] = (std::asin(b) - std::asin(a)) / glint::kPi;
  }
  auto conv = [](const std::vector<double>& p, const std::vector<double>& q) {
    std::vector<double> r(p.size() + q.size() - 1, 0.0);
    for (size_t i = 0; i < p.size(); ++i)
      if (p[i] > 0)
        for (size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
    return r;
  };
  const auto two = conv(one, one), four = conv(two, two);
  return conv(four, four);  // 8 cosines: 8·kCosBins − 7 bins, centres −8 + (i + 4)·(2/kCosBins)
}

// The law of X as a histogram: uniform density within each bin (width h/2 in X), so its CDF
// is piecewise linear and the quantile function and density below are exact inverses.
struct Law {
  std::vector<double> cdf;      // at bin edges, cdf[0] = 0, cdf.back() = 1
  std::vector<double> density;  // per bin
  double x0 = 0, dx = 0;        // lower edge of bin 0, bin width (X units)
  // Guide table: guide[j] = upper_bound(cdf, j / kGuide), where the search for any t in
  // [j, j + 1) / kGuide starts (a step or two instead of a binary search over 2,041 edges: the
  // quantile was 8% of a GOES 8 render's CPU in bench_render).
  static constexpr int kGuide = 4096;
  std::vector<std::uint32_t> guide;
};

const Law& law() {
  static const Law l = [] {
    Law w;
    const auto mass = cosine_sum_mass();
    const double h = 2.0 / kCosBins;  // bin width of the sum of cosines
    double total = 0.0;
    for (double m : mass) total += m;
    w.cdf.assign(mass.size() + 1, 0.0);
    for (size_t i = 0; i < mass.size(); ++i) w.cdf[i + 1] = w.cdf[i] + mass[i] / total;
    w.cdf.back() = 1.0;
    w.dx = 0.5 * h;                    // X = sum / 2
    w.x0 = 0.5 * (-8.0 + 3.5 * h);     // bin i of the sum: centre −8 + (i + 4)·h
    w.density.resize(mass.size());
    for (size_t i = 0; i < mass.size(); ++i) w.density[i] = mass[i] / total / w.dx;
    w.guide.resize(Law::kGuide + 1);
    for (int j = 0; j <= Law::kGuide; ++j)
      w.guide[static_cast<size_t>(j)] = static_cast<std::uint32_t>(
          std::upper_bound(w.cdf.begin(), w.cdf.end(), static_cast<double>(j) / Law::kGuide) - w.cdf.begin());
    return w;
  }();
  return l;
}

}  // namespace

double wrinkle_slope_quantile(double u) {
  const Law& w = law();
  const double t = std::clamp(u, 0.0, 1.0);
  // upper_bound(cdf, t), from the guide entry below t (t ≥ j / kGuide, so it is not past it)
  size_t i = w.guide[static_cast<size_t>(t * Law::kGuide)];
  while (i < w.cdf.size() && !(t < w.cdf[i])) ++i;
  i = std::clamp<size_t>(i, 1, w.density.size()) - 1;  // bin i: cdf[i] ≤ t < cdf[i+1]
  while (i + 1 < w.density.size() && !(w.density[i] > 0.0)) ++i;
  const double m = w.cdf[i + 1] - w.cdf[i];
  const double frac = m > 0.0 ? std::clamp((t - w.cdf[i]) / m, 0.0, 1.0) : 0.5;
  return w.x0 + (static_cast<double>(i) + frac) * w.dx;
}

double wrinkle_slope_density(double x) {
  const Law& w = law();
  const double b = (x - w.x0) / w.dx;
  if (!(b >= 0.0) || b >= static_cast<double>(w.density.size())) return 0.0;
  return w.density[static_cast<size_t>(b)];
}

Vec3 statistical_wrinkle_normal(const ShadingFrame& f, double rms_slope, double u1, double u2) {
  const double su = rms_slope * wrinkle_slope_quantile(u1), sv = rms_slope * wrinkle_slope_quantile(u2);
  return (f.z - su * f.x - sv * f.y).normalized();
}

}  // namespace glint::render
