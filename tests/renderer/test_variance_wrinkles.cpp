// Statistical wrinkles (issue #12): the path tracer renders the wrinkle field of
// macro_roughness.hpp as its law of normals (wrinkle_slopes.hpp) instead of its pattern. Checked
// here: the law against closed-form moments and against the explicit field sampled over a
// large area; and the mean it renders against the explicit pattern's on a plate much larger
// than the wavelength, by deterministic quadratures (no Monte Carlo), so that the two
// treatments agree to a stated tolerance. (The renderer's own estimate of the statistical mean
// is judged against a quadrature in test_variance_calibration.cpp.)
#include <catch2/catch.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "renderer/integrator/path_tracer.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/material/wrinkle_slopes.hpp"
#include "renderer/sampling/hash.hpp"
#include "renderer/scene/model_source.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

TEST_CASE("the wrinkle slope law has the closed-form moments of ½ Σ cos φ_k", "[variance][wrinkles]") {
  // X = ½ Σ_{k=1..8} cos φ_k: E X = 0, E X² = 1, E X⁴ = (8·3/8 + 3·8·7·¼)/16 = 45/16.
  const int n = 200000;
  double m1 = 0, m2 = 0, m4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = wrinkle_slope_quantile((i + 0.5) / n);
    m1 += x, m2 += x * x, m4 += x * x * x * x;
  }
  m1 /= n, m2 /= n, m4 /= n;
  CHECK(std::abs(m1) < 1e-6);
  CHECK(m2 == Approx(1.0).epsilon(2e-3));
  CHECK(m4 == Approx(45.0 / 16.0).epsilon(5e-3));
  CHECK(wrinkle_slope_quantile(0.0) >= -4.0);
  CHECK(wrinkle_slope_quantile(1.0) <= 4.0);
  // the density integrates to 1 and is the derivative of the quantile's inverse
  double integral = 0;
  for (int i = 0; i < 16000; ++i) integral += wrinkle_slope_density(-4.0 + (i + 0.5) * 8.0 / 16000) * 8.0 / 16000;
  CHECK(integral == Approx(1.0).epsilon(1e-3));
  for (double u : {0.05, 0.3, 0.5, 0.8, 0.97}) {
    const double x = wrinkle_slope_quantile(u), dx = 1e-4;
    const double pdf_numeric = 2 * dx / (wrinkle_slope_quantile(u + dx) - wrinkle_slope_quantile(u - dx));
    CHECK(wrinkle_slope_density(x) == Approx(pdf_numeric).epsilon(0.02));
  }
}

TEST_CASE("the wrinkle slope quantile inverts the law's CDF everywhere, guide-table seams included", "[variance][wrinkles]") {
  // F from the density by a fine midpoint sum (cells of 10⁻⁴ against the law's bins of
  // 1/256: |error| < 10⁻⁴), then F(Q(u)) = u at and beside every multiple of 1/4096, where the
  // quantile's search starts from a new entry of its guide table, and Q never decreases.
  const double x0 = -4.0, h = 1e-4;
  const int m = 80000;
  std::vector<double> cum(m + 1, 0.0);
  for (int i = 0; i < m; ++i) cum[i + 1] = cum[i] + wrinkle_slope_density(x0 + (i + 0.5) * h) * h;
  auto cdf = [&](double x) {
    const double c = std::clamp((x - x0) / h, 0.0, static_cast<double>(m));
    const int i = std::min(m - 1, static_cast<int>(c));
    return cum[i] + (c - i) * (cum[i + 1] - cum[i]);
  };
  double worst = 0.0, prev = -1e300;
  bool monotone = true;
  for (int j = 0; j <= 4096; ++j) {
    const double u = j / 4096.0;
    for (double v : {std::nextafter(u, 0.0), u, std::nextafter(u, 1.0)}) {
      if (v < 0.0 || v > 1.0) continue;
      const double q = wrinkle_slope_quantile(v);
      monotone = monotone && q >= prev;
      prev = q;
      worst = std::max(worst, std::abs(cdf(q) - v));
    }
  }
  INFO("max |F(Q(u)) - u| = " << worst);
  CHECK(monotone);
  CHECK(worst < 1e-4);
}

TEST_CASE("the explicit wrinkle field over a large area follows the slope law", "[variance][wrinkles]") {
  // Kolmogorov–Smirnov distance between the explicit field's slopes at hashed points of a
  // 200 λ × 200 λ square and the law: ≤ 0.01 (the finite area and 4·10⁴ points: ~0.005).
  const MacroRoughness r{1.0, 1.0};
  const int n = 40000;
  std::vector<double> su, sv;
  for (int i = 0; i < n; ++i) {
    const double x = 200.0 * ((hash_combine(11, static_cast<std::uint64_t>(i)) >> 11) * 0x1p-53);
    const double y = 200.0 * ((hash_combine(12, static_cast<std::uint64_t>(i)) >> 11) * 0x1p-53);
    const Eigen::Vector2d s = r.slopes(x, y);
    su.push_back(s.x()), sv.push_back(s.y());
  }
  for (auto* v : {&su, &sv}) {
    std::sort(v->begin(), v->end());
    double ks = 0;
    for (int q = 1; q < 200; ++q) {  // compare quantiles: |F_emp(Q(u)) − u|
      const double x = wrinkle_slope_quantile(q / 200.0);
      const double f = static_cast<double>(std::lower_bound(v->begin(), v->end(), x) - v->begin()) / n;
      ks = std::max(ks, std::abs(f - q / 200.0));
    }
    INFO("KS distance " << ks);
    CHECK(ks <= 0.01);
  }
  // the two components are independent: correlation ~ 0
  double c = 0;
  for (int i = 0; i < n; ++i) {
    const double x = 200.0 * ((hash_combine(11, static_cast<std::uint64_t>(i)) >> 11) * 0x1p-53);
    const double y = 200.0 * ((hash_combine(12, static_cast<std::uint64_t>(i)) >> 11) * 0x1p-53);
    const Eigen::Vector2d s = r.slopes(x, y);
    c += s.x() * s.y();
  }
  CHECK(std::abs(c / n) <= 0.03);
}

namespace {

// Direct-light intensity of a plate (side `side`, +z, centred) per unit irradiance, the Sun a
// point at its disk's centre (the lobes here are ≥ 10× wider than the disk; both treatments
// get the same approximation). Explicit: midpoint rule over a g × g grid of the plate.
// Statistical: the plate's area times the midpoint rule over a g × g grid of quantiles.
double plate_intensity(const Material& mat, double side, const Vec3& sun, const Vec3& obs, int g, WrinkleMode mode) {
  const auto bxdf = mat.make_bxdf({band_index("V")});
  const ShadingFrame facet = ShadingFrame::from_normal_tangent(Vec3::UnitZ(), Vec3::UnitX());
  double total = 0.0;
  for (int a = 0; a < g; ++a)
    for (int b = 0; b < g; ++b) {
      const Vec3 ns = mode == WrinkleMode::explicit_field
                          ? mat.roughness->perturb(facet, Vec3(-0.5 * side + (a + 0.5) * side / g,
                                                               -0.5 * side + (b + 0.5) * side / g, 0.0))
                          : statistical_wrinkle_normal(facet, mat.roughness->rms_slope, (a + 0.5) / g, (b + 0.5) / g);
      const Vec3 n = ns.dot(obs) > 0.0 ? ns : Vec3::UnitZ();
      const ShadingFrame f = ShadingFrame::from_normal_tangent(n, Vec3::UnitX());
      const Vec3 wi = f.to_local(sun), wo = f.to_local(obs);
      if (wi.z() > 0.0) total += bxdf->f(wo, wi)[0] * wi.z();
    }
  return total / (static_cast<double>(g) * g) * side * side * obs.z();
}

}  // namespace

TEST_CASE("statistical wrinkles give the explicit field's mean on a plate of many wavelengths", "[variance][wrinkles]") {
  // The library's wrinkled materials' parameters (mli: slope 0.08, kapton: 0.05; lobe 400);
  // a 40 λ plate, the explicit field resolved at 50 points per λ. Tolerance 2% of the
  // specular peak: the finite-area fluctuation of the pattern (which the statistical treatment
  // removes by construction) is ~1% here and grows as the plate shrinks (measured on a 10 λ
  // plate: up to ~4%, printed). Near the specular direction and in the tail of the lobe.
  for (double slope : {0.08, 0.05}) {
    Material m = Material::ashikhmin_shirley("w", 0.0, 0.6, 400, 400);
    m.roughness = MacroRoughness{slope, 0.2};
    const Vec3 sun = dir_deg(30, 10);
    const Vec3 mirror = Vec3(-sun.x(), -sun.y(), sun.z());
    const double peak = plate_intensity(m, 8.0, sun, mirror, 1200, WrinkleMode::statistical);
    for (double off_deg : {0.0, 4.0, 10.0, 20.0}) {
      const Vec3 obs = dir_deg(30 + off_deg, 190);
      const double stat = plate_intensity(m, 8.0, sun, obs, 1200, WrinkleMode::statistical);
      const double expl = plate_intensity(m, 8.0, sun, obs, 2000, WrinkleMode::explicit_field);
      const double small_stat = plate_intensity(m, 2.0, sun, obs, 600, WrinkleMode::statistical);
      const double small_expl = plate_intensity(m, 2.0, sun, obs, 1000, WrinkleMode::explicit_field);
      INFO("slope " << slope << ", " << off_deg << " deg off specular: statistical " << stat << ", explicit " << expl
                    << " (rel " << expl / stat - 1 << "); 10-wavelength plate: rel " << small_expl / small_stat - 1);
      CHECK(std::abs(expl - stat) <= 0.02 * peak);
      CHECK(std::abs(expl - stat) <= 0.05 * stat + 0.002 * peak);
    }
  }
}

TEST_CASE("statistical wrinkles cut the variance of a wrinkled glint", "[variance][wrinkles]") {
  // Same plate, same budget: the statistical treatment's true error must be well below the
  // explicit pattern's (measured: ~10× lower σ); this is the point of it, so a regression
  // that loses it fails here.
  Material m = Material::ashikhmin_shirley("m", 0.0, 0.6, 400, 400);
  m.roughness = MacroRoughness{0.08, 0.2};
  MaterialLibrary lib;
  lib.add(m);
  RenderSettings s;
  s.bands = {"V"};
  s.spp = 4;
  s.resolution = 24;
  s.max_depth = 1;
  const Model plate = make_plate(2.0, "m");
  const Pose pose = pose_model(plate);
  const Vec3 sun = dir_deg(30, 10), obs = dir_deg(36, 190);
  double rel_sigma[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const PathTracer pt(plate, lib, s, k == 0 ? WrinkleMode::explicit_field : WrinkleMode::statistical);
    for (int seed = 0; seed < 8; ++seed) {
      const auto r = pt.render(pose, {sun, obs, std::nullopt}, static_cast<std::uint64_t>(seed), nullptr);
      rel_sigma[k] += r.bands[0].sigma_m2 / r.bands[0].intensity_m2 / 8;
    }
  }
  INFO("mean reported rel σ: explicit " << rel_sigma[0] << ", statistical " << rel_sigma[1]);
  CHECK(rel_sigma[1] < 0.25 * rel_sigma[0]);
}

TEST_CASE("statistical wrinkles and facet importance are bit-identical for any thread count", "[variance][wrinkles]") {
  // GOES 8 with its real materials (wrinkled MLI and Kapton, vertex-normal sail and boom):
  // fixed and adaptive renders, 1 vs 2 threads, and two concurrent calls.
  const Model m = resolve_model(GLINT_ASSETS_DIR, "goes8");
  const MaterialLibrary lib = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  const Pose pose = pose_model(m);
  const ViewGeometry view{Vec3(0.3, -0.5, 0.8).normalized(), Vec3(0.05, -0.09, 1).normalized(), std::nullopt};
  for (double target : {0.0, 0.01}) {
    RenderSettings s;
    s.bands = {"V", "R"};
    s.spp = 4;
    s.resolution = 32;
    s.target_rel_noise = target;
    const PathTracer pt(m, lib, s);
    auto run = [&](int threads) {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
      return pt.render(pose, view, SampleKey{2, 5}, nullptr);
    };
    const RenderResult a = run(1), b = run(2);
    RenderResult c1, c2;
    tbb::parallel_invoke([&] { c1 = pt.render(pose, view, SampleKey{2, 5}, nullptr); },
                         [&] { c2 = pt.render(pose, view, SampleKey{2, 5}, nullptr); });
    for (size_t k = 0; k < 2; ++k) {
      CHECK(a.bands[k].intensity_m2 == b.bands[k].intensity_m2);
      CHECK(a.bands[k].sigma_m2 == b.bands[k].sigma_m2);
      CHECK(a.bands[k].intensity_m2 == c1.bands[k].intensity_m2);
      CHECK(c1.bands[k].intensity_m2 == c2.bands[k].intensity_m2);
      CHECK(a.bands[k].intensity_m2 > 0.0);
    }
    CHECK(a.rays == b.rays);
  }
}
