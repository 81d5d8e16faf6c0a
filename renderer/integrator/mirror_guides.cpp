#include "renderer/integrator/mirror_guides.hpp"

#include <algorithm>
#include <cmath>

#include "renderer/material/frame.hpp"
#include "renderer/sampling/sincos.hpp"

namespace glint::render {

VertexMirrors::VertexMirrors(const MirrorImage* images, int n, const Vec3& x) {
  for (int k = 0; k < std::min(n, kMax); ++k) {
    const MirrorImage& m = images[k];
    const Vec3& a = m.cone.frame.z;
    const double cos_k = m.cone.cos_max;
    const Vec3 v = m.centre - x;
    const double d2 = v.squaredNorm();
    if (d2 <= m.radius * m.radius) {  // inside the sphere: the face may lie in any direction
      caps_[static_cast<size_t>(n_++)] = {a, cos_k, a, -2.0, m.cone.pdf, &m, m.lobe_exponent > 0.0};
      continue;
    }
    const double d = std::sqrt(d2);
    const Vec3 axis_b = v / d;
    const double sin_b = m.radius / d, cos_b = std::sqrt(std::max(0.0, 1.0 - sin_b * sin_b));
    // The caps meet iff the angle between their axes is at most the sum of their half-angles.
    const double sin_k = std::sqrt(std::max(0.0, 1.0 - cos_k * cos_k));
    if (a.dot(axis_b) < cos_b * cos_k - sin_b * sin_k) continue;
    if (cos_b > cos_k)  // the face looks smaller than the cone: draw toward the face
      caps_[static_cast<size_t>(n_++)] = {axis_b, cos_b, a, cos_k, ConeSampler::uniform_pdf(cos_b), &m, false};
    else
      caps_[static_cast<size_t>(n_++)] = {a, cos_k, axis_b, cos_b, m.cone.pdf, &m, m.lobe_exponent > 0.0};
  }
}

double VertexMirrors::lobe_pdf(const MirrorImage& m, const Vec3& wi) {
  if (!(wi.dot(m.normal) < 0.0)) return 0.0;  // a lobe draw arrives at the face's front
  const Vec3 hv = m.sun - wi;                  // s·h = (1 − s·wi)/|s − wi| ≥ 0
  const double len = hv.norm();
  if (!(len > 0.0)) return 0.0;
  const double c = m.normal.dot(hv) / len;
  if (!(c > 0.0)) return 0.0;
  const double s_h = m.sun.dot(hv) / len;
  return (m.lobe_exponent + 1.0) / (2.0 * kPi) * std::exp(m.lobe_exponent * std::log(c)) / (4.0 * s_h);
}

bool VertexMirrors::sample(double u0, double u1, double u2, Vec3& wi) const {
  const double x = u0 * n_;
  const int k = std::min(n_ - 1, static_cast<int>(x));
  const Cap& c = caps_[static_cast<size_t>(k)];
  const MirrorImage& m = *c.image;
  if (c.lobe && x - k >= 0.5) {
    // h from the (n·h)^N law about the face normal, then the Sun's centre reflected about h
    const double cos_h = std::pow(u1, 1.0 / (m.lobe_exponent + 1.0));
    const double sin_h = std::sqrt(std::max(0.0, 1.0 - cos_h * cos_h));
    const SinCos phi = sincos_turns(u2);
    const Vec3 h = ShadingFrame::from_normal(m.normal).from_local(Vec3(sin_h * phi.c, sin_h * phi.s, cos_h));
    wi = m.sun - 2.0 * m.sun.dot(h) * h;  // the direction of travel that h reflects to the Sun
    return wi.dot(m.normal) < 0.0 && wi.dot(c.other_axis) >= c.other_cos;
  }
  wi = ConeSampler(c.axis, c.cos_max).sample(u1, u2);
  return wi.dot(c.other_axis) >= c.other_cos;
}

double VertexMirrors::pdf(const Vec3& wi) const {
  double sum = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Cap& c = caps_[static_cast<size_t>(k)];
    if (!(wi.dot(c.other_axis) >= c.other_cos)) continue;  // both draws keep only directions in it
    const double cone = wi.dot(c.axis) >= c.cos_max ? c.pdf : 0.0;
    sum += c.lobe ? 0.5 * cone + 0.5 * lobe_pdf(*c.image, wi) : cone;
  }
  return n_ > 0 ? sum / n_ : 0.0;
}

}  // namespace glint::render
