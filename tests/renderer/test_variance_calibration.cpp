// Calibration of the reported 1σ (issue #12): over many seeds, the rms of (I − I_ref) must
// match the rms reported σ, on glints where the variance is heavy-tailed — a glossy plate at
// and off the specular direction, with and without wrinkles. The reference is a deterministic
// quadrature over the plate and the Sun's disk of the same BRDF and wrinkle field (no Monte
// Carlo, so independent of the estimator judged); its own convergence is checked by halving
// the grid. Both wrinkle treatments are judged, each against its own quadrature: the explicit
// field over the plate, and the statistical one over the field's slope law (wrinkle_slopes.hpp).
// The adaptive mode either reaches its target or says it did not.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/model/articulation.hpp"
#include "renderer/integrator/path_tracer.hpp"
#include "renderer/material/wrinkle_slopes.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

namespace {

Material glossy(bool wrinkles) {
  Material m = Material::ashikhmin_shirley(wrinkles ? "wrinkled" : "glossy", 0.05, 0.8, 400, 400);
  if (wrinkles) m.roughness = MacroRoughness{0.08, 0.2};
  return m;
}

// I = ∫_plate (n·o) ∫_disk f(o, ω; n_shade(x)) (n_shade·ω) L_sun dω dA, midpoint rules on a
// g × g grid of the plate (side s, centred, +z) and a polar grid of the Sun's disk. Direct
// light only; the plate cannot see itself. Statistical wrinkles: the same normal at every
// point is replaced by the g × g midpoint grid over the slope law's quantiles (u, v).
double plate_reference(const Material& mat, double side, const Vec3& sun, const Vec3& obs, int g,
                       WrinkleMode mode = WrinkleMode::explicit_field) {
  const auto bxdf = mat.make_bxdf({band_index("V")});
  const ShadingFrame facet = ShadingFrame::from_normal_tangent(Vec3::UnitZ(), Vec3::UnitX());
  const ShadingFrame sun_frame = ShadingFrame::from_normal(sun);
  const double r_sun = kSunAngularRadiusRad, l_sun = 1.0 / (M_PI * std::pow(std::sin(r_sun), 2));
  constexpr int nr = 6, nphi = 16;
  std::vector<Vec3> disk;
  std::vector<double> d_omega;
  const double cos_max = std::cos(r_sun);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nphi; ++j) {  // equal-area rings in cos θ
      const double c = 1.0 - (i + 0.5) / nr * (1.0 - cos_max), s = std::sqrt(1 - c * c), ph = 2 * M_PI * (j + 0.5) / nphi;
      disk.push_back(sun_frame.from_local(Vec3(s * std::cos(ph), s * std::sin(ph), c)));
      d_omega.push_back(2 * M_PI * (1.0 - cos_max) / (nr * nphi));
    }
  double total = 0.0;
  const double h = side / g;
  for (int a = 0; a < g; ++a)
    for (int b = 0; b < g; ++b) {
      const Vec3 p(-0.5 * side + (a + 0.5) * h, -0.5 * side + (b + 0.5) * h, 0.0);
      Vec3 n = Vec3::UnitZ();
      if (mat.roughness) {
        const Vec3 ns = mode == WrinkleMode::explicit_field
                            ? mat.roughness->perturb(facet, p)
                            : statistical_wrinkle_normal(facet, mat.roughness->rms_slope, (a + 0.5) / g, (b + 0.5) / g);
        if (ns.dot(obs) > 0.0) n = ns;
      }
      const ShadingFrame f = ShadingFrame::from_normal_tangent(n, Vec3::UnitX());
      const Vec3 wo = f.to_local(obs);
      double li = 0.0;
      for (size_t k = 0; k < disk.size(); ++k) {
        const Vec3 wi = f.to_local(disk[k]);
        if (disk[k].z() <= 0.0 || wi.z() <= 0.0) continue;
        li += bxdf->f(wo, wi)[0] * wi.z() * l_sun * d_omega[k];
      }
      total += li * obs.z() * h * h;
    }
  return total;
}

struct Calibration {
  double mean_rel_error, se_rel, true_rel, reported_rel, true_over_reported;
};

Calibration calibrate(const RenderEngine& e, const Vec3& sun, const Vec3& obs, double ref, int seeds) {
  const Model plate = make_plate(2.0, "m");
  const Pose pose = pose_model(plate);
  double s1 = 0, s2 = 0, rep2 = 0;
  for (int k = 0; k < seeds; ++k) {
    const RenderResult r = e.render(pose, {sun, obs, std::nullopt}, static_cast<std::uint64_t>(k), nullptr);
    const double d = r.bands[0].intensity_m2 / ref - 1.0;
    s1 += d, s2 += d * d, rep2 += std::pow(r.bands[0].sigma_m2 / ref, 2);
  }
  const double mean = s1 / seeds, sd = std::sqrt(std::max(0.0, s2 / seeds - mean * mean));
  return {mean, sd / std::sqrt(seeds), std::sqrt(s2 / seeds), std::sqrt(rep2 / seeds),
          std::sqrt(s2 / seeds) / std::sqrt(rep2 / seeds)};
}

}  // namespace

TEST_CASE("reported σ matches the true error on plate glints, with and without wrinkles", "[variance]") {
  const Vec3 n = Vec3::UnitZ();
  struct Geo {
    const char* name;
    Vec3 sun, obs;
  };
  const Vec3 sun = dir_deg(30, 10);
  const Vec3 mirror = 2 * n.dot(sun) * n - sun;
  const std::vector<Geo> geos = {{"specular", sun, mirror},
                                 {"off-specular 6 deg", sun, dir_deg(36, 190)},
                                 {"off-specular 15 deg", sun, dir_deg(45, 190)}};
  for (int variant = 0; variant < 3; ++variant) {  // smooth, explicit wrinkles, statistical wrinkles
    const bool wrinkles = variant > 0;
    const WrinkleMode mode = variant == 1 ? WrinkleMode::explicit_field : WrinkleMode::statistical;
    const Material mat = glossy(wrinkles);
    MaterialLibrary lib;
    Material named = mat;
    named.name = "m";
    lib.add(named);
    RenderSettings s;
    s.bands = {"V"};
    s.spp = 4;
    s.resolution = 24;
    s.max_depth = 1;
    const PathTracer engine(make_plate(2.0, "m"), lib, s, mode);
    for (const Geo& g : geos) {
      const double ref = plate_reference(mat, 2.0, g.sun, g.obs, 500, mode);
      const double ref_coarse = plate_reference(mat, 2.0, g.sun, g.obs, 250, mode);
      const Calibration c = calibrate(engine, g.sun, g.obs, ref, 48);
      INFO((variant == 0 ? "smooth " : variant == 1 ? "explicit wrinkles " : "statistical wrinkles ")
           << g.name << ": I_ref " << ref << " (coarse grid " << ref_coarse
                                               << "), mean rel error " << c.mean_rel_error << " ± " << c.se_rel
                                               << ", true rms " << c.true_rel << ", reported " << c.reported_rel);
      CHECK(ref_coarse == Approx(ref).epsilon(0.003));                       // the quadrature has converged
      CHECK(std::abs(c.mean_rel_error) <= 4 * c.se_rel + 0.003);             // unbiased
      if (c.true_rel > 1e-4) {  // below that, float rounding of the sums, not Monte Carlo, is the error
        CHECK(c.true_over_reported >= 0.6);  // σ neither too small ...
        CHECK(c.true_over_reported <= 1.6);  // ... nor too large
      } else {
        CHECK(c.reported_rel <= 1e-4);
      }
    }
  }
}

TEST_CASE("adaptive mode reaches its target or flags that it did not", "[variance]") {
  MaterialLibrary lib;
  Material m = glossy(true);
  m.name = "m";
  lib.add(m);
  RenderSettings s;
  s.bands = {"V"};
  s.spp = 2;
  s.resolution = 24;
  s.max_depth = 1;
  s.target_rel_noise = 0.01;
  const Vec3 sun = dir_deg(30, 10), obs = dir_deg(40, 190);
  const Model plate = make_plate(2.0, "m");
  const Pose pose = pose_model(plate);
  const double ref = plate_reference(glossy(true), 2.0, sun, obs, 500);
  for (int max_spp : {4, 4096}) {
    s.max_spp = max_spp;
    // the explicit field: a sparkle field a 4-spp budget cannot resolve (statistical wrinkles
    // reach 1% with a few samples, so could not show the flag)
    const PathTracer pt(plate, lib, s, WrinkleMode::explicit_field);
    const RenderEngine* engine = &pt;
    int missed = 0;
    double err2 = 0;
    const int seeds = 24;
    for (int k = 0; k < seeds; ++k) {
      const RenderResult r = engine->render(pose, {sun, obs, std::nullopt}, static_cast<std::uint64_t>(k), nullptr);
      const double rel = r.bands[0].sigma_m2 / r.bands[0].intensity_m2;
      CHECK(r.noise_target_missed == (rel > 0.01));
      missed += r.noise_target_missed;
      err2 += std::pow(r.bands[0].intensity_m2 / ref - 1, 2);
    }
    INFO("max_spp " << max_spp << ": missed " << missed << "/" << seeds << ", true rms error "
                    << std::sqrt(err2 / seeds));
    // A 4-spp budget cannot reach 1% on this sparkle field (true rms ~2.5%); the 8-replicate σ
    // estimate itself scatters, so an occasional run may report ≤ 1% — most must miss.
    if (max_spp == 4) CHECK(missed >= seeds - 3);
    else {
      CHECK(missed <= seeds / 4);
      CHECK(std::sqrt(err2 / seeds) <= 0.015);
    }
  }
}
