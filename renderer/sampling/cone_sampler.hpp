#pragma once
// Uniform directions in a cone (a cap of the unit sphere), with their solid-angle pdf: the
// Sun's disk, the Earth's, and the Sun's images in mirrors (mirror_guides.hpp).
#include <algorithm>
#include <cmath>

#include "dynamics/core/constants.hpp"
#include "renderer/material/frame.hpp"
#include "renderer/sampling/sincos.hpp"

namespace glint::render {

struct ConeSampler {
  ShadingFrame frame;
  double cos_max = 1.0, pdf = 0.0;
  ConeSampler() = default;
  ConeSampler(const Vec3& axis, double cos_max_)
      : frame(ShadingFrame::from_normal(axis)), cos_max(cos_max_), pdf(uniform_pdf(cos_max_)) {}
  /// The uniform solid-angle density on a cap of half-angle acos(cos_max).
  static double uniform_pdf(double cos_max) { return 1.0 / (2.0 * kPi * (1.0 - cos_max)); }
  Vec3 sample(double u1, double u2) const {
    const double c = 1.0 - u1 * (1.0 - cos_max);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const SinCos phi = sincos_turns(u2);  // azimuth 2π u2
    return frame.from_local(Vec3(s * phi.c, s * phi.s, c));
  }
  bool contains(const Vec3& d) const { return d.dot(frame.z) >= cos_max; }
};

}  // namespace glint::render
