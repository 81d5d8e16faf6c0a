#pragma once
// The part of each triangle the observer sees, and of that the part the Sun's centre lights,
// cut exactly (convex pieces in the triangle's own coordinates) from the other triangles'
// shadows along the two directions. Projected-area sampling then draws points on the seen
// pieces only: a point behind the sail no longer costs a sample that counts zero, so the
// binary noise of occlusion edges, what a pixel sampler fights with its strata, is gone. And
// the control variate (direct_control_variate.hpp) knows which seen points the Sun lights,
// so on a flat facet the direct light's shadow edges leave no noise either.
//
// Unbiased whatever the cut: only real occluders are cut away, so the seen pieces hold every
// point the observer sees; where the cut was left incomplete (too many occluders, a piece past
// ConvexPolygon's capacity) the triangle is flagged inexact and the renderer casts its
// visibility ray there, which trims what the cut missed. The lit flag only defines the
// control variate, whose integral is taken over the same pieces.
//
// Meshes above kMaxTriangles are not cut (every triangle one whole piece, lit unknown): the
// search for occluders would cost more than it saves on a mesh of small convex facets.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "renderer/integrator/convex_polygon.hpp"
#include "renderer/integrator/projected_area.hpp"

namespace glint::render {

class VisibleRegions {
 public:
  static constexpr size_t kMaxTriangles = 6000;

  /// Not cut: every triangle whole, lit unknown.
  explicit VisibleRegions(const std::vector<PartTriangles>& parts);
  /// Cut along the unit directions to the observer and to the Sun's centre (body frame);
  /// `tol_m`: occluders nearer than this along the ray do not count (coplanar faces), as in
  /// the renderer's visibility test.
  VisibleRegions(const std::vector<PartTriangles>& parts, const PosedScene& posed, const Eigen::Vector3d& obs_dir,
                 const Eigen::Vector3d& sun_dir, double tol_m);

  bool cut() const { return cut_; }

  /// A triangle's region, in its coordinates (b1, b2): x = p0 + b1 e1 + b2 e2, the whole
  /// triangle has area ½ there.
  struct Triangle {
    std::uint32_t first = 0, count = 0;  ///< its pieces (count 0: the whole triangle, one piece)
    double seen = 0.5;                   ///< area of the seen pieces (½: all of it)
    double lit = 0.0;                    ///< area of the seen pieces the Sun lights
    Eigen::Vector2d lit_centroid{1.0 / 3.0, 1.0 / 3.0};
    bool whole_lit = false;              ///< count 0: whether the Sun lights all of it
    bool exact = true;                   ///< every occluder cut: the seen pieces are exactly what is seen
  };
  struct Piece {
    ConvexPolygon poly;
    double cum_area;  ///< inclusive prefix sum of the triangle's pieces' areas
    bool lit;
  };
  const Triangle& triangle(int part, size_t i) const { return tri_[static_cast<size_t>(part)][i]; }

  /// A point uniform on triangle i's seen pieces, from r, u2 in [0, 1) (r rescaled through the
  /// pieces and their fan triangles, so a stratified r stays stratified): its coordinates and
  /// whether it lies on a lit piece (count 0: whole_lit), and Triangle::exact.
  void sample(int part, size_t i, double r, double u2, double& b1, double& b2, bool& lit, bool& exact) const;
  /// Whether the point b = (b1, b2) of triangle i lies on a seen piece (or within 1e-13 of
  /// one, the float rounding of a draw at its edge); if so, whether that piece is lit.
  /// Triangle::exact in `exact`.
  bool locate(int part, size_t i, const Eigen::Vector2d& b, bool& lit, bool& exact) const;

 private:
  bool cut_ = false;
  std::vector<std::vector<Triangle>> tri_;  // [part][triangle in PartTriangles order]
  std::vector<Piece> pieces_;
};

}  // namespace glint::render
