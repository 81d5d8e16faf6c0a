#include "renderer/material/lambert.hpp"

#include <algorithm>
#include <cmath>

namespace glint::render {

Vec3 sample_cosine_hemisphere(double u1, double u2) {
  // Concentric mapping of the square to the disk (Shirley & Chiu), then lift to the hemisphere.
  const double a = 2.0 * u1 - 1.0, b = 2.0 * u2 - 1.0;
  double r, phi;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0, 1.0};
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (kPi / 4.0) * (b / a);
  } else {
    r = b;
    phi = kPi / 2.0 - (kPi / 4.0) * (a / b);
  }
  const double x = r * std::cos(phi), y = r * std::sin(phi);
  return {x, y, std::sqrt(std::max(0.0, 1.0 - x * x - y * y))};
}

Spectrum Lambert::f(const Vec3& wo, const Vec3& wi) const { return f_cosines(wo.z(), wi.z(), 0.0, 0.0); }

std::optional<Vec3> Lambert::sample_wi(const Vec3& wo, double, double u1, double u2) const {
  if (wo.z() <= 0.0) return std::nullopt;
  Vec3 wi = sample_cosine_hemisphere(u1, u2);
  if (wi.z() <= 0.0) return std::nullopt;
  return wi;
}

double Lambert::pdf(const Vec3& wo, const Vec3& wi) const {
  if (wo.z() <= 0.0 || wi.z() <= 0.0) return 0.0;
  return wi.z() * kInvPi;
}

}  // namespace glint::render
