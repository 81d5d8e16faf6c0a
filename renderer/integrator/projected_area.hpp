#pragma once
// Sampling the object's projected area instead of the image's pixels. The intensity is
// I = ∫ L dA⊥ over the surface seen by the observer; a point drawn uniformly on the front-facing
// triangles of a part (density 1/A⊥ in projected area), kept only if it is the first surface
// along the observer's ray, estimates the part's share without spending samples on the empty
// frame around a satellite or missing a boom thinner than a pixel. Front-facing only: back
// faces absorb (one-sided surfaces), so they contribute nothing in either scheme.
#include <Eigen/Core>

#include <vector>

#include "renderer/scene/scene.hpp"

namespace glint::render {

class VisibleRegions;

/// The triangles of one part in its own frame, as an origin and two edges, built once, in
/// Morton order of their centroids: consecutive triangles are neighbours, so a sample stream
/// stratified along the cumulative area is stratified over the surface, as pixels are over
/// the image.
struct PartTriangles {
  std::vector<unsigned> prim;               ///< the triangle's index in the part's mesh
  std::vector<Eigen::Vector3f> p0, e1, e2;  ///< [m] part frame
  std::vector<Eigen::Vector3f> normal;      ///< unit geometric normal, part frame
  std::vector<float> area_m2;               ///< [m²]
  /// Whether some vertex of the part lies in front of one of its triangles' planes: if not
  /// (a box, a cylinder, a plate), none of its triangles can hide or shade another of it.
  bool self_occluding = true;
};

std::vector<PartTriangles> part_triangles(const Model& model);

/// One epoch: per part, the cumulative projected area of its front-facing triangles, of the
/// pieces of them the observer sees (visible_regions.hpp; `regions` must outlive this).
class ProjectedArea {
 public:
  ProjectedArea(const std::vector<PartTriangles>& parts, const PosedScene& posed, const Eigen::Vector3d& obs_dir,
                const VisibleRegions& regions);

  int parts() const { return static_cast<int>(cdf_.size()); }
  double area_m2(int part) const { return cdf_[static_cast<size_t>(part)].empty() ? 0.0 : cdf_[static_cast<size_t>(part)].back(); }
  /// [m²] projected area of the seen pieces of triangle i (PartTriangles order) of `part`; 0
  /// if it faces away or is hidden.
  double triangle_area_m2(int part, size_t i) const {
    const std::vector<double>& c = cdf_[static_cast<size_t>(part)];
    return c[i] - (i ? c[i - 1] : 0.0);
  }
  /// [m²] projected area of all of triangle i, seen or not; 0 if it faces away.
  double facing_area_m2(int part, size_t i) const;
  const VisibleRegions& regions() const { return *regions_; }
  double total_m2() const;

  /// Importance over the triangles of `part` (in PartTriangles order): afterwards triangle i
  /// is drawn with probability ∝ A⊥_i (L̂_i + defensive · L̄), L̄ the area-weighted mean of
  /// L̂, instead of ∝ A⊥_i. L̂_i ≥ 0 is a guess of the radiance on triangle i (its unshadowed
  /// direct light): bright facets get the samples, and each sample carries the weight that
  /// keeps the estimate unbiased whatever the guess (Point::weight). All L̂ zero: unchanged.
  void set_importance(int part, const std::vector<double>& l_hat, double defensive);
  /// Σ A⊥_i L̂_i of the part (0 without importance): its unshadowed direct intensity guess.
  double guessed_intensity(int part) const { return guess_[static_cast<size_t>(part)]; }

  struct Point {
    Eigen::Vector3d x_body;  ///< [m]
    unsigned prim;           ///< triangle index in the part's mesh
    unsigned tri;            ///< triangle index in PartTriangles order
    float b1, b2;            ///< barycentric coordinates of the triangle's vertices 1 and 2
    double weight;           ///< density ratio (area density / sampling density): 1 without importance
    bool lit;                ///< on a piece the Sun's centre lights (VisibleRegions)
    bool seen;               ///< on a piece known to be seen (an exact cut): no visibility ray needed
    bool hidden = false;     ///< on no seen piece (point_at only): the observer does not see it
    Eigen::Vector2d bary{0.0, 0.0};  ///< (b1, b2) unrounded
  };
  /// A point of `part` (area_m2(part) > 0), uniform in projected area on its triangle's seen
  /// pieces; u1
  /// picks the triangle (by projected area, or by importance) and, rescaled, the first
  /// barycentric coordinate, so a stratified (u1, u2) stays stratified over the part's surface.
  /// E[weight · g(point)] = mean of g over the part's projected area, for any g.
  Point sample(int part, double u1, double u2) const;
  /// The point (b1, b2) of triangle i (PartTriangles order), drawn by another technique: its
  /// pieces' flags, or hidden; weight left 1 (the caller's mixture sets it).
  Point point_at(int part, size_t i, const Eigen::Vector2d& b) const;
  /// sample()'s weight on triangle i: 1 / (A_part × its projected-area density there).
  double base_weight(int part, size_t i) const {
    const auto& w = weight_[static_cast<size_t>(part)];
    return w.empty() ? 1.0 : w[i];
  }

 private:
  const std::vector<PartTriangles>* parts_;
  const PosedScene* posed_;
  const VisibleRegions* regions_;
  std::vector<Eigen::Vector3f> obs_part_;  // [part]: the observer's direction in the part's frame
  std::vector<std::vector<double>> cdf_;  // [part][triangle]: inclusive prefix sums of projected area
  std::vector<std::vector<double>> sampling_cdf_;  // [part][triangle]: of importance; empty = cdf_
  std::vector<std::vector<double>> weight_;        // [part][triangle]: density ratio
  std::vector<double> guess_;
};

}  // namespace glint::render
