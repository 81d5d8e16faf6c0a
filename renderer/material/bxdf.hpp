#pragma once
// BxDF interface (pbrt-v4 style): reflection only, in the local shading frame (z = normal).
// f(wo, wi) is the BRDF value per band [1/sr]; sample() returns a direction with its BRDF
// value and solid-angle pdf, or nothing when the sample is invalid (below the horizon);
// pdf() is the density sample() uses. wo and wi point away from the surface.
#include <optional>

#include "dynamics/core/constants.hpp"
#include "renderer/material/frame.hpp"
#include "renderer/material/spectrum.hpp"

namespace glint::render {

struct BSDFSample {
  Spectrum f;   ///< BRDF value [1/sr]
  Vec3 wi;      ///< sampled direction, local frame, unit
  double pdf;   ///< [1/sr] solid-angle density of wi
};

class BxDF {
 public:
  virtual ~BxDF() = default;
  virtual Spectrum f(const Vec3& wo, const Vec3& wi) const = 0;
  /// uc: 1D sample for lobe selection; u1, u2: 2D sample for the direction. All in [0,1).
  std::optional<BSDFSample> sample(const Vec3& wo, double uc, double u1, double u2) const {
    const auto wi = sample_wi(wo, uc, u1, u2);
    if (!wi) return std::nullopt;
    const double p = pdf(wo, *wi);
    if (!(p > 0.0)) return std::nullopt;
    return BSDFSample{f(wo, *wi), *wi, p};
  }
  /// The direction of sample() alone, so callers that may discard it skip f and pdf.
  virtual std::optional<Vec3> sample_wi(const Vec3& wo, double uc, double u1, double u2) const = 0;
  virtual double pdf(const Vec3& wo, const Vec3& wi) const = 0;
  /// Whether sample_wi() reads uc (a choice between lobes); if not, callers may skip drawing it.
  virtual bool uses_lobe_sample() const { return true; }
  /// f and pdf together (implementations share the half-vector work); same values as f(), pdf().
  virtual Spectrum f_pdf(const Vec3& wo, const Vec3& wi, double& pdf_out) const {
    pdf_out = pdf(wo, wi);
    return f(wo, wi);
  }
  /// The part of f that varies slowly with direction (a diffuse term; zero by default): it
  /// is smooth over the Sun's disk and across a facet, so the unshadowed direct light it gives
  /// serves the path tracer as a control variate (direct_control_variate.hpp).
  virtual Spectrum f_smooth(const Vec3&, const Vec3&) const { return {}; }
  /// Whether f depends on the normal n only through the cosines f_cosines() takes (no
  /// tangent): then a caller that varies n with wo and wi fixed (the statistical wrinkles'
  /// average, wrinkled_shading.cpp) skips building a shading frame per normal.
  virtual bool isotropic() const { return false; }
  /// An isotropic f from n·wo, n·wi, n·h and wi·h (h the unit half vector of wo and wi) in two
  /// steps: the scalar terms of the normal (from the first three; wi·h does not depend on n),
  /// then f = specular · S(wi·h) + diffuse · D with spectra S and D that do not depend on n.
  /// With wo and wi fixed, as in the wrinkle average, a sum over normals therefore adds two
  /// scalars per normal and makes one spectrum at the end (the terms are linear in f). Only
  /// meaningful when isotropic().
  struct CosineTerms {
    double specular = 0.0, diffuse = 0.0;
  };
  virtual CosineTerms cosine_terms(double /*cos_o*/, double /*cos_i*/, double /*cos_h*/) const {
    return {};
  }
  virtual Spectrum from_cosine_terms(double /*cos_ih*/, const CosineTerms& /*terms*/) const { return {}; }
  /// f in the frame of that n: the same value as f() there (to rounding).
  Spectrum f_cosines(double cos_o, double cos_i, double cos_h, double cos_ih) const {
    return from_cosine_terms(cos_ih, cosine_terms(cos_o, cos_i, cos_h));
  }
};

using glint::kPi;
constexpr double kInvPi = 1.0 / kPi;

/// Cosine-weighted hemisphere direction (Malley's method, concentric disk).
Vec3 sample_cosine_hemisphere(double u1, double u2);

}  // namespace glint::render
