// Interreflection at a wrinkled glossy surface (statistical wrinkles) against a quadrature.
// A near-mirror square A (z = 0, normal +z) and a wrinkled MLI-like square B (x = 0, normal
// +x) meet at a right angle; Sun s = (sin a, 0, cos a), observer o = (cos b, 0, sin b) above
// both, so nothing hides or shadows anything. With paths of two interactions:
//   I = o_x f̄(o, s) + o_x R_a cot a f̄(o, s_m) + o_z R_b f̄(−r, s),
// f̄(wo, wi) the field's average of f · cos θ_i over its law of normals (a deterministic grid of
// quantiles here), s_m = (sin a, 0, −cos a) the mirror's beam (it lights B's band z < cot a),
// R_θ the mirror's albedo at incidence θ, and −r = (cos b, 0, −sin b) the direction from B to
// the mirror points that show it to the observer. a = 60°, b = 33°: the observer sits 3° off
// B's glint of the mirror's beam (the second term, ~80% of I: Sun → mirror → B → observer,
// found by the continuation toward the Sun's image in the mirror and weighed there by f̄;
// wrinkled_shading.cpp, wrinkled_continuation_weight) and 3° off B's own glint seen in the mirror
// (the third).
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/ashikhmin_shirley.hpp"
#include "renderer/material/material.hpp"
#include "renderer/material/wrinkle_slopes.hpp"
#include "renderer/model/articulation.hpp"
#include "closed_forms.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

namespace {

constexpr double kMirrorLobe = 1e5;  // sharp: the mirror's blur (0.4°) moves f̄ by < 0.1%

// f̄(wo, wi) on a face of normal n: the midpoint rule over a g × g grid of the slope law's
// quantiles, with the renderer's conventions (a normal facing away from wo falls back to n).
double wrinkle_average(const Material& m, const Vec3& n, const Vec3& wo, const Vec3& wi, int g) {
  const auto bxdf = m.make_bxdf({band_index("V")});
  const ShadingFrame facet = ShadingFrame::from_normal(n);
  double acc = 0.0;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const Vec3 ns = statistical_wrinkle_normal(facet, m.roughness->rms_slope, (i + 0.5) / g, (j + 0.5) / g);
      const ShadingFrame f = ShadingFrame::from_normal(ns.dot(wo) > 0.0 ? ns : n);
      const Vec3 wi_l = f.to_local(wi), wo_l = f.to_local(wo);
      if (wi_l.z() > 0.0) acc += bxdf->f(wo_l, wi_l)[0] * wi_l.z();
    }
  return acc / (static_cast<double>(g) * g);
}

}  // namespace

TEST_CASE("wrinkled glossy face lit by a mirror: the render matches the quadrature", "[render][wrinkles]") {
  Material mli = Material::ashikhmin_shirley("wrinkled_mli", 0.0, 0.6, 400, 400);
  mli.roughness = MacroRoughness{0.08, 0.2};
  MaterialLibrary lib;
  lib.add(Material::ashikhmin_shirley("sharp_mirror", 0.0, 1.0, kMirrorLobe, kMirrorLobe));
  lib.add(mli);
  const Model corner = right_angle_corner("wrinkled_corner", "sharp_mirror", "wrinkled_mli");

  const double a = 60.0 * M_PI / 180, b = 33.0 * M_PI / 180;
  const Vec3 sun(std::sin(a), 0, std::cos(a)), obs(std::cos(b), 0, std::sin(b));
  const Vec3 beam(std::sin(a), 0, -std::cos(a)), to_mirror(std::cos(b), 0, -std::sin(b));
  const AshikhminShirley mirror(Spectrum(0.0f), Spectrum(1.0f), kMirrorLobe, kMirrorLobe);
  const double Ra = mirror_albedo(mirror, a, kMirrorLobe), Rb = mirror_albedo(mirror, b, kMirrorLobe);
  const Vec3 nb = Vec3::UnitX();
  const int g = 400;
  const double t_direct = obs.x() * wrinkle_average(mli, nb, obs, sun, g);
  const double t_beam = obs.x() * Ra / std::tan(a) * wrinkle_average(mli, nb, obs, beam, g);
  const double t_seen = obs.z() * Rb * wrinkle_average(mli, nb, to_mirror, sun, g);
  const double ref = t_direct + t_beam + t_seen;

  const auto engine = make_path_tracer(corner, lib, v_band_settings(16, 64, 2, 3));
  // 16 independent renders: their mean against the quadrature (a wrong weight on either
  // technique at B shows as a bias of the beam term), their reported σ against their scatter.
  const RepeatedRenders rr = repeated_renders(*engine, pose_model(corner), {sun, obs, std::nullopt}, 16);
  INFO("mean of 16 renders " << rr.mean << " +- " << rr.se << " (mean reported rel sigma " << rr.mean_rel_sigma
                  << ", scatter per render " << rr.scatter_rel << "); quadrature " << ref << " (direct " << t_direct
                  << ", mirror beam " << t_beam << ", seen in the mirror " << t_seen << "), rel err " << rr.mean / ref - 1);
  CHECK(t_beam > 0.4 * ref);  // the scene exercises what it is meant to
  CHECK(std::abs(rr.mean - ref) <= 4.0 * rr.se + 0.003 * ref);
  CHECK(rr.scatter_rel < 2.0 * rr.mean_rel_sigma);
  CHECK(rr.scatter_rel > 0.5 * rr.mean_rel_sigma);
}
