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

}  // namespace

const WrinkleSlopeLaw& wrinkle_slope_law() {
  static const WrinkleSlopeLaw l = [] {
    WrinkleSlopeLaw w;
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
    w.guide.resize(WrinkleSlopeLaw::kGuide + 1);
    for (int j = 0; j <= WrinkleSlopeLaw::kGuide; ++j)
      w.guide[static_cast<size_t>(j)] = static_cast<std::uint32_t>(
          std::upper_bound(w.cdf.begin(), w.cdf.end(), static_cast<double>(j) / WrinkleSlopeLaw::kGuide) - w.cdf.begin());
    return w;
  }();
  return l;
}

Vec3 statistical_wrinkle_normal(const ShadingFrame& f, double rms_slope, double u1, double u2) {
  const double su = rms_slope * wrinkle_slope_quantile(u1), sv = rms_slope * wrinkle_slope_quantile(u2);
  return (f.z - su * f.x - sv * f.y).normalized();
}

}  // namespace glint::render
