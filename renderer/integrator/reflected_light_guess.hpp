#pragma once
// What a glossy facet shows the observer of the object's sunlit diffuse faces: a guess for the
// path tracer's facet importance (facet_importance.cpp), which spreads the first pass over a
// part's triangles by guessed radiance.
//
// Why: on a dark epoch of GOES most of the light is the sunlit graphite boom and array back
// seen in the Kapton sail and the bus's MLI, blurred mirrors (lobes ~8–11° wide) that show
// them as a bright streak on a few of their facets (docs/surveys.md, session 25). The direct
// light guess is zero there, so those facets got samples only by area. With this guess added,
// over 40 survey epochs measured to worse than 1% at 4 spp the reported variance fell by a
// geometric mean of 0.57, and across 4 survey curves the 90th percentile of σ from 4.8% to
// 3.7% at the same cost.
//
// The guess: R_s Σ over the faces of L_face · min(1, G(θ) Ω), G the facet's reflected lobe (a
// Gaussian of per-axis spread sigma about the observer's mirror direction, density per
// steradian), θ the angle from it to the face's centre, Ω the face's solid angle; no occlusion.
// Only the samples' spread depends on it: the estimate stays unbiased whatever it says.
#include <vector>

#include <Eigen/Core>

namespace glint::render {

/// A sunlit diffuse triangle, body frame.
struct LitDiffuseFace {
  Eigen::Vector3d centre, normal;  ///< [m], unit
  double area_m2 = 0.0;
  double radiance = 0.0;           ///< its direct radiance per unit solar irradiance: ρ/π · cos θ_sun
};

/// The guess for a facet at x of unit normal n, specular albedo rs and reflected spread sigma
/// [rad], seen from the unit direction obs_dir (same units as the radiance: per unit irradiance).
double reflected_light_guess(const std::vector<LitDiffuseFace>& faces, const Eigen::Vector3d& x,
                             const Eigen::Vector3d& n, const Eigen::Vector3d& obs_dir, double rs, double sigma);

}  // namespace glint::render
