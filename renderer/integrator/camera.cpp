#include "renderer/integrator/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::render {

OrthoCamera OrthoCamera::fit(const Model& model, const Pose& pose, const Eigen::Vector3d& obs_dir,
                             const Eigen::Vector3d& sun_dir, int resolution) {
  OrthoCamera c;
  c.w = obs_dir.normalized();
  Eigen::Vector3d u = sun_dir - c.w * c.w.dot(sun_dir);
  if (u.norm() < 1e-9) u = std::abs(c.w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY(),
                       u -= c.w * c.w.dot(u);
  c.u = u.normalized();
  c.v = c.w.cross(c.u);

  constexpr double inf = std::numeric_limits<double>::infinity();
  double umin = inf, umax = -inf, vmin = inf, vmax = -inf, wmax = -inf, rmax = 0.0;
  for (size_t p = 0; p < model.parts.size(); ++p) {
    const Eigen::Isometry3d& x = pose.body_from_part[p];
    // Project through the part's transform once: coordinates = A * v_part + b.
    const Eigen::Matrix3d rot = x.linear();
    Eigen::Matrix3f a;
    a.row(0) = (rot.transpose() * c.u).transpose().cast<float>();
    a.row(1) = (rot.transpose() * c.v).transpose().cast<float>();
    a.row(2) = (rot.transpose() * c.w).transpose().cast<float>();
    const Eigen::Vector3d t = x.translation();
    const Eigen::Vector3d b(t.dot(c.u), t.dot(c.v), t.dot(c.w));
    // float projection of every vertex (the hot part for big meshes), then the part offset
    float fu0 = 1e30f, fu1 = -1e30f, fv0 = 1e30f, fv1 = -1e30f, fw1 = -1e30f, r2 = 0.0f;
    const std::vector<Eigen::Vector3f>& vertices = model.parts[p].mesh.positions;
    for (const Eigen::Vector3f& vp : vertices) {
      const Eigen::Vector3f q = a * vp;
      fu0 = std::min(fu0, q.x()), fu1 = std::max(fu1, q.x());
      fv0 = std::min(fv0, q.y()), fv1 = std::max(fv1, q.y());
      fw1 = std::max(fw1, q.z());
      r2 = std::max(r2, vp.squaredNorm());
    }
    if (vertices.empty()) continue;
    const double radius_m = static_cast<double>(std::sqrt(r2));  // max |v| (sqrt is monotonic: exact)
    umin = std::min(umin, fu0 + b.x()), umax = std::max(umax, fu1 + b.x());
    vmin = std::min(vmin, fv0 + b.y()), vmax = std::max(vmax, fv1 + b.y());
    wmax = std::max(wmax, fw1 + b.z());
    rmax = std::max(rmax, t.norm() + radius_m);
  }
  if (!(umax >= umin)) umin = vmin = -0.5, umax = vmax = 0.5, wmax = 0.5, rmax = 1.0;
  // A small margin so silhouettes are not clipped by float rounding.
  const double span = std::max(umax - umin, vmax - vmin);
  const double margin = 1e-4 * span + 1e-6;
  umin -= margin, umax += margin, vmin -= margin, vmax += margin;
  const double su = umax - umin, sv = vmax - vmin;
  c.pixel_m = std::max(su, sv) / resolution;
  c.width = std::max(1, static_cast<int>(std::ceil(su / c.pixel_m - 1e-9)));
  c.height = std::max(1, static_cast<int>(std::ceil(sv / c.pixel_m - 1e-9)));
  // Centre the (slightly larger) pixel grid on the bounds.
  c.u0 = 0.5 * (umin + umax) - 0.5 * c.width * c.pixel_m;
  c.v0 = 0.5 * (vmin + vmax) + 0.5 * c.height * c.pixel_m;
  c.depth_m = wmax + 0.01 * span + 1e-3 + 1e-3 * rmax;
  return c;
}

}  // namespace glint::render
