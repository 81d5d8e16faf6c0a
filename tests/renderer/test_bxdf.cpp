// BxDF checks against independent quantities: chi² of sampled directions vs the pdf,
// the pdf's normalisation vs the accepted-sample fraction, reciprocity, the energy bound,
// and the closed-form directional albedo of the Ashikhmin–Shirley diffuse term.
#include <catch2/catch.hpp>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "dynamics/core/error.hpp"
#include "renderer/material/ashikhmin_shirley.hpp"
#include "renderer/material/lambert.hpp"
#include "renderer/material/macro_roughness.hpp"
#include "renderer/material/material.hpp"
#include "renderer/sampling/sampler.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using glint::render::test::hashed_uniform;

namespace {

Vec3 dir_from(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}


// Chi² test (pbrt-v4 style): histogram of sampled directions over (cosθ, φ) cells vs the
// integral of the pdf over each cell; cells with small expectation are pooled.
double chi2_p_value(const BxDF& bxdf, const Vec3& wo, int n_samples) {
  const int nt = 16, np = 32, sub = 8;
  std::vector<double> observed(nt * np, 0.0), expected(nt * np, 0.0);
  for (int i = 0; i < n_samples; ++i) {
    auto s = bxdf.sample(wo, hashed_uniform(i, 1), hashed_uniform(i, 2), hashed_uniform(i, 3));
    if (!s) continue;
    const double ct = std::min(std::max(s->wi.z(), 0.0), 1.0 - 1e-12);
    double phi = std::atan2(s->wi.y(), s->wi.x());
    if (phi < 0) phi += 2 * kPi;
    const int it = std::min(nt - 1, static_cast<int>(ct * nt));
    const int ip = std::min(np - 1, static_cast<int>(phi / (2 * kPi) * np));
    observed[it * np + ip] += 1.0;
  }
  for (int it = 0; it < nt; ++it)
    for (int ip = 0; ip < np; ++ip) {
      double acc = 0.0;
      for (int a = 0; a < sub; ++a)
        for (int b = 0; b < sub; ++b) {
          const double ct = (it + (a + 0.5) / sub) / nt;
          const double phi = (ip + (b + 0.5) / sub) / np * 2 * kPi;
          const double st = std::sqrt(1 - ct * ct);
          acc += bxdf.pdf(wo, Vec3(st * std::cos(phi), st * std::sin(phi), ct));
        }
      // cell solid angle = (1/nt)(2π/np), split into sub² parts
      expected[it * np + ip] = acc / (sub * sub) * (1.0 / nt) * (2 * kPi / np) * n_samples;
    }
  double chi2 = 0.0, pool_o = 0.0, pool_e = 0.0;
  int dof = -1;
  for (size_t k = 0; k < observed.size(); ++k) {
    if (expected[k] < 5.0) {
      pool_o += observed[k];
      pool_e += expected[k];
    } else {
      chi2 += (observed[k] - expected[k]) * (observed[k] - expected[k]) / expected[k];
      ++dof;
    }
  }
  if (pool_e >= 5.0) {
    chi2 += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
    ++dof;
  }
  boost::math::chi_squared dist(dof);
  return 1.0 - boost::math::cdf(dist, chi2);
}

// ∫ f cos dω by importance sampling with the BxDF's own sampler (unbiased given a correct pdf).
double albedo_mc(const BxDF& bxdf, const Vec3& wo, int n, int band = 0) {
  double acc = 0.0;
  for (int i = 0; i < n; ++i) {
    PixelSampler ps(77, static_cast<std::uint32_t>(i));
    const Sample2 a = ps.get2d(0), b = ps.get2d(1);
    auto s = bxdf.sample(wo, b.x, a.x, a.y);
    if (s) acc += s->f[band] * s->wi.z() / s->pdf;
  }
  return acc / n;
}

}  // namespace

TEST_CASE("Ashikhmin-Shirley sampling matches its pdf (chi², p > 1e-3)", "[bxdf]") {
  struct Case { double rd, rs, nu, nv, theta_o; };
  for (Case c : {Case{0.5, 0.3, 10, 10, 0.3}, Case{0.0, 0.8, 20, 200, 0.9}, Case{0.6, 0.1, 100, 30, 1.3},
                 Case{0.0, 1.0, 5, 5, 0.0}}) {
    AshikhminShirley as(Spectrum(float(c.rd)), Spectrum(float(c.rs)), c.nu, c.nv);
    const double p = chi2_p_value(as, dir_from(c.theta_o, 0.4), 200000);
    INFO("nu=" << c.nu << " nv=" << c.nv << " theta_o=" << c.theta_o << " p=" << p);
    CHECK(p > 1e-3);
  }
  Lambert lam(Spectrum(0.5f));
  CHECK(chi2_p_value(lam, dir_from(0.7, 0.0), 100000) > 1e-3);
}

TEST_CASE("pdf integrates to the fraction of valid samples (±0.5%)", "[bxdf]") {
  for (double nu : {5.0, 50.0, 300.0}) {
    AshikhminShirley as(Spectrum(0.3f), Spectrum(0.5f), nu, 2 * nu);
    for (double theta_o : {0.0, 0.6, 1.2}) {
      const Vec3 wo = dir_from(theta_o, 0.2);
      // quadrature over the hemisphere in (cosθ, φ), fine enough for lobes of width ~1/√n
      const int nt = 800, np = 800;
      double integral = 0.0;
      for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
          const double ct = (i + 0.5) / nt, phi = (j + 0.5) / np * 2 * kPi, st = std::sqrt(1 - ct * ct);
          integral += as.pdf(wo, Vec3(st * std::cos(phi), st * std::sin(phi), ct));
        }
      integral *= (1.0 / nt) * (2 * kPi / np);
      int valid = 0;
      const int n = 200000;
      for (int k = 0; k < n; ++k) valid += as.sample(wo, hashed_uniform(k, 7), hashed_uniform(k, 8), hashed_uniform(k, 9)).has_value();
      INFO("nu=" << nu << " theta_o=" << theta_o << " ∫pdf=" << integral << " valid=" << double(valid) / n);
      CHECK(integral == Approx(double(valid) / n).epsilon(0.005));
      CHECK(integral <= 1.0 + 0.005);
    }
  }
}

TEST_CASE("Ashikhmin-Shirley is reciprocal (rel 1e-6)", "[bxdf]") {
  AshikhminShirley as(Spectrum(0.4f), Spectrum(0.3f), 30, 300);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = dir_from(std::acos(hashed_uniform(i, 1)), 2 * kPi * hashed_uniform(i, 2));
    const Vec3 b = dir_from(std::acos(hashed_uniform(i, 3)), 2 * kPi * hashed_uniform(i, 4));
    const double fab = as.f(a, b)[0], fba = as.f(b, a)[0];
    REQUIRE(fab == Approx(fba).epsilon(1e-6));
  }
}

TEST_CASE("directional albedo <= 1 (+1%) over incidence angles and exponents", "[bxdf]") {
  for (double n : {1.0, 10.0, 100.0, 1000.0, 10000.0})
    for (double theta_o : {0.0, 0.5, 1.0, 1.4, 1.55}) {
      AshikhminShirley spec(Spectrum(0.0f), Spectrum(1.0f), n, n);
      AshikhminShirley both(Spectrum(1.0f), Spectrum(0.05f), n, n);
      const Vec3 wo = dir_from(theta_o, 0.0);
      const double a1 = albedo_mc(spec, wo, 1 << 14), a2 = albedo_mc(both, wo, 1 << 14);
      INFO("n=" << n << " theta_o=" << theta_o << " albedo(spec)=" << a1 << " albedo(diff+spec)=" << a2);
      CHECK(a1 <= 1.01);
      CHECK(a2 <= 1.01);
    }
  // A near-mirror at normal incidence keeps almost all energy (the R²/4 sphere test relies on it).
  AshikhminShirley mirror(Spectrum(0.0f), Spectrum(1.0f), 1e4, 1e4);
  CHECK(albedo_mc(mirror, Vec3(0, 0, 1), 1 << 14) == Approx(1.0).epsilon(0.01));
  Lambert lam(Spectrum(0.5f));
  CHECK(albedo_mc(lam, dir_from(0.8, 0.0), 1 << 12) == Approx(0.5).epsilon(1e-3));
}

TEST_CASE("diffuse term albedo = R_d (1-R_s) [1 - (1 - cos θ_i/2)^5] (rel 1e-4)", "[bxdf]") {
  const double rd = 0.8, rs = 0.3;
  AshikhminShirley as(Spectrum(float(rd)), Spectrum(float(rs)), 10, 10);
  for (double theta : {0.0, 0.4, 0.9, 1.3, 1.5}) {
    const Vec3 wi = dir_from(theta, 1.0);
    const int nt = 2000;
    double acc = 0.0;  // f_d is isotropic in φ, so ∫ f cos dω = 2π ∫ f(μ) μ dμ
    for (int k = 0; k < nt; ++k) {
      const double mu = (k + 0.5) / nt;
      acc += as.f_diffuse(Vec3(std::sqrt(1 - mu * mu), 0, mu), wi)[0] * mu;
    }
    acc *= 2 * kPi / nt;
    const double closed = rd * (1 - rs) * (1 - std::pow(1 - std::cos(theta) / 2, 5));
    INFO("theta=" << theta << " quadrature=" << acc << " closed form=" << closed);
    CHECK(acc == Approx(closed).epsilon(1e-4));
  }
}

TEST_CASE("bit reversal equals the bit-by-bit loop (exact)", "[sampling]") {
  for (std::uint64_t k = 0; k < 200000; ++k) {
    const auto x = static_cast<std::uint32_t>(k < 100000 ? k : mix64(k));
    std::uint32_t r = 0;
    for (int b = 0; b < 32; ++b) r |= ((x >> b) & 1u) << (31 - b);
    REQUIRE(reverse_bits32(x) == r);
  }
}

TEST_CASE("fast Sobol dimension 1 equals the generator-matrix loop (exact)", "[sampling]") {
  for (std::uint64_t k = 0; k < 200000; ++k) {
    const auto i = static_cast<std::uint32_t>(k < 100000 ? k : mix64(k));
    REQUIRE(reverse_bits32(sobol_dim1_reversed(i)) == sobol_dim1(i));
  }
}

TEST_CASE("Sobol pairs are (0,m,2)-nets for every power-of-two prefix", "[sampling]") {
  for (std::uint64_t key : {std::uint64_t{1}, std::uint64_t{12345}, PixelSampler::pixel_key(9, 3, 77)})
    for (std::uint32_t pair : {0u, 1u, 5u}) {
      const int m = 4, n = 1 << m;
      for (int k = 0; k <= m; ++k) {  // cells of 2^k × 2^(m-k)
        std::vector<int> count(n, 0);
        for (int i = 0; i < n; ++i) {
          Sample2 s = PixelSampler(key, static_cast<std::uint32_t>(i)).get2d(pair);
          const int cx = static_cast<int>(s.x * (1 << k)), cy = static_cast<int>(s.y * (1 << (m - k)));
          ++count[cx * (1 << (m - k)) + cy];
        }
        for (int c : count) REQUIRE(c == 1);
      }
    }
}

TEST_CASE("macroscopic roughness has the stated RMS slope (±10%)", "[bxdf]") {
  MacroRoughness mr{0.1, 0.05};
  double s2x = 0, s2y = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      auto s = mr.slopes(i * 0.0173, j * 0.0191);  // a 3.5 m patch, 70 wavelengths
      s2x += s.x() * s.x();
      s2y += s.y() * s.y();
    }
  CHECK(std::sqrt(s2x / (n * n)) == Approx(0.1).epsilon(0.1));
  CHECK(std::sqrt(s2y / (n * n)) == Approx(0.1).epsilon(0.1));
  // deterministic: same point, same normal
  ShadingFrame f = ShadingFrame::from_normal(Vec3(0, 0, 1));
  CHECK((mr.perturb(f, Vec3(0.3, 0.2, 0)) - mr.perturb(f, Vec3(0.3, 0.2, 0))).norm() == 0.0);
}

TEST_CASE("material library loads every asset and rejects bad files", "[material]") {
  auto lib = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  for (const char* name : {"mli", "solar_cell", "graphite", "aluminium_tape", "aluminised_kapton", "white_paint",
                           "bare_aluminium", "lambert50", "mirror"})
    CHECK(lib.contains(name));
  CHECK_THROWS_AS(lib.get("unobtainium"), glint::InputError);
  CHECK(lib.get("aluminised_kapton").rs[band_index("U")] == Approx(0.30f));
}

TEST_CASE("f_pdf equals f and pdf (rel 1e-12)", "[bxdf]") {
  AshikhminShirley as(Spectrum(0.4f), Spectrum(0.3f), 30, 300);
  AshikhminShirley iso(Spectrum(0.0f), Spectrum(0.9f), 500, 500);
  for (const AshikhminShirley* m : {&as, &iso})
    for (int i = 0; i < 2000; ++i) {
      const Vec3 a = dir_from(std::acos(hashed_uniform(i, 11)), 2 * kPi * hashed_uniform(i, 12));
      const Vec3 b = dir_from(std::acos(hashed_uniform(i, 13)), 2 * kPi * hashed_uniform(i, 14));
      double p = -1;
      const Spectrum f = m->f_pdf(a, b, p);
      REQUIRE(p == Approx(m->pdf(a, b)).epsilon(1e-12));
      REQUIRE(f[0] == Approx(m->f(a, b)[0]).epsilon(1e-6));
    }
}

// The cosine form (the wrinkle average's fast path) against f() in the frame of a normal
// drawn at random: the same BRDF whichever way it is evaluated.
TEST_CASE("f_cosines equals f in the normal's frame (rel 1e-9)", "[bxdf]") {
  const AshikhminShirley glossy(Spectrum(0.3f), Spectrum(0.6f), 120, 120);   // integer exponent
  const AshikhminShirley fractional(Spectrum(0.1f), Spectrum(0.8f), 57.5, 57.5);
  const AshikhminShirley mirror_like(Spectrum(0.0f), Spectrum(0.9f), 5000, 5000);  // no diffuse term
  const Lambert lambert(Spectrum(0.5f));
  REQUIRE_FALSE(AshikhminShirley(Spectrum(0.3f), Spectrum(0.6f), 30, 300).isotropic());
  int compared = 0;
  for (const BxDF* m : std::initializer_list<const BxDF*>{&glossy, &fractional, &mirror_like, &lambert}) {
    REQUIRE(m->isotropic());
    for (int i = 0; i < 4000; ++i) {
      const Vec3 n = dir_from(std::acos(2 * hashed_uniform(i, 21) - 1), 2 * kPi * hashed_uniform(i, 22));
      const Vec3 wo = dir_from(std::acos(2 * hashed_uniform(i, 23) - 1), 2 * kPi * hashed_uniform(i, 24));
      // half the pairs near the specular direction, where the lobe is not negligible
      Vec3 wi = dir_from(std::acos(2 * hashed_uniform(i, 25) - 1), 2 * kPi * hashed_uniform(i, 26));
      if (i % 2) wi = (2 * n.dot(wo) * n - wo + 0.05 * wi).normalized();
      const ShadingFrame fr = ShadingFrame::from_normal(n);
      const Spectrum ref = m->f(fr.to_local(wo), fr.to_local(wi));
      const Vec3 h = (wo + wi).normalized();
      const Spectrum got = m->f_cosines(n.dot(wo), n.dot(wi), n.dot(h), wi.dot(h));
      REQUIRE(got[0] == Approx(ref[0]).epsilon(1e-9).margin(1e-300));
      if (ref[0] > 0) ++compared;
    }
  }
  REQUIRE(compared > 3000);  // most pairs were above both horizons and lit
}
