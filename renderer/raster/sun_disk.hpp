#pragma once
// The Sun as a disk for the raster engine: a fixed, deterministic quadrature over the cone of
// directions the Sun subtends (angular radius kSunAngularRadiusRad, the path tracer's), so
// that narrow specular lobes see the disk-averaged BRDF the path tracer integrates, not its
// value toward the Sun's centre.
//
// Rule of n points (n even, or 1): equal solid angle each (cos δ uniform on [cos α, 1] by
// pairs, azimuths on a golden-angle spiral, each pair opposite across the centre so linear
// variations integrate exactly), weights w_k = 1 / Σ_j cos δ_j so that a surface facing the Sun gets
// exactly the irradiance of a uniform disk, ∫ L cos θ dω = 1 (the path tracer's normalisation).
// n = 1 is the point Sun: the centre direction with weight 1.
//
// How many points a material needs is decided once per material (disk_rule_for): the
// smallest rule of kDiskRuleSizes whose disk average of its BRDF differs from a 512-point
// reference by less than kDiskRuleTolerance of the lobe's peak, over specular configurations
// at 0°, 45° and 70° incidence with the lobe 0 to 2.5 disk radii from the Sun's centre
// (measured: Lambert, white paint, graphite 1; MLI, aluminised Kapton, bare aluminium 2
// within 2.7°; aluminium tape 4 within 4.3°; solar cells 32 within 4.3°; mirror 256 within 1.6°).
// Lambertian and broad lobes keep one point (nothing to average: the result is the point Sun's).
// Far from the mirror direction the lobe is flat across the disk: there the point Sun is used
// (the cut is measured against the chosen rule, on offsets up to 400 disk radii), which keeps the cost of
// the rule to the pixels near a glint.
#include <array>
#include <vector>

#include "renderer/material/bxdf.hpp"

namespace glint::render::raster {

constexpr std::array<int, 7> kDiskRuleSizes{1, 2, 4, 12, 32, 96, 256};
/// Of the lobe's peak value: well inside the raster engine's 1% budget, and loose enough that
/// broad Ashikhmin–Shirley lobes (white paint, graphite: 0.25% from the max(cos θi, cos θo)
/// kink at grazing mirror geometry) keep the one-point rule and its speed.
constexpr double kDiskRuleTolerance = 3e-3;

struct SunDiskRule {
  std::vector<Vec3> dirs;       ///< unit directions toward points of the disk (body frame)
  std::vector<double> weights;  ///< Σ w cos δ = 1 (see above)
};

/// The n-point rule around the unit Sun direction `sun` (n >= 1).
SunDiskRule sun_disk_rule(const Vec3& sun, int n);

/// What a material needs: `points` of kDiskRuleSizes, used where the Sun's centre is within
/// `cut_rad` of the mirror direction of the view about the shading normal; farther out the
/// point Sun is within the tolerance too (the lobe is flat across the disk there).
struct DiskRuleChoice {
  int points = 1;
  double cut_rad = 0.0;
};

/// The choice for `bxdf` (see above), over bands [0, n_bands).
DiskRuleChoice disk_rule_for(const BxDF& bxdf, int n_bands);

}  // namespace glint::render::raster
