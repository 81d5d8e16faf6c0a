// The curve index in the sampling key: curve 0 keeps the single-curve keys bit for bit (the
// formula before curves existed), other curves give independent noise for the same epoch.
#include <catch2/catch.hpp>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/sampling/sampler.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

TEST_CASE("curve 0 reproduces the single-curve pixel keys", "[determinism][sample_key]") {
  for (std::uint64_t seed : {0ull, 7ull, 0xdeadbeefull})
    for (std::uint64_t epoch : {0ull, 1ull, 1024ull * 5 + 3})
      for (std::uint64_t pix : {0ull, 17ull, 4095ull}) {
        // the key as it was computed before SampleKey (seed, epoch, pixel)
        const std::uint64_t before = hash_combine(hash_combine(mix64(seed), epoch), pix);
        CHECK(PixelSampler::pixel_key(seed, SampleKey{0, epoch}, pix) == before);
        CHECK(PixelSampler::pixel_key(seed, epoch, pix) == before);  // an index alone is curve 0
        CHECK(PixelSampler::pixel_key(seed, SampleKey{1, epoch}, pix) != before);
        CHECK(PixelSampler::pixel_key(seed, SampleKey{2, epoch}, pix) != PixelSampler::pixel_key(seed, SampleKey{1, epoch}, pix));
      }
}

TEST_CASE("renders of different curves at the same epoch differ only by noise", "[determinism][sample_key]") {
  MaterialLibrary lib;
  lib.add(Material::lambert("lambert50", 0.5));
  const Model sphere = make_sphere(0.5, 3, "lambert50");
  RenderSettings s;
  s.spp = 8;
  s.resolution = 32;
  const auto engine = make_path_tracer(sphere, lib, s);
  const Pose pose = pose_at_joint_angles(sphere);
  const ViewGeometry view{Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 0, 1).normalized(), std::nullopt};
  const auto c0 = engine->render(pose, view, SampleKey{0, 3}, nullptr).bands[0];
  const auto c0_again = engine->render(pose, view, 3, nullptr).bands[0];
  const auto c1 = engine->render(pose, view, SampleKey{1, 3}, nullptr).bands[0];
  CHECK(c0.intensity_m2 == c0_again.intensity_m2);
  CHECK(c0.intensity_m2 != c1.intensity_m2);
  // independent estimates of one quantity: within 5 combined sigma
  CHECK(std::abs(c0.intensity_m2 - c1.intensity_m2) < 5 * std::hypot(c0.sigma_m2, c1.sigma_m2));
}
