#pragma once
// Ashikhmin & Shirley (2000) anisotropic Phong BRDF: a Fresnel-weighted specular lobe with
// Phong exponents n_u (along the tangent x) and n_v (along y), plus a diffuse term carrying
// the (1 − R_s) factor so the pair conserves energy.
//
// | parameter | type           | default | meaning                                          |
// |-----------|----------------|---------|--------------------------------------------------|
// | rd        | per-band [0,1] | —       | diffuse reflectance R_d                          |
// | rs        | per-band [0,1] | —       | specular reflectance at normal incidence R_s     |
// | nu        | float > 0      | —       | Phong exponent along the tangent                 |
// | nv        | float > 0      | nu      | Phong exponent along the bitangent               |
//
//   ρ_s = √((n_u+1)(n_v+1))/(8π) · (n·h)^((n_u cos²φ_h + n_v sin²φ_h)/(1−(n·h)²))
//         / ((h·k) max(n·k1, n·k2)) · F(h·k),   F = R_s + (1−R_s)(1 − h·k)⁵
//   ρ_d = 28 R_d/(23π) (1−R_s) (1 − (1 − n·k1/2)⁵)(1 − (1 − n·k2/2)⁵)
// Sampling: the half vector from the paper's eq. (9)–(10), or a cosine lobe for the diffuse
// part; the lobe is chosen by the bands' mean specular vs diffuse weight.
#include "renderer/material/bxdf.hpp"

namespace glint::render {

class AshikhminShirley final : public BxDF {
 public:
  AshikhminShirley(const Spectrum& rd, const Spectrum& rs, double nu, double nv);

  Spectrum f(const Vec3& wo, const Vec3& wi) const override;
  std::optional<Vec3> sample_wi(const Vec3& wo, double uc, double u1, double u2) const override;
  double pdf(const Vec3& wo, const Vec3& wi) const override;
  Spectrum f_pdf(const Vec3& wo, const Vec3& wi, double& pdf_out) const override;
  bool uses_lobe_sample() const override { return p_specular_ > 0.0 && p_specular_ < 1.0; }
  Spectrum f_smooth(const Vec3& wo, const Vec3& wi) const override {
    return has_diffuse_ ? f_diffuse(wo, wi) : Spectrum();
  }

  bool isotropic() const override { return isotropic_; }
  CosineTerms cosine_terms(double cos_o, double cos_i, double cos_h) const override;
  Spectrum from_cosine_terms(double cos_ih, const CosineTerms& terms) const override;

  /// The two terms separately (tests check the diffuse albedo's closed form).
  Spectrum f_diffuse(const Vec3& wo, const Vec3& wi) const;
  Spectrum f_specular(const Vec3& wo, const Vec3& wi) const;
  double specular_probability() const { return p_specular_; }

 private:
  double half_vector_pdf(const Vec3& h) const;  ///< [1/sr] density of h
  double exponent(const Vec3& h) const;         ///< n_u cos²φ_h + n_v sin²φ_h
  double lobe(const Vec3& h) const;             ///< (n·h)^exponent(h)
  double isotropic_lobe(double cos_h) const;    ///< (n·h)^n_u
  /// The terms from the cosines (f_diffuse, f_specular and the cosine terms share them).
  Spectrum diffuse_term(double cos_o, double cos_i) const;
  Spectrum specular_term(double lobe, double cos_o, double cos_i, double cos_ih) const;
  // The scalar factors of the normal (the cosine terms) and what makes them spectra:
  double diffuse_factor(double cos_o, double cos_i) const;              ///< the diffuse term / diffuse_scale_
  double specular_factor(double lobe, double cos_o, double cos_i) const;  ///< the specular term less Fresnel and 1/(wi·h)
  Spectrum specular_spectrum(double factor, double cos_ih) const;       ///< factor × Fresnel / (wi·h), per band

  Spectrum rd_, rs_, diffuse_scale_;  // diffuse_scale_ = 28 R_d (1 − R_s) / (23π)
  double nu_, nv_, norm_spec_, norm_pdf_;
  double p_specular_;
  bool has_diffuse_ = true;
  bool isotropic_ = false;
  unsigned int_exponent_ = 0;  // isotropic integer exponent: (n·h)^n by squaring, not pow
  double inv_exponent1_ = 1.0; // isotropic: 1/(n + 1) for sampling θ_h
};

}  // namespace glint::render
