#include "renderer/material/ashikhmin_shirley.hpp"

#include <algorithm>
#include <cmath>

#include "renderer/sampling/sincos.hpp"

namespace glint::render {

namespace {
inline double pow5(double x) { double x2 = x * x; return x2 * x2 * x; }
// x^n by binary exponentiation: ≤ 2 log2(n) multiplications, relative error ~log2(n) ulp,
// several times cheaper than libm pow in the shading hot loop.
inline double pow_uint(double x, unsigned n) {
  double r = 1.0;
  for (; n; n >>= 1, x *= x)
    if (n & 1u) r *= x;
  return r;
}
}  // namespace

AshikhminShirley::AshikhminShirley(const Spectrum& rd, const Spectrum& rs, double nu, double nv)
    : rd_(rd), rs_(rs), nu_(nu), nv_(nv) {
  for (int b = 0; b < kMaxBands; ++b)
    diffuse_scale_[b] = static_cast<float>(28.0 * rd[b] * (1.0 - rs[b]) / (23.0 * kPi));
  norm_spec_ = std::sqrt((nu + 1.0) * (nv + 1.0)) / (8.0 * kPi);
  norm_pdf_ = std::sqrt((nu + 1.0) * (nv + 1.0)) / (2.0 * kPi);
  // Lobe choice: mean specular weight vs mean diffuse weight over the bands.
  double ws = 0.0, wd = 0.0;
  for (int b = 0; b < kMaxBands; ++b) {
    ws += rs[b];
    wd += rd[b] * (1.0 - rs[b]);
  }
  p_specular_ = (ws + wd) > 0.0 ? ws / (ws + wd) : 0.5;
  has_diffuse_ = wd > 0.0;
  isotropic_ = nu == nv;
  if (isotropic_ && nu == std::floor(nu) && nu <= 1048576.0) int_exponent_ = static_cast<unsigned>(nu);
  inv_exponent1_ = 1.0 / (nu + 1.0);
}

double AshikhminShirley::lobe(const Vec3& h) const {
  if (isotropic_) return isotropic_lobe(h.z());
  return std::pow(h.z(), exponent(h));
}

double AshikhminShirley::isotropic_lobe(double cos_h) const {
  return int_exponent_ > 0 ? pow_uint(cos_h, int_exponent_) : std::pow(cos_h, nu_);
}

double AshikhminShirley::exponent(const Vec3& h) const {
  if (isotropic_) return nu_;
  const double s2 = h.x() * h.x() + h.y() * h.y();
  if (s2 <= 0.0) return nu_;  // at h = n the power is 1 whatever the exponent
  return (nu_ * h.x() * h.x() + nv_ * h.y() * h.y()) / s2;
}

double AshikhminShirley::half_vector_pdf(const Vec3& h) const {
  if (h.z() <= 0.0) return 0.0;
  return norm_pdf_ * lobe(h);
}

double AshikhminShirley::diffuse_factor(double cos_o, double cos_i) const {
  return (1.0 - pow5(1.0 - 0.5 * cos_o)) * (1.0 - pow5(1.0 - 0.5 * cos_i));
}

Spectrum AshikhminShirley::diffuse_term(double cos_o, double cos_i) const {
  return diffuse_scale_ * static_cast<float>(diffuse_factor(cos_o, cos_i));
}

double AshikhminShirley::specular_factor(double lobe, double cos_o, double cos_i) const {
  return norm_spec_ * lobe / std::max(cos_o, cos_i);
}

Spectrum AshikhminShirley::specular_spectrum(double factor, double cos_ih) const {
  // per-band Fresnel (Schlick) in float (the result is float): one SIMD pass over the lanes
  const auto d = static_cast<float>(factor / cos_ih), schlick = static_cast<float>(pow5(1.0 - cos_ih));
  Spectrum out;
  for (int b = 0; b < kMaxBands; ++b) out[b] = d * (rs_[b] + (1.0f - rs_[b]) * schlick);
  return out;
}

Spectrum AshikhminShirley::specular_term(double lobe, double cos_o, double cos_i, double cos_ih) const {
  return specular_spectrum(specular_factor(lobe, cos_o, cos_i), cos_ih);
}

Spectrum AshikhminShirley::f_diffuse(const Vec3& wo, const Vec3& wi) const {
  if (wo.z() <= 0.0 || wi.z() <= 0.0) return {};
  return diffuse_term(wo.z(), wi.z());
}

Spectrum AshikhminShirley::f_specular(const Vec3& wo, const Vec3& wi) const {
  if (wo.z() <= 0.0 || wi.z() <= 0.0) return {};
  Vec3 h = wo + wi;
  const double len = h.norm();
  if (len == 0.0) return {};
  h /= len;
  return specular_term(lobe(h), wo.z(), wi.z(), wi.dot(h));
}

Spectrum AshikhminShirley::f(const Vec3& wo, const Vec3& wi) const {
  if (!has_diffuse_) return f_specular(wo, wi);
  return f_diffuse(wo, wi) + f_specular(wo, wi);
}

BxDF::CosineTerms AshikhminShirley::cosine_terms(double cos_o, double cos_i, double cos_h) const {
  if (cos_o <= 0.0 || cos_i <= 0.0) return {};
  return {specular_factor(isotropic_lobe(cos_h), cos_o, cos_i), has_diffuse_ ? diffuse_factor(cos_o, cos_i) : 0.0};
}

Spectrum AshikhminShirley::from_cosine_terms(double cos_ih, const CosineTerms& t) const {
  const Spectrum spec = specular_spectrum(t.specular, cos_ih);
  return has_diffuse_ ? diffuse_scale_ * static_cast<float>(t.diffuse) + spec : spec;
}

std::optional<Vec3> AshikhminShirley::sample_wi(const Vec3& wo, double uc, double u1, double u2) const {
  if (wo.z() <= 0.0) return std::nullopt;
  Vec3 wi;
  if (uc < p_specular_) {
    // φ_h in the first quadrant from eq. (9), mirrored into the quadrant u1 falls in.
    auto first_quadrant = [&](double u) {
      return std::atan(std::sqrt((nu_ + 1.0) / (nv_ + 1.0)) * std::tan(0.5 * kPi * u));
    };
    double c, s;
    if (isotropic_) {  // eq. (9) reduces to φ = 2π u1 for n_u = n_v
      const SinCos phi = sincos_turns(u1);
      c = phi.c, s = phi.s;
    } else {
      double phi;
      if (u1 < 0.25) phi = first_quadrant(4.0 * u1);
      else if (u1 < 0.5) phi = kPi - first_quadrant(4.0 * (0.5 - u1));
      else if (u1 < 0.75) phi = kPi + first_quadrant(4.0 * (u1 - 0.5));
      else phi = 2.0 * kPi - first_quadrant(4.0 * (1.0 - u1));
      c = std::cos(phi), s = std::sin(phi);
    }
    const double e = nu_ * c * c + nv_ * s * s;
    const double cos_t = std::pow(1.0 - u2, isotropic_ ? inv_exponent1_ : 1.0 / (e + 1.0));
    const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
    const Vec3 h(sin_t * c, sin_t * s, cos_t);
    const double oh = wo.dot(h);
    if (oh <= 0.0) return std::nullopt;
    wi = -wo + 2.0 * oh * h;
  } else {
    wi = sample_cosine_hemisphere(u1, u2);
  }
  if (wi.z() <= 0.0) return std::nullopt;
  return wi;
}

double AshikhminShirley::pdf(const Vec3& wo, const Vec3& wi) const {
  if (wo.z() <= 0.0 || wi.z() <= 0.0) return 0.0;
  Vec3 h = wo + wi;
  const double len = h.norm();
  double p_spec = 0.0;
  if (len > 0.0) {
    h /= len;
    const double oh = wo.dot(h);
    if (oh > 0.0) p_spec = half_vector_pdf(h) / (4.0 * oh);
  }
  return p_specular_ * p_spec + (1.0 - p_specular_) * wi.z() * kInvPi;
}

Spectrum AshikhminShirley::f_pdf(const Vec3& wo, const Vec3& wi, double& pdf_out) const {
  pdf_out = 0.0;
  if (wo.z() <= 0.0 || wi.z() <= 0.0) return {};
  Vec3 h = wo + wi;
  const double len = h.norm();
  Spectrum out = has_diffuse_ ? f_diffuse(wo, wi) : Spectrum();
  double p_spec = 0.0;
  if (len > 0.0) {
    h /= len;
    const double kh = wi.dot(h);  // = wo·h for a reflection half vector
    const double d = lobe(h);
    if (kh > 0.0) {
      out += specular_term(d, wo.z(), wi.z(), kh);
      p_spec = norm_pdf_ * d / (4.0 * kh);
    }
  }
  pdf_out = p_specular_ * p_spec + (1.0 - p_specular_) * wi.z() * kInvPi;
  return out;
}

}  // namespace glint::render
