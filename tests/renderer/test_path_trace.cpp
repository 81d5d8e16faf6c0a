// The path-class trace (renderer/integrator/path_trace.hpp), the developer's tool behind
// bench_variance --trace-paths: its classes must add up to the render's own estimate, name the
// vertices the light really took, and leave the render unchanged.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/integrator/path_trace.hpp"
#include "renderer/integrator/path_tracer.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/articulation.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

TEST_CASE("path trace: the classes add up to the estimate and name the path the light took", "[render][trace]") {
  // Two Lambertian squares at a right angle: the Sun lights only B (x = 0), the observer sees
  // only A (z = 0; B from behind), so all the light is observer → A → B → Sun, perhaps by more
  // bounces between them, and no direct-light control variate applies (A is unlit).
  MaterialLibrary lib;
  lib.add(Material::lambert("lambert50", 0.5));
  const Model corner = right_angle_corner("corner", "lambert50", "lambert50");
  const auto engine = make_path_tracer(corner, lib, v_band_settings(16, 64, 4));
  const Eigen::Vector3d sun = Eigen::Vector3d(0.8, 0.3, -0.5).normalized(), obs = Eigen::Vector3d(-0.5, 0.2, 0.84).normalized();
  const Pose pose = pose_model(corner);

  const RenderResult plain = engine->render(pose, {sun, obs, std::nullopt}, 3, nullptr);
  path_trace::reset();
  path_trace::enable();
  const RenderResult traced = engine->render(pose, {sun, obs, std::nullopt}, 3, nullptr);
  path_trace::enable(false);
  const auto classes = path_trace::classes();
  path_trace::reset();

  // tracing changes nothing
  CHECK(traced.bands[0].intensity_m2 == plain.bands[0].intensity_m2);
  CHECK(traced.bands[0].sigma_m2 == plain.bands[0].sigma_m2);
  REQUIRE(plain.bands[0].intensity_m2 > 0.0);
  // the classes sum to the estimate (float radiance against double sums)
  double sum = 0.0;
  for (const auto& c : classes) sum += c.sum;
  CHECK(sum == Approx(plain.bands[0].intensity_m2).epsilon(1e-5));
  // every class starts on A's part with a bounce (no direct light), and the largest one is the
  // single bounce A → B → Sun by next-event estimation at B
  REQUIRE(!classes.empty());
  for (const auto& c : classes) {
    INFO(c.path);
    CHECK(c.path.rfind("0/0/", 0) == 0);
  }
  double top = 0.0;
  std::string top_path;
  for (const auto& c : classes)
    if (c.sum > top) top = c.sum, top_path = c.path;
  CHECK(top_path == "0/0/N1");
  CHECK(top > 0.8 * sum);
}

TEST_CASE("path trace: off, it records nothing", "[render][trace]") {
  path_trace::reset();
  path_trace::begin_sample();
  path_trace::vertex(0, false);
  path_trace::light('N', 0, 1.0);
  path_trace::end_sample(1.0);
  CHECK(path_trace::classes().empty());
}
