#include "renderer/integrator/reflected_light_guess.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/core/constants.hpp"

namespace glint::render {

LitDiffuseFace lit_diffuse_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2,
                                    const Eigen::Vector3d& normal, double area_m2, double radiance) {
  LitDiffuseFace f{p0 + (e1 + e2) / 3.0, normal, area_m2, radiance};
  const Eigen::Vector3d e3 = e2 - e1;
  Eigen::Vector3d u = e1;
  if (e2.squaredNorm() > u.squaredNorm()) u = e2;
  if (e3.squaredNorm() > u.squaredNorm()) u = e3;
  const double len = u.norm();
  if (!(len > 0.0)) return f;
  f.axis = u / len;
  for (const Eigen::Vector3d& v : {p0, Eigen::Vector3d(p0 + e1), Eigen::Vector3d(p0 + e2)}) {
    const double t = (v - f.centre).dot(f.axis);
    f.t_min = std::min(f.t_min, t), f.t_max = std::max(f.t_max, t);
  }
  return f;
}

double reflected_light_guess(const std::vector<LitDiffuseFace>& faces, const Eigen::Vector3d& x,
                             const Eigen::Vector3d& n, const Eigen::Vector3d& obs_dir, double rs, double sigma) {
  if (!(rs > 0.0 && sigma > 0.0)) return 0.0;
  const Eigen::Vector3d r = 2.0 * obs_dir.dot(n) * n - obs_dir;  // the observer's mirror direction
  const double inv_2s2 = 1.0 / (2.0 * sigma * sigma), g0 = 1.0 / (2.0 * kPi * sigma * sigma);
  double sum = 0.0;
  for (const LitDiffuseFace& f : faces) {
    // the face's lit side toward the facet (the face is planar: its centre decides)
    const Eigen::Vector3d w = f.centre - x;
    if (!(f.normal.dot(w) < 0.0)) continue;
    // the point of the face's axis nearest the mirror ray x + s r (s ≥ 0)
    const double b = f.axis.dot(r), du = f.axis.dot(w), e = r.dot(w), den = 1.0 - b * b;
    double t = den > 1e-12 ? (e * b - du) / den : 0.0;
    t = std::clamp(t, f.t_min, f.t_max);
    if (t * b + e < 0.0) t = std::clamp(-du, f.t_min, f.t_max);  // the ray starts past it: nearest to x
    const Eigen::Vector3d d = w + t * f.axis;
    const double d2 = d.squaredNorm();
    if (!(d2 > 0.0)) continue;
    const double inv_d = 1.0 / std::sqrt(d2);
    // in front of the facet, and the face's lit side toward it
    const double cos_facet = n.dot(d) * inv_d, cos_face = -f.normal.dot(d) * inv_d;
    if (!(cos_facet > 0.0 && cos_face > 0.0)) continue;
    const double theta2 = 2.0 * (1.0 - std::clamp(r.dot(d) * inv_d, -1.0, 1.0));  // θ² near the lobe
    if (theta2 * inv_2s2 > 30.0) continue;  // beyond ~7.7σ the lobe is < 1e-13 of its peak
    // the part of the face the lobe covers at that distance, 4σ·d along its axis
    const double length = f.t_max - f.t_min;
    const double covered = length > 0.0 ? std::min(1.0, 4.0 * sigma * std::sqrt(d2) / length) : 1.0;
    const double omega = f.area_m2 * covered * cos_face / d2;
    sum += f.radiance * std::min(1.0, g0 * std::exp(-theta2 * inv_2s2) * omega);
  }
  return rs * sum;
}

}  // namespace glint::render
