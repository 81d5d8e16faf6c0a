// The glint-face sampler (renderer/integrator/glint_faces.hpp): its pdf must be the exact
// solid-angle density of its samples, or the path tracer's mixture would be biased. Checked
// against the closed-form solid angle of the faces (Van Oosterom–Strackee): E[1/pdf] = Ω.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "renderer/integrator/glint_faces.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/scene/primitives.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using glint::render::test::open_quads;
using Eigen::Vector3d;

namespace {

// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double triangle_solid_angle(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::abs(std::atan2(num, den));
}

// Two glossy squares of side 1 in one part: z = 0 (normal +z) and, 2 m away, x = 2 (normal −x).
Model two_squares() {
  return open_quads("two_squares", "panels", "mli",
                    {{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}, {{{2, 0, 0}, {2, 0, 1}, {2, 1, 1}, {2, 1, 0}}}});
}

struct Fixture {
  Model model = two_squares();
  SceneModel scene{model};
  PosedScene posed = scene.pose(pose_model(model));
  std::vector<GlintFaceGroup> groups;
  Fixture() {
    const auto tris = part_triangles(model);
    std::vector<std::vector<int>> material_of{std::vector<int>(tris[0].prim.size(), 0)};
    groups = glint_face_groups(tris, material_of, {true}, {0.6}, {0.19});
  }
};

}  // namespace

TEST_CASE("glint faces: coplanar triangles form one group per plane", "[render][glint]") {
  Fixture f;
  REQUIRE(f.groups.size() == 2);
  CHECK(f.groups[0].p0.size() == 2);
  CHECK(f.groups[0].area_m2 == Approx(1.0));
  CHECK(f.groups[1].normal_part.x() == Approx(-1.0));
}

TEST_CASE("glint faces: only sunlit faces are selected", "[render][glint]") {
  Fixture f;
  EpochGlintFaces g;
  g.select(f.groups, f.posed, Vector3d(0, 0, -1));  // lights neither the +z nor the −x face
  CHECK(g.size() == 0);
  CHECK(g.pdf(Vector3d(0.5, 0.5, 1), Vector3d(0, 0, -1)) == 0.0);
  g.select(f.groups, f.posed, Vector3d(-0.6, 0, 0.8));  // both lit
  CHECK(g.size() == 2);
}

TEST_CASE("glint faces: pdf is the density of sample(): E[1/pdf] equals the faces' solid angle", "[render][glint]") {
  Fixture f;
  EpochGlintFaces g;
  g.select(f.groups, f.posed, Vector3d(-0.6, 0, 0.8).normalized());
  REQUIRE(g.size() == 2);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const Vector3d& x : {Vector3d(0.3, 0.2, 1.5), Vector3d(1.2, 0.7, 0.4), Vector3d(-1.0, 2.0, 3.0)}) {
    // closed form: each square's two triangles, seen from x (the faces do not overlap from x)
    const Vector3d a0 = Vector3d(0, 0, 0) - x, a1 = Vector3d(1, 0, 0) - x, a2 = Vector3d(1, 1, 0) - x, a3 = Vector3d(0, 1, 0) - x;
    const Vector3d b0 = Vector3d(2, 0, 0) - x, b1 = Vector3d(2, 0, 1) - x, b2 = Vector3d(2, 1, 1) - x, b3 = Vector3d(2, 1, 0) - x;
    const double omega_a = triangle_solid_angle(a0, a1, a2) + triangle_solid_angle(a0, a2, a3);
    const double omega_b = triangle_solid_angle(b0, b1, b2) + triangle_solid_angle(b0, b2, b3);
    const int n = 200000;
    double sum = 0.0, sum2 = 0.0;
    int failed = 0;
    for (int i = 0; i < n; ++i) {
      Vector3d wi;
      if (!g.sample(x, u(rng), u(rng), u(rng), wi)) { ++failed; continue; }
      const double p = g.pdf(x, wi);
      REQUIRE(p > 0.0);
      sum += 1.0 / p, sum2 += 1.0 / (p * p);
    }
    const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / n);
    INFO("x = " << x.transpose() << ": E[1/pdf] = " << mean << " ± " << se << ", Ω = " << omega_a + omega_b);
    CHECK(failed == 0);
    CHECK(std::abs(mean - (omega_a + omega_b)) <= 4.0 * se + 1e-9);
    CHECK(se < 0.01 * (omega_a + omega_b));
  }
  // a direction that meets neither face has density 0
  CHECK(g.pdf(Vector3d(0.3, 0.2, 1.5), Vector3d(0, 0, 1)) == 0.0);
  CHECK(g.pdf(Vector3d(0.3, 0.2, 1.5), Vector3d(-1, 0, -1).normalized()) == 0.0);
}

// The first-pass budget's forecast of glint light (irradiance_guess): only a guess, but it must
// point the right way: light where the face's mirror direction goes, none behind the face or on
// a surface turned away, fading off the mirror direction, and at most the whole lobe's
// R_s cos θ_sun cos θ_x.
TEST_CASE("glint faces: the glint irradiance guess follows the mirror direction", "[render][glint]") {
  Fixture f;
  EpochGlintFaces g;
  const Vector3d sun = Vector3d(-0.6, 0, 0.8).normalized();
  g.select(f.groups, f.posed, sun);
  const Vector3d c(0.5, 0.5, 0), m(0.6, 0, 0.8);  // the +z square's centre and mirror direction
  const Vector3d x = c + 3.0 * m;                 // (2.3, 0.5, 2.4): behind the x = 2 square
  const double on_axis = g.irradiance_guess(x, -m);
  CHECK(on_axis > 0.0);
  CHECK(g.irradiance_guess(x, m) == 0.0);                                   // turned away
  CHECK(g.irradiance_guess(Vector3d(3, 0.5, -3), Vector3d(-1, 0, 1).normalized()) == 0.0);  // behind both faces
  CHECK(g.irradiance_guess(Vector3d(0.5, 0.5, -3), Vector3d(0, 0, 1)) > 0.0);  // below the +z face, in the x = 2 face's glint
  const Vector3d off = c + 3.0 * Vector3d(0.0, 0.6, 0.8);                   // 3 m away, 49° off the mirror direction
  CHECK(g.irradiance_guess(off, (c - off).normalized()) < 1e-3 * on_axis);
  // close to the face the whole lobe lands: R_s cos θ_sun cos θ_x = 0.6 · 0.8 · 1
  CHECK(g.irradiance_guess(c + 0.05 * m, -m) == Approx(0.6 * 0.8).epsilon(1e-9));
  CHECK(on_axis < 0.6 * 0.8);
}
