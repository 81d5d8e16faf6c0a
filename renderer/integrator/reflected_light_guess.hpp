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
// steradian), θ the angle from it to the face's point nearest the mirror ray, Ω the solid angle
// of the face's part the lobe covers there; no occlusion. Only the samples' spread depends on
// it: the estimate stays unbiased whatever it says.
//
// Why the nearest point, not the centre: GOES's boom is 16 triangles 14.4 m long and 8 cm wide.
// The sail base shows the boom's last ~0.4 m (lit by the Sun and by the base's own glint) as a
// streak along one of its wedges; seen from the wedge, the boom triangles' centres lie 7 m away
// along the base's normal, ~70° off the mirror direction, so the guess was zero and that wedge
// had only its area's share of the samples. A face is therefore its long axis (a segment through
// its centre along its longest edge), and the lobe covers the part of it 4σ·d long.
#include <vector>

#include <Eigen/Core>

namespace glint::render {

/// A sunlit diffuse triangle, body frame.
struct LitDiffuseFace {
  Eigen::Vector3d centre, normal;  ///< [m], unit
  double area_m2 = 0.0;
  double radiance = 0.0;           ///< its direct radiance per unit solar irradiance: ρ/π · cos θ_sun
  /// Its long axis: centre + t · axis for t in [t_min, t_max] [m] (0, 0: the centre alone).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double t_min = 0.0, t_max = 0.0;
};

/// The face of a triangle (p0, p0 + e1, p0 + e2): its centre, and its long axis along its longest
/// edge over the vertices' extent.
LitDiffuseFace lit_diffuse_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2,
                                    const Eigen::Vector3d& normal, double area_m2, double radiance);

/// The guess for a facet at x of unit normal n, specular albedo rs and reflected spread sigma
/// [rad], seen from the unit direction obs_dir (same units as the radiance: per unit irradiance).
double reflected_light_guess(const std::vector<LitDiffuseFace>& faces, const Eigen::Vector3d& x,
                             const Eigen::Vector3d& n, const Eigen::Vector3d& obs_dir, double rs, double sigma);

}  // namespace glint::render
