// The direct-light control variate (renderer/integrator/direct_control_variate.hpp): its known
// integral must be the mean of what the samples subtract, or the estimate is biased; and in
// the renderer it must leave closed forms intact, with and without occlusion and shadows.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>

#include "renderer/integrator/direct_control_variate.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/integrator/visible_regions.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/sampling/hash.hpp"
#include "renderer/scene/primitives.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

namespace {
double uniform(std::uint64_t i, std::uint64_t stream) {  // a counter-based uniform in [0, 1)
  return static_cast<double>(hash_combine(i, stream) >> 11) * 0x1.0p-53;
}
}  // namespace

TEST_CASE("the control variate's integral is the mean of c over the sampled points", "[control_variate]") {
  // A faceted sphere seen obliquely (triangles of unequal projected area; not cut), and a strip
  // over a square cut into seen and lit pieces (c is zero off the lit ones); vertex values that
  // differ per vertex, so a wrong barycentric order, area weight or piece changes the mean.
  const Model sphere = make_sphere(1.0, 2, "lambert50", false), strip = strip_over_square();
  for (const Model* model : {&sphere, &strip}) {
    const SceneModel scene(*model);
    const PosedScene posed = scene.pose(pose_model(*model));
    const auto tris = part_triangles(*model);
    const Eigen::Vector3d obs = dir_deg(35, 20), sun = dir_deg(25, 170);
    const VisibleRegions regions = model == &sphere ? VisibleRegions(tris) : VisibleRegions(tris, posed, obs, sun, 1e-6);
    for (bool importance : {false, true}) {
      ProjectedArea area(tris, posed, obs, regions);
      const size_t n_tri = tris[0].prim.size();
      if (importance) {  // an arbitrary positive guess: the weights must undo it
        std::vector<double> guess(n_tri);
        for (size_t i = 0; i < n_tri; ++i) guess[i] = 0.1 + uniform(i, 7);
        area.set_importance(0, guess, 0.3);
      }
      std::vector<DirectControlVariate::VertexValues> values(n_tri);
      for (size_t i = 0; i < n_tri; ++i)
        for (size_t k = 0; k < 3; ++k) values[i][k] = Spectrum(static_cast<float>(uniform(3 * i + k, 11)));
      DirectControlVariate cv(1);
      cv.set(0, values, area);
      REQUIRE(cv.active(0));
      const int n = 400000;
      double s1 = 0.0, s2 = 0.0, max_dx = 0.0;
      int wrong_prim = 0;
      for (int j = 0; j < n; ++j) {
        const ProjectedArea::Point pt = area.sample(0, uniform(static_cast<std::uint64_t>(j), 1), uniform(static_cast<std::uint64_t>(j), 2));
        const double y = pt.weight * cv.at(0, pt)[0];
        s1 += y, s2 += y * y;
        // the barycentric coordinates describe the sampled point itself
        const Eigen::Vector3f x = tris[0].p0[pt.tri] + pt.b1 * tris[0].e1[pt.tri] + pt.b2 * tris[0].e2[pt.tri];
        max_dx = std::max(max_dx, (posed.body_from_part(0) * x.cast<double>() - pt.x_body).norm());
        wrong_prim += tris[0].prim[pt.tri] != pt.prim;
      }
      const double mean = s1 / n, se = std::sqrt((s2 / n - mean * mean) / n);
      const double want = cv.integral_m2(0, 0) / area.area_m2(0);
      INFO(model->name << ", importance=" << importance << " sample mean " << mean << " ± " << se << ", integral / A = " << want);
      CHECK(std::abs(mean - want) < 4.0 * se);
      CHECK(se < 0.002 * want);  // the check above can see a 1% error
      CHECK(max_dx < 1e-5);
      CHECK(wrong_prim == 0);
    }
  }
}

TEST_CASE("with the control variate a lit, seen Lambertian plate is exact, and occlusion keeps the closed form",
          "[control_variate]") {
  MaterialLibrary lib;
  lib.add(Material::lambert("lambert50", 0.5));
  RenderSettings s;
  s.bands = {"V"};
  s.spp = 2;
  s.resolution = 32;
  s.max_depth = 1;

  // One plate, lit at 40°, seen at 25°: its direct light is the control variate's, so only the
  // Sun disk's sampling is left (σ/I ~ 1e-6, where the plain estimator had the facet weights).
  const Model plate = make_plate(1.0, "lambert50");
  const ViewGeometry view{dir_deg(40, 0), dir_deg(25, 90), std::nullopt};
  const RenderResult r = make_path_tracer(plate, lib, s)->render(pose_model(plate), view, 1, nullptr);
  const double ref = 0.5 * std::cos(40 * M_PI / 180) * std::cos(25 * M_PI / 180) / M_PI;
  INFO("I=" << r.bands[0].intensity_m2 << " ref=" << ref << " sigma=" << r.bands[0].sigma_m2);
  CHECK(r.bands[0].intensity_m2 == Approx(ref).epsilon(1e-4));
  CHECK(r.bands[0].sigma_m2 < 1e-4 * ref);

  // A unit square A (z = 0) under a strip B (x in [0, 0.6], z = 0.5), both facing +z, seen
  // from +z, the Sun 20° toward −x: B hides x < 0.6 of A and shadows x in [0.182, 0.782].
  // Samples land on A's seen pieces only, and the control variate covers exactly its lit
  // ones (visible_regions.hpp), so what is left to sample is the Sun disk's penumbra along
  // the shadow's edges. I = ρ/π cos 20° (0.6 + 0.218) m².
  const Model two = strip_over_square();
  s.spp = 16;
  const auto engine = make_path_tracer(two, lib, s);
  const ViewGeometry oblique{dir_deg(20, 180), Eigen::Vector3d::UnitZ(), std::nullopt};
  const double lit = 1.0 - (0.6 + 0.5 * std::tan(20 * M_PI / 180));
  const double ref2 = 0.5 / M_PI * std::cos(20 * M_PI / 180) * (0.6 + lit);
  double m = 0.0, v = 0.0;
  const int K = 16;
  for (int k = 0; k < K; ++k) {
    const RenderResult rk = engine->render(pose_model(two), oblique, static_cast<std::uint64_t>(k), nullptr);
    m += rk.bands[0].intensity_m2 / K;
    v += std::pow(rk.bands[0].sigma_m2, 2) / (static_cast<double>(K) * K);
  }
  INFO("mean of " << K << " renders " << m << " ± " << std::sqrt(v) << ", closed form " << ref2);
  CHECK(std::abs(m - ref2) < 4.0 * std::sqrt(v) + 1e-3 * ref2);  // (the Sun disk's penumbra: symmetric, < 1e-4)
  CHECK(std::sqrt(v) < 5e-4 * ref2);  // (9e-5 measured)
}
