#include "renderer/integrator/mirror_guides.hpp"

#include <algorithm>
#include <cmath>

namespace glint::render {

VertexMirrors::VertexMirrors(const MirrorImage* images, int n, const Vec3& x) {
  for (int k = 0; k < std::min(n, kMax); ++k) {
    const MirrorImage& m = images[k];
    const Vec3& a = m.cone.frame.z;
    const double cos_k = m.cone.cos_max;
    const Vec3 v = m.centre - x;
    const double d2 = v.squaredNorm();
    if (d2 <= m.radius * m.radius) {  // inside the sphere: the face may lie in any direction
      caps_[static_cast<size_t>(n_++)] = {a, cos_k, a, -2.0, m.cone.pdf};
      continue;
    }
    const double d = std::sqrt(d2);
    const Vec3 axis_b = v / d;
    const double sin_b = m.radius / d, cos_b = std::sqrt(std::max(0.0, 1.0 - sin_b * sin_b));
    // The caps meet iff the angle between their axes is at most the sum of their half-angles.
    const double sin_k = std::sqrt(std::max(0.0, 1.0 - cos_k * cos_k));
    if (a.dot(axis_b) < cos_b * cos_k - sin_b * sin_k) continue;
    if (cos_b > cos_k)  // the face looks smaller than the cone: draw toward the face
      caps_[static_cast<size_t>(n_++)] = {axis_b, cos_b, a, cos_k, ConeSampler::uniform_pdf(cos_b)};
    else
      caps_[static_cast<size_t>(n_++)] = {a, cos_k, axis_b, cos_b, m.cone.pdf};
  }
}

bool VertexMirrors::sample(double u0, double u1, double u2, Vec3& wi) const {
  const int k = std::min(n_ - 1, static_cast<int>(u0 * n_));
  const Cap& c = caps_[static_cast<size_t>(k)];
  wi = ConeSampler(c.axis, c.cos_max).sample(u1, u2);
  return wi.dot(c.other_axis) >= c.other_cos;
}

double VertexMirrors::pdf(const Vec3& wi) const {
  double sum = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Cap& c = caps_[static_cast<size_t>(k)];
    if (wi.dot(c.axis) >= c.cos_max && wi.dot(c.other_axis) >= c.other_cos) sum += c.pdf;
  }
  return n_ > 0 ? sum / n_ : 0.0;
}

}  // namespace glint::render
