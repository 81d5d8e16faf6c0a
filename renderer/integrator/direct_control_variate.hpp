#pragma once
// A control variate for projected-area sampling: the unshadowed direct sunlight of each
// triangle's smooth BRDF term (BxDF::f_smooth, the diffuse part), linear over the triangle
// between its vertex values. Its integral over the projected area is known exactly
// (Σ A⊥_i × mean of the three vertex values, a linear function's mean over a triangle), so a
// sample may carry L − c(x) instead of L, with the exact integral added back: unbiased for any
// c. Where a facet is lit and seen, the diffuse part of L is c(x), and its sample-to-sample
// spread (facet importance weights, cos θ across a curved sail) drops out; what is left to
// sample is what c cannot know: shadows, occlusion, specular lobes and interreflections.
#include <array>
#include <vector>

#include "renderer/integrator/projected_area.hpp"
#include "renderer/material/spectrum.hpp"

namespace glint::render {

class DirectControlVariate {
 public:
  using VertexValues = std::array<Spectrum, 3>;  ///< radiance per unit solar irradiance [1/sr]

  explicit DirectControlVariate(int parts) : values_(static_cast<size_t>(parts)), integral_m2_(static_cast<size_t>(parts)) {}

  /// The part's vertex values, per triangle in PartTriangles order (empty: no control
  /// variate for the part); c is these values on the triangle's lit pieces
  /// (VisibleRegions::Piece::lit) and 0 elsewhere, so the integral is each triangle's
  /// projected area × its lit share × the linear function at the lit pieces' centroid.
  void set(int part, std::vector<VertexValues> values, const ProjectedArea& area);

  bool active(int part) const { return !values_[static_cast<size_t>(part)].empty(); }
  /// c at the sampled point (its triangle and barycentric coordinates); 0 off the lit pieces.
  Spectrum at(int part, const ProjectedArea::Point& pt) const {
    if (!pt.lit) return Spectrum();
    const VertexValues& v = values_[static_cast<size_t>(part)][pt.tri];
    return v[0] * (1.0f - pt.b1 - pt.b2) + v[1] * pt.b1 + v[2] * pt.b2;
  }
  /// ∫ c dA⊥ over the part's front-facing triangles [m² per unit irradiance].
  double integral_m2(int part, int band) const { return integral_m2_[static_cast<size_t>(part)][static_cast<size_t>(band)]; }

 private:
  std::vector<std::vector<VertexValues>> values_;  // [part][triangle]
  std::vector<std::array<double, kMaxBands>> integral_m2_;  // [part][band]
};

}  // namespace glint::render
