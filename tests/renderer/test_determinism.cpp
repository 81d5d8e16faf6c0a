// Determinism and the estimator: bit-identical results for 1 and 2 threads, across runs and
// under concurrent render() calls; the reported 1σ matches the scatter over seeds; the
// adaptive mode reaches its target; bad settings are clear errors.
#include <catch2/catch.hpp>

#include <tbb/global_control.h>

#include <cmath>
#include <thread>

#include "dynamics/core/error.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/model/articulation.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

namespace {
MaterialLibrary library() {
  MaterialLibrary lib;
  lib.add(Material::lambert("lambert50", 0.5));
  Material glossy = Material::ashikhmin_shirley("glossy", 0.3, 0.4, 200, 50);
  glossy.roughness = MacroRoughness{0.1, 0.05};
  lib.add(glossy);
  return lib;
}

// A small articulated-looking scene: a glossy wrinkled box of plates and a Lambertian sphere.
Model two_part_model() {
  Model m = make_sphere(0.5, 3, "lambert50");
  m.materials.push_back("glossy");
  Part wing;
  wing.name = "wing";
  wing.parent_from_part_rest = Eigen::Isometry3d(Eigen::Translation3d(1.2, 0, 0));
  add_quad(wing.mesh, {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}, 1);
  add_quad(wing.mesh, {-0.5f, 0.5f, 0}, {0.5f, 0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, -0.5f, 0}, 1);  // back side
  m.parts.push_back(std::move(wing));
  Joint j;
  j.name = "hinge";
  j.child_part = 1;
  j.axis_parent = Eigen::Vector3d::UnitX();
  j.origin_parent_m = Eigen::Vector3d(0.7, 0, 0);
  m.joints.push_back(j);
  m.parts[1].joint = 0;
  return m;
}

RenderResult run(const RenderEngine& e, const Pose& pose, const ViewGeometry& v, std::uint64_t epoch,
                 FrameImages* img = nullptr) {
  return e.render(pose, v, epoch, img);
}
}  // namespace

TEST_CASE("bit-identical for 1 and 2 threads, across runs and concurrent calls", "[determinism]") {
  const auto lib = library();
  const Model model = two_part_model();
  RenderSettings s;
  s.bands = {"V", "R"};
  s.spp = 8;
  s.resolution = 48;
  s.max_depth = 5;
  s.seed = 42;
  const auto engine = make_path_tracer(model, lib, s);
  const Pose pose = pose_model(model, {0.6});
  const ViewGeometry view{dir_deg(50, 20), dir_deg(20, 200), std::nullopt};
  RenderResult one, two, again;
  FrameImages img1, img2;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = run(*engine, pose, view, 7, &img1);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = run(*engine, pose, view, 7, &img2);
    again = run(*engine, pose, view, 7);
  }
  REQUIRE(one.bands[0].intensity_m2 > 0.0);
  for (size_t b = 0; b < 2; ++b) {
    CHECK(one.bands[b].intensity_m2 == two.bands[b].intensity_m2);  // exact, not Approx
    CHECK(one.bands[b].sigma_m2 == two.bands[b].sigma_m2);
    CHECK(two.bands[b].intensity_m2 == again.bands[b].intensity_m2);
  }
  CHECK(one.rays == two.rays);
  CHECK(img1.radiance == img2.radiance);
  // a different epoch index gives different samples (so epochs are independent)
  CHECK(run(*engine, pose, view, 8).bands[0].intensity_m2 != one.bands[0].intensity_m2);
  // concurrent calls for different epochs give the same bits as sequential ones
  RenderResult c7, c9;
  std::thread t1([&] { c7 = run(*engine, pose, view, 7); });
  std::thread t2([&] { c9 = run(*engine, pose, view, 9); });
  t1.join();
  t2.join();
  CHECK(c7.bands[0].intensity_m2 == one.bands[0].intensity_m2);
  CHECK(c9.bands[0].intensity_m2 == run(*engine, pose, view, 9).bands[0].intensity_m2);
}

TEST_CASE("articulation changes only the instance transforms", "[determinism]") {
  const auto lib = library();
  const Model model = two_part_model();
  RenderSettings s;
  s.spp = 4;
  s.resolution = 32;
  const auto engine = make_path_tracer(model, lib, s);
  const ViewGeometry view{Eigen::Vector3d::UnitZ(), dir_deg(10, 0), std::nullopt};
  // the wing's front faces +z at angle 0 and faces −y after +90° about x (only its back
  // or edge remain toward the Sun): the Lambert sphere alone is left plus a little glint
  const double flat = run(*engine, pose_model(model, {0.0}), view, 0).bands[0].intensity_m2;
  const double turned = run(*engine, pose_model(model, {M_PI / 2}), view, 0).bands[0].intensity_m2;
  CHECK(flat > turned * 1.05);
}

TEST_CASE("the reported 1σ matches the scatter over seeds (ratio 0.6–1.6)", "[estimator]") {
  const auto lib = library();
  const Model model = two_part_model();
  RenderSettings s;
  s.spp = 4;
  s.resolution = 24;
  s.max_depth = 3;
  const Pose pose = pose_model(model, {0.3});
  const ViewGeometry view{dir_deg(40, 0), dir_deg(30, 120), std::nullopt};
  const int K = 24;
  double m = 0, m2 = 0, sig = 0;
  for (int k = 0; k < K; ++k) {
    s.seed = static_cast<std::uint64_t>(k);
    const auto r = make_path_tracer(model, lib, s)->render(pose, view, 0, nullptr);
    m += r.bands[0].intensity_m2;
    m2 += r.bands[0].intensity_m2 * r.bands[0].intensity_m2;
    sig += r.bands[0].sigma_m2;
  }
  m /= K;
  const double spread = std::sqrt((m2 / K - m * m) * K / (K - 1));
  INFO("mean=" << m << " scatter=" << spread << " mean sigma=" << sig / K);
  CHECK(spread / (sig / K) > 0.6);
  CHECK(spread / (sig / K) < 1.6);
}

TEST_CASE("adaptive mode reaches the target noise", "[estimator]") {
  const auto lib = library();
  // Glossy and wrinkled: a Lambertian sphere's direct light is the control variate's, nearly
  // exact from the pilot on, so it would not need a second pass.
  const Model sphere = make_sphere(1.0, 4, "glossy");
  RenderSettings s;
  s.spp = 2;
  s.resolution = 32;
  s.target_rel_noise = 0.002;
  s.max_spp = 512;
  const auto r = make_path_tracer(sphere, lib, s)
                     ->render(pose_model(sphere), {dir_deg(0, 0), dir_deg(100, 0), std::nullopt}, 0, nullptr);
  INFO("spp=" << r.spp << " rel sigma=" << r.bands[0].sigma_m2 / r.bands[0].intensity_m2);
  CHECK(r.spp > 2);
  CHECK(r.spp < 512);
  CHECK(r.bands[0].sigma_m2 <= 0.002 * r.bands[0].intensity_m2);
}

TEST_CASE("bad settings and views are InputErrors naming the field", "[input]") {
  const auto lib = library();
  const Model sphere = make_sphere(1.0, 1, "lambert50");
  auto expect = [&](RenderSettings s, const std::string& field) {
    try {
      make_path_tracer(sphere, lib, s);
      FAIL("no error for " << field);
    } catch (const glint::InputError& e) {
      CHECK(e.where() == field);
    }
  };
  RenderSettings ok;
  RenderSettings s = ok;
  s.bands = {"V", "Q"};
  expect(s, "bands");
  s = ok, s.bands = {};
  expect(s, "bands");
  s = ok, s.spp = 0;
  expect(s, "spp");
  s = ok, s.spp = 1;
  expect(s, "spp");
  s = ok, s.resolution = 0;
  expect(s, "resolution");
  s = ok, s.max_depth = 0;
  expect(s, "max_depth");
  s = ok, s.target_rel_noise = 0.01, s.max_spp = 2;
  expect(s, "max_spp");
  const auto e = make_path_tracer(sphere, lib, ok);
  CHECK_THROWS_AS(e->render(pose_model(sphere), {Eigen::Vector3d::Zero(), dir_deg(0, 0), std::nullopt}, 0,
                            nullptr),
                  glint::InputError);
  Model bad = sphere;
  bad.materials = {"unobtainium"};
  CHECK_THROWS_AS(make_path_tracer(bad, lib, ok), glint::InputError);
}

TEST_CASE("adaptive mode is unbiased: mean over seeds matches a fixed high-spp render (4σ)", "[estimator]") {
  const auto lib = library();
  const Model model = two_part_model();
  const Pose pose = pose_model(model, {0.3});
  const ViewGeometry view{dir_deg(40, 0), dir_deg(30, 120), std::nullopt};
  RenderSettings fixed;
  fixed.spp = 256;
  fixed.resolution = 32;
  fixed.max_depth = 3;
  fixed.seed = 999;
  const auto ref = make_path_tracer(model, lib, fixed)->render(pose, view, 0, nullptr).bands[0];
  RenderSettings a = fixed;
  a.spp = 2;
  a.target_rel_noise = 0.02;
  a.max_spp = 256;
  const int K = 16;
  double m = 0, m2 = 0;
  for (int k = 0; k < K; ++k) {
    a.seed = static_cast<std::uint64_t>(k);
    const double v = make_path_tracer(model, lib, a)->render(pose, view, 0, nullptr).bands[0].intensity_m2;
    m += v;
    m2 += v * v;
  }
  m /= K;
  const double sem = std::sqrt((m2 / K - m * m) / (K - 1));
  INFO("adaptive mean=" << m << " ± " << sem << " fixed=" << ref.intensity_m2 << " ± " << ref.sigma_m2);
  CHECK(std::abs(m - ref.intensity_m2) <= 4.0 * std::hypot(sem, ref.sigma_m2));
  CHECK(sem / m < 0.02);  // and the comparison is tight
}
