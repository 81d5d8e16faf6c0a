#pragma once
// Directions toward the Sun's image in a near-mirror face. A ray along d that meets the face
// is sent on toward the Sun with weight ∝ (n·h)^N, and d off the image by δ turns h off the
// normal by δ/2: ∝ exp(−N δ²/8), a Gaussian of σ = 2/√N around the image (the Sun's disk
// widens it a little). Half the draws come from that Gaussian (widened 1.2×), half uniformly
// from the cone of 3σ the path tracer used alone before: the Gaussian follows the lobe
// (a uniform cone's weight varies ~9× from the lobe's peak to its rim), the cone keeps the
// density up where the lobe is not Gaussian or the face is seen only at the image's edge.
//
// The Gaussian's angle from the axis is Rayleigh(σ), its azimuth uniform: solid-angle density
// exp(−δ²/2σ²)/(2πσ²) · δ/sin δ; draws with δ ≥ π (probability exp(−π²/2σ²), nil here) are
// refused, so pdf() integrates to the probability that a draw succeeds and f/pdf over the
// successful draws stays unbiased.
#include <algorithm>
#include <cmath>
#include <optional>

#include "dynamics/core/constants.hpp"
#include "renderer/material/frame.hpp"
#include "renderer/sampling/sincos.hpp"

namespace glint::render {

class MirrorImageSampler {
 public:
  MirrorImageSampler() = default;
  /// axis: the image's direction (unit); lobe_sigma_rad: the lobe's spread in direction
  /// (2/√N); sun_radius_rad: the Sun's angular radius. The Gaussian has σ = 1.2 √(σ_l² + r²/4)
  /// (a uniform disk of radius r has variance r²/4 per axis), the cone half-angle 3σ_l + r.
  MirrorImageSampler(const Vec3& axis, double lobe_sigma_rad, double sun_radius_rad)
      : frame_(ShadingFrame::from_normal(axis)),
        sigma_(1.2 * std::sqrt(lobe_sigma_rad * lobe_sigma_rad + 0.25 * sun_radius_rad * sun_radius_rad)),
        inv_two_sigma2_(1.0 / (2.0 * sigma_ * sigma_)),
        norm_(1.0 / (2.0 * kPi * sigma_ * sigma_)),
        cos_max_(std::cos(std::min(kPi, 3.0 * lobe_sigma_rad + sun_radius_rad))),
        cone_pdf_(1.0 / (2.0 * kPi * (1.0 - cos_max_))) {}

  /// A direction from (u1, u2) in [0, 1)² (u1 < ½ picks the cone), or nothing (δ ≥ π).
  std::optional<Vec3> sample(double u1, double u2) const {
    const SinCos phi = sincos_turns(u2);
    double c, s;
    if (u1 < 0.5) {
      c = 1.0 - 2.0 * u1 * (1.0 - cos_max_);
      s = std::sqrt(std::max(0.0, 1.0 - c * c));
    } else {
      const double delta = sigma_ * std::sqrt(-2.0 * std::log1p(-(2.0 * u1 - 1.0)));
      if (!(delta < kPi)) return std::nullopt;
      c = std::cos(delta), s = std::sin(delta);
    }
    return frame_.from_local(Vec3(s * phi.c, s * phi.s, c));
  }

  /// Solid-angle density of sample() at the unit direction d.
  double pdf(const Vec3& d) const {
    const Vec3 l = frame_.to_local(d);
    const double cone = l.z() >= cos_max_ ? cone_pdf_ : 0.0;
    const double s = std::sqrt(l.x() * l.x() + l.y() * l.y());
    const double delta = std::atan2(s, l.z());
    const double jac = s > 1e-12 ? delta / s : 1.0;  // δ / sin δ
    return 0.5 * cone + 0.5 * norm_ * std::exp(-delta * delta * inv_two_sigma2_) * jac;
  }

 private:
  ShadingFrame frame_;
  double sigma_ = 0.0, inv_two_sigma2_ = 0.0, norm_ = 0.0, cos_max_ = 1.0, cone_pdf_ = 0.0;
};

}  // namespace glint::render
