#include "renderer/integrator/path_tracer_detail.hpp"
#include "renderer/material/wrinkle_slopes.hpp"
#include "renderer/sampling/sincos.hpp"

namespace glint::render {

namespace path_tracer_detail {

// Σ over the lattice of f(n(s)) cos θ_i(n(s)) · D(s)/q(s), divided by the lattice size: an
// unbiased estimate of ∫ D(s) f cos ds. The slopes s are drawn from the defensive mixture
// q = α·D + (1 − α)·G: G is the Gaussian approximation of D(s)·lobe(s), the lobe being the
// glossy peak (n·h)^N ≈ exp(−N θ²/2) around the slope s_h that turns the normal onto the
// half-vector of wo and the Sun's centre (slope width τ = (1 + |s_h|²)/√N), widened 1.5×;
// α·D keeps the weight D/q ≤ 1/α wherever the lobe approximation is poor (diffuse parts,
// grazing half-vectors). Off the specular direction, where only the tail of D lights the
// observer, drawing from D alone would hit the lobe with a few normals in a thousand.
Spectrum wrinkle_averaged_brdf_cos(const Interaction& it, const Vec3& wi, const Vec3& sun_centre, int points,
                                   int generator) {
  constexpr double kAlpha = 0.15;
  const double sigma = it.wrinkles->rms_slope;
  const Vec3 h = (it.wo + sun_centre).normalized();
  const Vec3 hl = it.wrinkle_axes.to_local(h);
  double mu_u = 0.0, mu_v = 0.0, sd = sigma, alpha = 1.0;
  if (it.lobe_exponent > 0.0 && hl.z() > 0.1) {
    const double shu = -hl.x() / hl.z(), shv = -hl.y() / hl.z();
    const double tau = (1.0 + shu * shu + shv * shv) / std::sqrt(it.lobe_exponent);
    const double k = sigma * sigma / (sigma * sigma + tau * tau);
    mu_u = shu * k, mu_v = shv * k;
    sd = 1.5 * std::sqrt(k) * tau;
    alpha = kAlpha;
  }
  const double inv_sigma = 1.0 / sigma, g_norm = 1.0 / (2.0 * kPi * sd * sd);
  // An isotropic BxDF needs only the cosines of wo, wi and their half vector with each normal:
  // with the three in the field's axes once, a normal costs a few products instead of a frame
  // and two changes of basis.
  const bool by_cosines = it.isotropic && it.bxdf->isotropic();
  Vec3 o_a, i_a, h_a;
  double cos_ih = 0.0;
  if (by_cosines) {
    const Vec3 hb = (it.wo + wi).normalized();
    o_a = it.wrinkle_axes.to_local(it.wo), i_a = it.wrinkle_axes.to_local(wi), h_a = it.wrinkle_axes.to_local(hb);
    cos_ih = wi.dot(hb);
  }
  const WrinkleSlopeLaw& law = wrinkle_slope_law();
  Spectrum sum;
  BxDF::CosineTerms terms;  // by cosines: Σ of the normals' terms, one spectrum at the end
  for (int m = 0; m < points; ++m) {
    double u1 = it.wrinkle_shift.x + static_cast<double>(m) / points;
    double u2 = it.wrinkle_shift.y + static_cast<double>((m * generator) % points) / points;
    u1 -= std::floor(u1), u2 -= std::floor(u2);
    double su, sv, g;
    if (u1 < alpha) {  // from D
      su = sigma * law.quantile(u1 / alpha), sv = sigma * law.quantile(u2);
      const double du = su - mu_u, dv = sv - mu_v;
      g = alpha < 1.0 ? g_norm * std::exp(-(du * du + dv * dv) / (2.0 * sd * sd)) : 0.0;
    } else {           // from G (Box–Muller: the radius from e = the uniform, so G there is g_norm · e)
      const double e = std::max(1e-300, (u1 - alpha) / (1.0 - alpha));
      const double r = sd * std::sqrt(-2.0 * std::log(e));
      const SinCos a = sincos_turns(u2);
      su = mu_u + r * a.c, sv = mu_v + r * a.s;
      g = g_norm * e;
    }
    const double d = law.density_at(su * inv_sigma) * law.density_at(sv * inv_sigma) * inv_sigma * inv_sigma;
    if (!(d > 0.0)) continue;
    const double weight = d / (alpha * d + (1.0 - alpha) * g);
    if (by_cosines) {
      // n = (z − su x − sv y)/√(1 + su² + sv²); one facing away from wo falls back to z, as
      // in Interaction::wrinkle_normal
      const double inv_len = 1.0 / std::sqrt(1.0 + su * su + sv * sv);
      double cos_o = (o_a.z() - su * o_a.x() - sv * o_a.y()) * inv_len, cos_i, cos_h;
      if (cos_o > 0.0) {
        cos_i = (i_a.z() - su * i_a.x() - sv * i_a.y()) * inv_len;
        cos_h = (h_a.z() - su * h_a.x() - sv * h_a.y()) * inv_len;
      } else {
        cos_o = o_a.z(), cos_i = i_a.z(), cos_h = h_a.z();
      }
      if (!(cos_i > 0.0)) continue;
      const BxDF::CosineTerms t = it.bxdf->cosine_terms(cos_o, cos_i, cos_h);
      terms.specular += t.specular * cos_i * weight, terms.diffuse += t.diffuse * cos_i * weight;
    } else {
      const Vec3 nm = it.wrinkle_normal(su, sv);
      const ShadingFrame fm = it.isotropic ? ShadingFrame::from_normal(nm) : ShadingFrame::from_normal_tangent(nm, it.tangent);
      const Vec3 wi_m = fm.to_local(wi);
      const double cos_i = wi_m.z();
      if (!(cos_i > 0.0)) continue;
      const Spectrum f = it.bxdf->f(fm.to_local(it.wo), wi_m);
      if (!f.is_black()) sum += f * static_cast<float>(cos_i * weight);
    }
  }
  if (by_cosines) sum = it.bxdf->from_cosine_terms(cos_ih, terms);
  return sum * static_cast<float>(1.0 / points);
}

// A fixed stand-in for the density of BRDF sampling at a wrinkled point, marginalised over the
// field's normals: the lobe (n·h)^N about one normal, convolved with the slope law about the
// unperturbed normal n0, is close to a Gaussian in the half vector of per-axis variance
// 1/N + σ_s²; plus 5% cosine-weighted so it never vanishes. Only the MIS weights of
// wrinkled_continuation_weight use it, and they sum to one whatever it is: it sets how well
// the techniques are combined, not the mean.
double wrinkled_brdf_pdf_proxy(const Interaction& it, const Vec3& wi) {
  const Vec3& n0 = it.wrinkle_axes.z;
  const double cos_i = n0.dot(wi);
  const double diffuse = std::max(0.0, cos_i) * kInvPi;
  if (!(it.lobe_exponent > 0.0)) return diffuse;
  const Vec3 h = (it.wo + wi).normalized();
  const double var = 1.0 / it.lobe_exponent + it.wrinkles->rms_slope * it.wrinkles->rms_slope;
  const double th = std::acos(std::clamp(h.dot(n0), -1.0, 1.0));
  const double lobe = std::exp(-0.5 * th * th / var) / (2.0 * kPi * var) / (4.0 * std::max(1e-9, std::abs(it.wo.dot(h))));
  return 0.95 * lobe + 0.05 * diffuse;
}

}  // namespace path_tracer_detail

// The continuation's path-weight factor at a wrinkled point (statistical wrinkles). The
// surface's BRDF there is the field's average f̄ = E_n[f(n)] (wrinkle_averaged_brdf_cos), and
// a direction toward a mirror image or a glint face must be weighed by f̄, not by f at the
// point's one drawn normal: that f is a narrow lobe about a random normal, so a guided
// direction met it one time in hundreds with a huge weight (Sun → cover glass → bus →
// observer, docs/renderer.md). One-sample MIS with fixed weights w_t = c_t p_t / Σ c_k p_k
// (the BRDF technique's density replaced by wrinkled_brdf_pdf_proxy, which is deterministic):
// a guided direction weighs f̄ cos / Σ c_k p_k (f̄ by the kWrinkleNormals lattice); a BRDF-sampled one
// f cos · p̃ / (Σ c_k p_k · p(wi | drawn normal)). Each technique is unbiased for its w_t-share
// and the w_t sum to one, so the estimate is unbiased.
Spectrum PathTracer::wrinkled_continuation_weight(const EpochContext& ctx, const Interaction& it, const Vec3& wi_l,
                                                  const Vec3& wi, bool brdf_sampled) const {
  const double p_proxy = wrinkled_brdf_pdf_proxy(it, wi);
  const double denom = ctx.continuation_pdf(p_proxy, wi, it.p_off, it.mirrors, it.shares);
  if (!(denom > 0.0)) return Spectrum();
  if (!brdf_sampled) return wrinkle_averaged_brdf_cos(it, wi, wi) * static_cast<float>(1.0 / denom);
  if (!(wi_l.z() > 0.0)) return Spectrum();
  double pdf_b = 0.0;
  const Spectrum f = it.bxdf->f_pdf(it.wo_l, wi_l, pdf_b);
  if (!(pdf_b > 0.0) || f.is_black()) return Spectrum();
  // (with no guided technique at this epoch p_proxy / denom = 1: plain BRDF sampling)
  return f * static_cast<float>(wi_l.z() * p_proxy / (denom * pdf_b));
}

}  // namespace glint::render
