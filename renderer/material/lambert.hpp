#pragma once
// Lambertian reflector.
//
// | parameter | type          | default | meaning                                  |
// |-----------|---------------|---------|------------------------------------------|
// | albedo    | per-band [0,1]| —       | directional-hemispherical reflectance ρ   |
#include "renderer/material/bxdf.hpp"

namespace glint::render {

class Lambert final : public BxDF {
 public:
  explicit Lambert(const Spectrum& albedo) : albedo_(albedo) {}
  Spectrum f(const Vec3& wo, const Vec3& wi) const override;
  std::optional<Vec3> sample_wi(const Vec3& wo, double uc, double u1, double u2) const override;
  double pdf(const Vec3& wo, const Vec3& wi) const override;
  bool uses_lobe_sample() const override { return false; }
  Spectrum f_smooth(const Vec3& wo, const Vec3& wi) const override { return f(wo, wi); }
  bool isotropic() const override { return true; }
  CosineTerms cosine_terms(double cos_o, double cos_i, double) const override {
    return {0.0, cos_o > 0.0 && cos_i > 0.0 ? 1.0 : 0.0};
  }
  Spectrum from_cosine_terms(double, const CosineTerms& t) const override {
    return albedo_ * static_cast<float>(t.diffuse * kInvPi);
  }

 private:
  Spectrum albedo_;
};

}  // namespace glint::render
