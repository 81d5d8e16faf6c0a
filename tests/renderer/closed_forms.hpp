#pragma once
// Test helpers: reference quantities computed by quadrature, independent of the renderer's
// sampling routines.
#include <cmath>

#include "renderer/material/ashikhmin_shirley.hpp"

namespace glint::render::test {

/// Directional albedo of a near-mirror Ashikhmin–Shirley BRDF (lobe exponent n_exp) at
/// incidence θ, by quadrature over the half vector around the mirror direction.
inline double mirror_albedo(const AshikhminShirley& m, double theta, double n_exp) {
  const Vec3 wo(std::sin(theta), 0, std::cos(theta));
  const double width = 8.0 / std::sqrt(n_exp);  // the lobe falls as cos^n θ_h ≈ exp(−n θ_h²/2)
  const int nr = 400, nphi = 256;
  double acc = 0.0;
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nphi; ++j) {
      const double th = (i + 0.5) / nr * width, ph = (j + 0.5) / nphi * 2 * M_PI;
      const Vec3 h(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      const Vec3 wi = -wo + 2 * wo.dot(h) * h;
      if (wi.z() <= 0) continue;
      // dω_i = 4 (wo·h) dω_h, dω_h = sin θ_h dθ_h dφ
      acc += m.f(wo, wi)[0] * wi.z() * 4 * wo.dot(h) * std::sin(th) * (width / nr) * (2 * M_PI / nphi);
    }
  return acc;
}

}  // namespace glint::render::test
