#pragma once
// The statistics of the wrinkle field (macro_roughness.hpp) over an area much larger than its
// wavelength, for rendering the wrinkles as a distribution of normals instead of a pattern.
//
// Each slope component is s = σ·X with X = ½ Σ_{k=1..8} cos φ_k: over a large area the eight
// phases of a component's waves are independent and uniform (their wave vectors are
// incommensurate), and the two components use disjoint waves, so (s_u, s_v) are independent
// with the same law. X has unit variance and kurtosis 3 − 3/16 (a slightly short-tailed
// Gaussian, bounded by |X| ≤ 4). Its law is computed once from the exact one (the arcsine law
// of cos φ, binned at 1/128, convolved with itself three times): a histogram of bin 1/256 in
// X, whose quantile function and density below are exact for each other.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "renderer/material/frame.hpp"

namespace glint::render {

/// The law of X as a histogram: uniform density within each bin (width h/2 in X), so its CDF
/// is piecewise linear and the quantile function and density are exact inverses. Inline, so
/// the wrinkle average's loop (wrinkled_shading.cpp) reads the tables without a call per normal.
struct WrinkleSlopeLaw {
  std::vector<double> cdf;      // at bin edges, cdf[0] = 0, cdf.back() = 1
  std::vector<double> density;  // per bin
  double x0 = 0, dx = 0;        // lower edge of bin 0, bin width (X units)
  // Guide table: guide[j] = upper_bound(cdf, j / kGuide), where the search for any t in
  // [j, j + 1) / kGuide starts (a step or two instead of a binary search over 2,041 edges: the
  // quantile was 8% of a GOES 8 render's CPU in bench_render).
  static constexpr int kGuide = 4096;
  std::vector<std::uint32_t> guide;

  /// Quantile function at u in [0, 1].
  double quantile(double u) const {
    const double t = std::clamp(u, 0.0, 1.0);
    // upper_bound(cdf, t), from the guide entry below t (t ≥ j / kGuide, so it is not past it)
    size_t i = guide[static_cast<size_t>(t * kGuide)];
    while (i < cdf.size() && !(t < cdf[i])) ++i;
    i = std::clamp<size_t>(i, 1, density.size()) - 1;  // bin i: cdf[i] ≤ t < cdf[i+1]
    while (i + 1 < density.size() && !(density[i] > 0.0)) ++i;
    const double m = cdf[i + 1] - cdf[i];
    const double frac = m > 0.0 ? std::clamp((t - cdf[i]) / m, 0.0, 1.0) : 0.5;
    return x0 + (static_cast<double>(i) + frac) * dx;
  }
  /// Density at x (0 outside the support).
  double density_at(double x) const {
    const double b = (x - x0) / dx;
    if (!(b >= 0.0) || b >= static_cast<double>(density.size())) return 0.0;
    return density[static_cast<size_t>(b)];
  }
};

/// The law of X, built once.
const WrinkleSlopeLaw& wrinkle_slope_law();

/// Quantile function of X (unit-variance slope of one component) at u in [0, 1].
inline double wrinkle_slope_quantile(double u) { return wrinkle_slope_law().quantile(u); }
/// Density of X at x (0 outside its support).
inline double wrinkle_slope_density(double x) { return wrinkle_slope_law().density_at(x); }

/// The perturbed unit normal of frame f (z = unperturbed normal) for slopes drawn at the
/// quantiles (u1, u2), rms slope `rms_slope` per component: same construction as
/// MacroRoughness::perturb, so an area-uniform point there and a uniform (u1, u2) here give
/// normals of the same distribution.
Vec3 statistical_wrinkle_normal(const ShadingFrame& f, double rms_slope, double u1, double u2);

}  // namespace glint::render
