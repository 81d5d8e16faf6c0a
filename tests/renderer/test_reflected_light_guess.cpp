// The facet-importance guess of what a glossy facet shows of the sunlit diffuse faces
// (reflected_light_guess.hpp): its geometry against closed forms, and its effect on a render
// of a blurred mirror showing a thin sunlit bar (GOES's Kapton sail showing its graphite boom).
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/integrator/reflected_light_guess.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/articulation.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;
using V3 = Eigen::Vector3d;

namespace {

// A small face (1 cm²) at distance 10 m from the origin along unit u, facing back at the origin.
LitDiffuseFace small_face_along(const V3& u, double radiance = 0.1) { return {10.0 * u, -u, 1e-4, radiance}; }

}  // namespace

TEST_CASE("reflected light guess: a small face on the observer's mirror direction gives R_s L G(0) Ω",
          "[render][importance]") {
  const V3 n = V3::UnitZ(), obs = V3(std::sin(0.5), 0, std::cos(0.5));
  const V3 mirror = V3(-std::sin(0.5), 0, std::cos(0.5));
  const double rs = 0.6, sigma = 0.1, omega = 1e-4 / 100.0;
  const double g = reflected_light_guess({small_face_along(mirror)}, V3::Zero(), n, obs, rs, sigma);
  CHECK(g == Approx(rs * 0.1 * omega / (2 * M_PI * sigma * sigma)).epsilon(1e-9));
  // not at the observer's own direction, nor along the normal (a sign slip in r lands there)
  CHECK(reflected_light_guess({small_face_along(obs)}, V3::Zero(), n, obs, rs, sigma) < 1e-6 * g);
  CHECK(reflected_light_guess({small_face_along(n)}, V3::Zero(), n, obs, rs, sigma) < 0.01 * g);
}

TEST_CASE("reflected light guess: a Gaussian of the spread about the mirror direction", "[render][importance]") {
  const V3 n = V3::UnitZ(), obs = V3::UnitZ();  // mirror direction = the normal
  const double sigma = 0.08;
  const double g0 = reflected_light_guess({small_face_along(n)}, V3::Zero(), n, obs, 0.5, sigma);
  for (double k : {0.5, 1.0, 2.0}) {
    const V3 u(std::sin(k * sigma), 0, std::cos(k * sigma));
    const double g = reflected_light_guess({small_face_along(u)}, V3::Zero(), n, obs, 0.5, sigma);
    INFO("at " << k << " sigma");
    CHECK(g / g0 == Approx(std::exp(-0.5 * k * k)).epsilon(0.01));
  }
}

TEST_CASE("reflected light guess: nothing from behind the facet or from a face's back, never more than a mirror",
          "[render][importance]") {
  const V3 n = V3::UnitZ(), obs = V3::UnitZ();
  CHECK(reflected_light_guess({small_face_along(-n)}, V3::Zero(), n, obs, 0.5, 0.1) == 0.0);
  LitDiffuseFace away = small_face_along(n);
  away.normal = n;  // its lit side faces away from the facet
  CHECK(reflected_light_guess({away}, V3::Zero(), n, obs, 0.5, 0.1) == 0.0);
  // a face filling the whole lobe shows at most R_s × its radiance
  const LitDiffuseFace wall{V3(0, 0, 1), -n, 1e4, 0.2};
  CHECK(reflected_light_guess({wall}, V3::Zero(), n, obs, 0.5, 0.1) <= 0.5 * 0.2 + 1e-12);
  CHECK(reflected_light_guess({small_face_along(n)}, V3::Zero(), n, obs, 0.0, 0.1) == 0.0);  // not glossy
}

TEST_CASE("reflected light guess: a long thin face counts where the mirror ray passes it, not at its centre",
          "[render][importance]") {
  // A bar 12 m long and 8 cm wide (GOES's boom is 14.4 m × 8 cm) crosses the mirror ray 2 m
  // from the facet, 5 m from its own centre, which lies 68° off the ray. The lobe covers 4σ·d of
  // its length there: R_s L G(0) A (4σ·2 m / 12 m) / (2 m)².
  const V3 n = V3::UnitZ(), obs = V3(std::sin(0.5), 0, std::cos(0.5));
  const V3 r(-std::sin(0.5), 0, std::cos(0.5)), u = V3::UnitY();
  const double rs = 0.8, sigma = 0.06, radiance = 0.02, area = 12 * 0.08;
  const V3 p0 = 2.0 * r - 1.0 * u, e1 = 12.0 * u + 0.0 * r, e2 = 12.0 * u + 0.08 * V3::UnitX();
  // a triangle with vertices at 2r − u, 2r + 11u, ~2r + 11u: long axis along y through its centre
  LitDiffuseFace bar = lit_diffuse_triangle(p0, e1, e2, -r, area, radiance);
  CHECK(std::abs(bar.axis.dot(u)) == Approx(1.0).epsilon(1e-3));
  CHECK(bar.t_max - bar.t_min == Approx(12.0).epsilon(1e-3));
  bar.centre = 2.0 * r + 5.0 * u, bar.axis = u, bar.t_min = -6.0, bar.t_max = 6.0;  // exactly as described
  const double want = rs * radiance * area * (4 * sigma * 2.0 / 12.0) / 4.0 / (2 * M_PI * sigma * sigma);
  CHECK(reflected_light_guess({bar}, V3::Zero(), n, obs, rs, sigma) == Approx(want).epsilon(1e-9));
  // its centre alone (what the guess used before): nothing
  LitDiffuseFace centre_only = bar;
  centre_only.t_min = centre_only.t_max = 0.0;
  CHECK(reflected_light_guess({centre_only}, V3::Zero(), n, obs, rs, sigma) < 1e-6 * want);
  // a ray that has passed the bar already (the bar behind the facet's mirror ray start) gives
  // the bar's point nearest the facet, never a point behind the ray's start
  LitDiffuseFace behind = bar;
  behind.centre = -2.0 * r + 5.0 * u;
  CHECK(reflected_light_guess({behind}, V3::Zero(), n, obs, rs, sigma) < 1e-6 * want);
}

namespace {

// A wrinkled glossy plate (z = 0, 2 m × 2 m in 8 strips along x, facing +z) and a thin Lambertian
// bar 1 m above it (y from −1 to 1, x in [0.45, 0.55], facing −z). The Sun comes from below the
// plate's plane, so the plate is unlit and the bar's underside lit (its shadow ray passes beside
// the plate); the observer, 20° from the normal, sees the bar (from behind: nothing) and, in the
// plate, the bar's image on the strip about x = 0.14. All the light is observer → plate → bar → Sun.
Model blurred_mirror_and_bar() {
  Model m;
  m.name = "blurred mirror and bar";
  m.materials = {"wrinkled_kapton", "lambert50"};
  Part part;
  part.name = "scene";
  part.closed = false;
  for (int k = 0; k < 8; ++k) {
    const float x0 = -1.0f + 0.25f * k, x1 = x0 + 0.25f;
    add_quad(part, {x0, -1, 0}, {x1, -1, 0}, {x1, 1, 0}, {x0, 1, 0}, 0);
  }
  add_quad(part, {0.45f, -1, 1}, {0.45f, 1, 1}, {0.55f, 1, 1}, {0.55f, -1, 1}, 1);  // normal −z
  m.parts.push_back(std::move(part));
  return m;
}

}  // namespace

TEST_CASE("reflected light guess: a blurred mirror showing a sunlit bar renders unbiased and with a small sigma",
          "[render][importance]") {
  Material kapton = Material::ashikhmin_shirley("wrinkled_kapton", 0.0, 0.66, 400, 400);
  kapton.roughness = MacroRoughness{0.05, 0.2};
  MaterialLibrary lib;
  lib.add(kapton);
  lib.add(Material::lambert("lambert50", 0.5));
  const Model scene = blurred_mirror_and_bar();
  const double a = 60.0 * M_PI / 180, b = 20.0 * M_PI / 180;
  const ViewGeometry view{V3(std::sin(a), 0, -std::cos(a)), V3(-std::sin(b), 0, std::cos(b)), std::nullopt};

  RenderSettings s = v_band_settings(1024, 64, 2, 5);
  const RenderResult ref = make_path_tracer(scene, lib, s)->render(pose_model(scene), view, 999, nullptr);
  s.spp = 16;
  const auto engine = make_path_tracer(scene, lib, s);
  const RepeatedRenders rr = repeated_renders(*engine, pose_model(scene), view, 16);
  INFO("mean of 16 renders at 16 spp " << rr.mean << " +- " << rr.se << " (scatter per render " << rr.scatter_rel
                  << ", mean reported rel sigma " << rr.mean_rel_sigma << "); 1024 spp " << ref.bands[0].intensity_m2
                  << " +- " << ref.bands[0].sigma_m2);
  REQUIRE(ref.bands[0].intensity_m2 > 0.0);
  CHECK(std::abs(rr.mean - ref.bands[0].intensity_m2) <= 4.0 * std::hypot(rr.se, ref.bands[0].sigma_m2));
  CHECK(rr.scatter_rel < 2.0 * rr.mean_rel_sigma);
  CHECK(rr.scatter_rel > 0.5 * rr.mean_rel_sigma);
  // Without the guess the same renders report 1.56% (scatter 2.03%), with it 1.22% (1.14%): the
  // bar's image is on one strip of eight, which then gets its samples.
  CHECK(rr.mean_rel_sigma < 0.014);
}
