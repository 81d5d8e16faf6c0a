#pragma once
// Test helpers: the built-in primitives and a direction from polar angles.
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <string>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/sampling/hash.hpp"
#include "renderer/scene/primitives.hpp"

namespace glint::render::test {

/// A reproducible uniform in [0, 1) for draw i of stream d (53 bits of a hash).
inline double hashed_uniform(std::uint64_t i, std::uint64_t d) {
  return static_cast<double>(hash_combine(i, d) >> 11) * (1.0 / 9007199254740992.0);
}

inline Eigen::Vector3d dir_deg(double theta_deg, double phi_deg) {
  const double t = theta_deg * M_PI / 180, p = phi_deg * M_PI / 180;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

/// Path-tracer settings of the tests: V band, `spp` samples per pixel at `res`, `depth` bounces.
inline RenderSettings v_band_settings(int spp, int res, int depth = 4, std::uint64_t seed = 1) {
  RenderSettings s;
  s.bands = {"V"};
  s.spp = spp;
  s.resolution = res;
  s.max_depth = depth;
  s.seed = seed;
  return s;
}

/// Appends the quad a b c d (counter-clockwise about its normal) to `part` as two triangles.
inline void add_quad(Part& part, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                     const Eigen::Vector3f& d, std::uint16_t material = 0) {
  const auto i = static_cast<std::uint32_t>(part.mesh.positions.size());
  part.mesh.positions.insert(part.mesh.positions.end(), {a, b, c, d});
  part.mesh.triangles.push_back({i, i + 1, i + 2});
  part.mesh.triangles.push_back({i, i + 2, i + 3});
  part.mesh.material_of_triangle.insert(part.mesh.material_of_triangle.end(), {material, material});
}

/// Two unit squares meeting at a right angle along the y axis, in one open part: A in z = 0
/// (normal +z, material_a) and B in x = 0 (normal +x, material_b).
inline Model right_angle_corner(const std::string& name, const std::string& material_a, const std::string& material_b) {
  Model corner;
  corner.name = name;
  corner.materials = {material_a, material_b};
  Part part;
  part.name = "corner";
  part.closed = false;
  add_quad(part, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, 0);  // A, normal +z
  add_quad(part, {0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, 1);  // B, normal +x
  corner.parts.push_back(std::move(part));
  return corner;
}

/// A model of one open part (`part_name`) made of quads (a b c d each, counter-clockwise about
/// its normal), all of material `material`.
inline Model open_quads(const std::string& name, const std::string& part_name, const std::string& material,
                        std::initializer_list<std::array<Eigen::Vector3f, 4>> quads) {
  Model m;
  m.name = name;
  m.materials = {material};
  Part part;
  part.name = part_name;
  part.closed = false;
  for (const auto& q : quads) add_quad(part, q[0], q[1], q[2], q[3]);
  m.parts.push_back(std::move(part));
  return m;
}

/// The unit square A (z = 0) under the strip B (x in [0, 0.6], y in [0, 1], z = 0.5), both
/// facing +z, in one open part of material `material`: B hides and shades parts of A.
inline Model strip_over_square(const std::string& material = "lambert50") {
  return open_quads("strip over square", "plates", material,
                    {{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
                     {{{0, 0, 0.5f}, {0.6f, 0, 0.5f}, {0.6f, 1, 0.5f}, {0, 1, 0.5f}}}});
}

/// n independent renders (keys 0 … n−1) of one view, band 0: the mean, its standard error from
/// their scatter, the scatter of one render relative to the mean, and the mean reported
/// relative σ (honest if scatter_rel and mean_rel_sigma agree).
struct RepeatedRenders {
  double mean = 0.0, se = 0.0, scatter_rel = 0.0, mean_rel_sigma = 0.0;
};
inline RepeatedRenders repeated_renders(const RenderEngine& engine, const Pose& pose, const ViewGeometry& view, int n) {
  double s1 = 0.0, s2 = 0.0, rel = 0.0;
  for (int k = 0; k < n; ++k) {
    const RenderResult r = engine.render(pose, view, static_cast<std::uint64_t>(k), nullptr);
    const double x = r.bands[0].intensity_m2;
    s1 += x, s2 += x * x, rel += r.bands[0].sigma_m2 / x / n;
  }
  RepeatedRenders out;
  out.mean = s1 / n;
  out.se = std::sqrt(std::max(0.0, s2 / n - out.mean * out.mean) / (n - 1));
  out.scatter_rel = out.se * std::sqrt(static_cast<double>(n)) / out.mean;
  out.mean_rel_sigma = rel;
  return out;
}

}  // namespace glint::render::test
