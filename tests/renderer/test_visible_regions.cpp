// The seen and lit pieces of each triangle (renderer/integrator/visible_regions.hpp) against
// closed forms (a strip over a square) and against brute-force ray casting on GOES 8 (a fine
// grid of observer rays, each first hit checked for facing and for a shadow ray to the Sun);
// points drawn on the pieces must be seen and carry the lit flag the shadow ray gives; the
// polygon cut must conserve area (against an independent grid count).
#include <catch2/catch.hpp>

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>

#include "renderer/integrator/convex_polygon.hpp"
#include "renderer/integrator/projected_area.hpp"
#include "renderer/integrator/visible_regions.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/model/load_model.hpp"
#include "renderer/sampling/hash.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

namespace {

double uniform(std::uint64_t i, std::uint64_t stream) {  // a counter-based uniform in [0, 1)
  return static_cast<double>(hash_combine(i, stream) >> 11) * 0x1.0p-53;
}

/// Σ over triangles of (seen area, lit area) in m² of surface (not projected).
std::pair<double, double> surface_areas(const std::vector<PartTriangles>& tris, const VisibleRegions& r) {
  double seen = 0.0, lit = 0.0;
  for (size_t p = 0; p < tris.size(); ++p)
    for (size_t i = 0; i < tris[p].prim.size(); ++i) {
      const VisibleRegions::Triangle& t = r.triangle(static_cast<int>(p), i);
      seen += 2.0 * t.seen * tris[p].area_m2[i];
      lit += 2.0 * t.lit * tris[p].area_m2[i];
    }
  return {seen, lit};
}

bool occluded(RTCScene scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d, float t_max) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r{};
  r.org_x = static_cast<float>(o.x()), r.org_y = static_cast<float>(o.y()), r.org_z = static_cast<float>(o.z());
  r.dir_x = static_cast<float>(d.x()), r.dir_y = static_cast<float>(d.y()), r.dir_z = static_cast<float>(d.z());
  r.tnear = 0.0f;
  r.tfar = t_max;
  r.mask = 0xffffffffu;
  rtcOccluded1(scene, &ctx, &r);
  return r.tfar < 0.0f;
}

}  // namespace

TEST_CASE("a strip over a square: seen and lit areas as the closed form says", "[visible_regions]") {
  const Model two = strip_over_square();
  const SceneModel scene(two);
  const PosedScene posed = scene.pose(pose_model(two));
  const auto tris = part_triangles(two);
  // Seen from 30° toward +x, the strip hides x < 0.6 − 0.5 tan 30° of the square; lit from
  // 20° toward −x, it shades x in [0.5 tan 20°, 0.6 + 0.5 tan 20°].
  const Eigen::Vector3d obs = dir_deg(30, 0), sun = dir_deg(20, 180);
  const VisibleRegions r(tris, posed, obs, sun, 1e-6);
  REQUIRE(r.cut());
  const double t30 = std::tan(30 * M_PI / 180), t20 = std::tan(20 * M_PI / 180);
  const double seen_a = 1.0 - (0.6 - 0.5 * t30), lit_a = 1.0 - (0.6 + 0.5 * t20);
  const auto [seen, lit] = surface_areas(tris, r);
  CHECK(seen == Approx(seen_a + 0.6).epsilon(1e-9));
  CHECK(lit == Approx(lit_a + 0.6).epsilon(1e-9));
  const ProjectedArea area(tris, posed, obs, r);
  CHECK(area.total_m2() == Approx((seen_a + 0.6) * std::cos(30 * M_PI / 180)).epsilon(1e-7));  // (float vertices)

  // Seen from above, lit from 20° toward −x: the strip hides x < 0.6 and shades x in
  // [0.5 tan 20°, 0.6 + 0.5 tan 20°] of the square.
  const VisibleRegions top(tris, posed, Eigen::Vector3d::UnitZ(), sun, 1e-6);
  const auto [seen_top, lit_top] = surface_areas(tris, top);
  CHECK(seen_top == Approx(0.4 + 0.6).epsilon(1e-7));
  CHECK(lit_top == Approx(lit_a + 0.6).epsilon(1e-7));

  // The Sun behind the square: nothing of it is lit; the observer below: nothing is seen.
  const VisibleRegions dark(tris, posed, obs, dir_deg(120, 0), 1e-6);
  CHECK(surface_areas(tris, dark).second == 0.0);
  const VisibleRegions under(tris, posed, dir_deg(150, 0), sun, 1e-6);
  CHECK(surface_areas(tris, under).first == 0.0);
}

TEST_CASE("cutting a convex polygon by another conserves area and matches a grid count", "[visible_regions]") {
  for (std::uint64_t k = 0; k < 200; ++k) {
    auto tri = [&](std::uint64_t s) {
      ConvexPolygon t;
      for (int v = 0; v < 3; ++v) t.v[static_cast<size_t>(v)] = {uniform(k, s + 2 * v), uniform(k, s + 2 * v + 1)};
      t.n = 3;
      if (t.area() < 0) std::swap(t.v[1], t.v[2]);
      return t;
    };
    const ConvexPolygon r = tri(10), p = tri(20);
    if (r.area() < 1e-3 || p.area() < 1e-3) continue;
    std::vector<ConvexPolygon> outside;
    ConvexPolygon inside;
    REQUIRE(subtract_convex(r, p, 1e-14, outside, inside));
    double out_area = 0.0;
    for (const ConvexPolygon& o : outside) out_area += o.area();
    const double in_area = inside.n >= 3 ? inside.area() : 0.0;
    CHECK(out_area + in_area == Approx(r.area()).epsilon(1e-9));
    // r ∩ p by counting a 400 × 400 grid's centres inside both (half-plane tests)
    auto in_poly = [](const ConvexPolygon& q, const Eigen::Vector2d& x) {
      for (int i = 0; i < q.n; ++i) {
        const Eigen::Vector2d a = q.v[static_cast<size_t>(i)], b = q.v[static_cast<size_t>((i + 1) % q.n)];
        if ((b - a).x() * (x - a).y() - (b - a).y() * (x - a).x() < 0) return false;
      }
      return true;
    };
    int count = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector2d x((i + 0.5) / n, (j + 0.5) / n);
        count += in_poly(r, x) && in_poly(p, x);
      }
    CHECK(std::abs(in_area - static_cast<double>(count) / (n * n)) < 0.004);  // perimeter × cell
  }
}

TEST_CASE("shadows merge only where their union is convex", "[visible_regions]") {
  auto poly = [](std::initializer_list<Eigen::Vector2d> v) {
    ConvexPolygon p;
    for (const auto& x : v) p.v[static_cast<size_t>(p.n++)] = x;
    return p;
  };
  using V = Eigen::Vector2d;
  ConvexPolygon m = poly({V(0, 0), V(1, 0), V(1, 1)});  // two halves of the unit square
  REQUIRE(merge_if_convex(m, poly({V(0, 0), V(1, 1), V(0, 1)})));
  CHECK(m.area() == Approx(1.0));
  CHECK(m.n == 4);
  ConvexPolygon l = poly({V(0, 0), V(1, 0), V(1, 1), V(0, 1)});  // an L: not convex
  CHECK_FALSE(merge_if_convex(l, poly({V(1, 0), V(2, 0), V(2, 0.5), V(1, 0.5)})));
  CHECK(l.area() == Approx(1.0));
  ConvexPolygon o = poly({V(0, 0), V(1, 0), V(1, 1), V(0, 1)});  // overlapping, union a rectangle
  REQUIRE(merge_if_convex(o, poly({V(0.5, 0), V(1.5, 0), V(1.5, 1), V(0.5, 1)})));
  CHECK(o.area() == Approx(1.5));
  ConvexPolygon x = poly({V(0, 0), V(1, 0), V(1, 1), V(0, 1)});  // overlapping, union a star
  CHECK_FALSE(merge_if_convex(x, poly({V(0.5, -0.2), V(1.2, 0.5), V(0.5, 1.2), V(-0.2, 0.5)})));
  ConvexPolygon in = poly({V(0, 0), V(1, 0), V(1, 1), V(0, 1)});  // inside a larger diamond: its union is the diamond
  REQUIRE(merge_if_convex(in, poly({V(0.5, -0.5), V(1.5, 0.5), V(0.5, 1.5), V(-0.5, 0.5)})));
  CHECK(in.area() == Approx(2.0));
  ConvexPolygon far = poly({V(0, 0), V(1, 0), V(0, 1)});  // apart
  CHECK_FALSE(merge_if_convex(far, poly({V(2, 2), V(3, 2), V(2, 3)})));
}

TEST_CASE("GOES 8: seen and lit areas match brute-force ray casting; sampled points are seen and lit as flagged",
          "[visible_regions]") {
  const Model goes = load_model(std::string(GLINT_ASSETS_DIR) + "/models", "goes8");
  const SceneModel scene(goes);
  const PosedScene posed = scene.pose(pose_model(goes, default_angles(goes)));
  const auto tris = part_triangles(goes);
  // prim → PartTriangles index, per part
  std::vector<std::vector<size_t>> index(tris.size());
  for (size_t p = 0; p < tris.size(); ++p) {
    index[p].resize(tris[p].prim.size());
    for (size_t i = 0; i < tris[p].prim.size(); ++i) index[p][tris[p].prim[i]] = i;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
  for (size_t p = 0; p < tris.size(); ++p)
    for (size_t i = 0; i < tris[p].prim.size(); ++i)
      for (const Eigen::Vector3f& v : {tris[p].p0[i], Eigen::Vector3f(tris[p].p0[i] + tris[p].e1[i]),
                                       Eigen::Vector3f(tris[p].p0[i] + tris[p].e2[i])}) {
        const Eigen::Vector3d x = posed.body_from_part(static_cast<int>(p)) * v.cast<double>();
        lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const double radius = 0.5 * (hi - lo).norm();
  for (int g = 0; g < 3; ++g) {
    Eigen::Vector3d obs(uniform(static_cast<std::uint64_t>(g), 1) - 0.5, uniform(static_cast<std::uint64_t>(g), 2) - 0.5,
                        uniform(static_cast<std::uint64_t>(g), 3) - 0.5);
    Eigen::Vector3d sun = obs + Eigen::Vector3d(0.4, -0.3, 0.5) * (g + 1);
    obs.normalize(), sun.normalize();
    const double tol = 1e-5 * 2 * radius;
    const VisibleRegions r(tris, posed, obs, sun, tol);
    REQUIRE(r.cut());
    const ProjectedArea area(tris, posed, obs, r);
    double lit_m2 = 0.0;
    for (size_t p = 0; p < tris.size(); ++p)
      for (size_t i = 0; i < tris[p].prim.size(); ++i)
        lit_m2 += area.facing_area_m2(static_cast<int>(p), i) * 2.0 * r.triangle(static_cast<int>(p), i).lit;

    // Brute force: an n × n grid of cells over the bounding sphere's disk, two jittered
    // observer rays per cell (a cell's centre would be biased on a thin boom along the
    // grid's rows); the pair's difference gives the grid estimate's own variance.
    const Eigen::Vector3d u = obs.unitOrthogonal(), v = obs.cross(u);
    const int n = 700;
    const double cell = 2 * radius / n, w = cell * cell / 2;
    struct Tally {
      double sum = 0.0, var = 0.0;
    };
    Tally seen_grid, lit_grid;
    std::vector<Tally> part_grid(tris.size());
    auto probe = [&](std::uint64_t c, int i, int j, int k, int& part_hit, bool& lit_hit) {
      part_hit = -1, lit_hit = false;
      const Eigen::Vector3d o = centre + (-radius + (i + uniform(c, 70 + 2 * k)) * cell) * u +
                                (-radius + (j + uniform(c, 71 + 2 * k)) * cell) * v + 2 * radius * obs;
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      RTCRayHit rh{};
      rh.ray.org_x = static_cast<float>(o.x()), rh.ray.org_y = static_cast<float>(o.y()), rh.ray.org_z = static_cast<float>(o.z());
      rh.ray.dir_x = static_cast<float>(-obs.x()), rh.ray.dir_y = static_cast<float>(-obs.y()), rh.ray.dir_z = static_cast<float>(-obs.z());
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.mask = 0xffffffffu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(posed.get(), &ctx, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
      const unsigned part = rh.hit.instID[0];
      const Eigen::Vector3d ng = posed.rotation(static_cast<int>(part)) * tris[part].normal[index[part][rh.hit.primID]].cast<double>();
      if (!(ng.dot(obs) > 0.0)) return;  // a back face: not part of the seen area
      part_hit = static_cast<int>(part);
      const Eigen::Vector3d x = o - obs * static_cast<double>(rh.ray.tfar);
      lit_hit = ng.dot(sun) > 0.0 && !occluded(posed.get(), x + ng * 2 * tol, sun, std::numeric_limits<float>::infinity());
    };
    auto tally = [&](Tally& t, double h1, double h2) { t.sum += w * (h1 + h2), t.var += w * w * (h1 - h2) * (h1 - h2); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const auto c = static_cast<std::uint64_t>(i * n + j);
        int p1, p2;
        bool l1, l2;
        probe(c, i, j, 0, p1, l1);
        probe(c, i, j, 1, p2, l2);
        tally(seen_grid, p1 >= 0, p2 >= 0);
        tally(lit_grid, l1, l2);
        for (size_t p = 0; p < tris.size(); ++p) tally(part_grid[p], p1 == static_cast<int>(p), p2 == static_cast<int>(p));
      }
    auto agrees = [](double exact, const Tally& t) { return std::abs(exact - t.sum) < 4.0 * std::sqrt(t.var) + 1e-9; };
    for (size_t p = 0; p < tris.size(); ++p) {
      INFO("geometry " << g << " part " << goes.parts[p].name << ": seen " << area.area_m2(static_cast<int>(p)) << " m², grid "
                       << part_grid[p].sum << " ± " << std::sqrt(part_grid[p].var));
      CHECK(agrees(area.area_m2(static_cast<int>(p)), part_grid[p]));
    }
    INFO("geometry " << g << ": seen " << area.total_m2() << " m² (grid " << seen_grid.sum << " ± " << std::sqrt(seen_grid.var)
                     << "), seen and lit " << lit_m2 << " (grid " << lit_grid.sum << " ± " << std::sqrt(lit_grid.var) << ")");
    CHECK(agrees(area.total_m2(), seen_grid));
    CHECK(agrees(lit_m2, lit_grid));
    CHECK(std::sqrt(seen_grid.var) < 2e-3 * seen_grid.sum);  // the check can see a 1% error

    // points drawn on the pieces: seen, and lit exactly where flagged (but for float ties)
    int hidden = 0, wrong_lit = 0;
    const int m = 20000;
    for (int k = 0; k < m; ++k) {
      double u1 = uniform(static_cast<std::uint64_t>(k), 40 + g), total = 0.0;
      int part = 0;
      for (; part + 1 < area.parts(); ++part) {  // a part by its seen area
        total += area.area_m2(part) / area.total_m2();
        if (u1 < total) break;
      }
      if (!(area.area_m2(part) > 0.0)) continue;
      const ProjectedArea::Point pt = area.sample(part, uniform(static_cast<std::uint64_t>(k), 50 + g), uniform(static_cast<std::uint64_t>(k), 60 + g));
      const Eigen::Vector3d ng = posed.rotation(part) * tris[static_cast<size_t>(part)].normal[pt.tri].cast<double>();
      hidden += occluded(posed.get(), pt.x_body + obs * tol, obs, std::numeric_limits<float>::infinity());
      const bool lit = ng.dot(sun) > 0.0 && !occluded(posed.get(), pt.x_body + ng * 2 * tol, sun, std::numeric_limits<float>::infinity());
      wrong_lit += lit != pt.lit;
    }
    INFO("hidden " << hidden << ", lit flag wrong " << wrong_lit << " of " << m);
    CHECK(hidden <= m / 2000);
    CHECK(wrong_lit <= m / 2000);
  }
}
