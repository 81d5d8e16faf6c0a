#pragma once
// Lit glossy faces as secondary light sources for a path's continuation.
//
// A sunlit glossy panel (the bus's MLI, a Kapton sail) glints: it sends the Sun's light into a
// lobe a few degrees wide, and lit at grazing incidence it glints hardest (the A–S lobe and
// Fresnel factor peak in forward scattering), into a thin sheet of directions along its plane.
// Another part that lies in that lobe (the trim tab, 8 m down the array axis from a bus face
// the Sun grazes) sees a bright image that BRDF sampling there finds in one path of ~10⁴,
// carrying thousands of times the mean: the heavy tail behind the misses of bench_variance.
// Sampling a point on the panel by area finds it on purpose. A face group is the flat
// triangles of one part in one plane.
//
// Per epoch select() keeps the lit groups (normal · sun > 0) of the largest area × R_s, not
// weighted by the cosine of incidence: ranking by intercepted sunlight dropped exactly the
// grazing-lit faces (trim-tab rows of bench_variance: 8–16% true error instead of 0.7–1.3%
// over 96 seeds). sample() draws a direction toward a uniform point on one of them (face
// chosen uniformly, triangle by area) and pdf() is the solid-angle density of that draw for
// any direction, so a mixture with BRDF sampling stays unbiased.
//
// irradiance_guess() is a rough forecast of the glints' light on a surface (a Gaussian lobe of
// the reflected direction's spread about the Sun's mirror direction, no occlusion), for the
// path tracer's first-pass budget: a part lit only by a glint (the trim tab's graphite back,
// under the bus's MLI) otherwise looked dark and got a few hundred samples for a third of the
// light.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "renderer/integrator/projected_area.hpp"
#include "renderer/scene/scene.hpp"

namespace glint::render {

/// One flat face group in the part frame (built once per model).
struct GlintFaceGroup {
  int part = 0;
  Eigen::Vector3d normal_part;             ///< unit
  std::vector<Eigen::Vector3d> p0, e1, e2; ///< triangles, part frame [m]
  double area_m2 = 0.0;
  double specular_albedo = 0.0;            ///< max R_s over bands: the group's glint strength
  double lobe_sigma_rad = 0.0;             ///< spread of its glint's direction per axis (its widest material's)
  int material = -1;                       ///< the material of its first triangle (Model::materials index)
  std::vector<Eigen::Vector3d> outline;    ///< convex hull of its vertices, part frame
};

/// The epoch's selected faces, posed in the body frame.
class EpochGlintFaces {
 public:
  static constexpr int kMax = 4;

  /// Keep at most kMax lit groups (normal · sun > 0) by area × R_s.
  void select(const std::vector<GlintFaceGroup>& groups, const PosedScene& posed, const Eigen::Vector3d& sun_dir);

  /// Group g alone, lit or not (the source of a mirror footprint, mirror_footprints.hpp).
  void select_one(const GlintFaceGroup& g, const PosedScene& posed, const Eigen::Vector3d& sun_dir);
  int size() const { return n_; }
  /// A unit direction from x toward a point on face (u0 · size()), uniform by area; u0's
  /// remainder picks the triangle, (u1, u2) the point. False if the point is x's own plane.
  bool sample(const Eigen::Vector3d& x, double u0, double u1, double u2, Eigen::Vector3d& wi) const;
  /// Solid-angle density of sample() at direction wi from x (0 where no selected face lies).
  double pdf(const Eigen::Vector3d& x, const Eigen::Vector3d& wi) const;
  /// A guess of the faces' glint irradiance at point x of normal n (unit solar irradiance):
  /// per face R_s · cos θ_sun · cos θ_x · min(1, G(θ) Ω), G the lobe's solid-angle density at
  /// the angle θ between the direction to x and the mirror direction, Ω the face's solid angle.
  double irradiance_guess(const Eigen::Vector3d& x, const Eigen::Vector3d& n) const;

 private:
  void add_face(const GlintFaceGroup& g, const PosedScene& posed, const Eigen::Vector3d& sun_dir);
  struct Face {
    Eigen::Vector3d n;                        // unit, body frame
    std::vector<Eigen::Vector3d> p0, e1, e2;  // body frame
    std::vector<double> cdf;                  // cumulative triangle area [m²]
    // per triangle: (b1, b2) of a point y of the plane are bary1 · (y − p0), bary2 · (y − p0)
    // (pdf() tests the triangles of every face whose plane the direction crosses within reach)
    std::vector<Eigen::Vector3d> bary1, bary2;
    double area_m2 = 0.0;
    Eigen::Vector3d centre, mirror_dir;       // area-weighted centre; the Sun's direction reflected about n
    double reach2 = 0.0;                      // squared distance from centre to the farthest vertex, a hair more
    double lit = 0.0;                         // R_s · cos θ_sun
    double sigma = 0.0;                       // the glint direction's spread per axis [rad]
  };
  std::array<Face, kMax> faces_;
  int n_ = 0;
};

/// The flat face groups of glossy, non-mirror materials (Ashikhmin–Shirley with R_s > 0 and a
/// lobe below the mirrors' or wrinkled): `material_of[part][i]` is the material of triangle i
/// of `triangles[part]`, `glossy[material]` says which materials qualify, `specular[material]`
/// gives their max R_s and `sigma[material]` their glint direction's spread [rad] (a group takes
/// the widest). Curved parts give many small groups, which select() rarely keeps.
std::vector<GlintFaceGroup> glint_face_groups(const std::vector<PartTriangles>& triangles,
                                              const std::vector<std::vector<int>>& material_of,
                                              const std::vector<bool>& glossy, const std::vector<double>& specular,
                                              const std::vector<double>& sigma);

}  // namespace glint::render
