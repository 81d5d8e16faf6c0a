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
#include "renderer/material/frame.hpp"

namespace glint::render {

/// Quantile function of X (unit-variance slope of one component) at u in [0, 1].
double wrinkle_slope_quantile(double u);
/// Density of X at x (0 outside its support).
double wrinkle_slope_density(double x);

/// The perturbed unit normal of frame f (z = unperturbed normal) for slopes drawn at the
/// quantiles (u1, u2), rms slope `rms_slope` per component: same construction as
/// MacroRoughness::perturb, so an area-uniform point there and a uniform (u1, u2) here give
/// normals of the same distribution.
Vec3 statistical_wrinkle_normal(const ShadingFrame& f, double rms_slope, double u1, double u2);

}  // namespace glint::render
