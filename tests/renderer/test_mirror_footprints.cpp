// The mirror footprints (renderer/integrator/mirror_footprints.hpp): the beam's footprint is
// the mirror's outline projected along the beam (a closed form), and pdf() is the exact
// projected-area density of sample() (checked by uniform sampling of the triangles, computed
// here independently). The path tracer's mixture with them is checked against closed forms in
// test_render_closed_form.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "renderer/integrator/mirror_footprints.hpp"

using namespace glint::render;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// The floor triangle (−10, −10, 0) + b1 (20, 0, 0) + b2 (0, 20, 0): 200 m², normal +z.
PlaneTriangle floor_triangle() { return PlaneTriangle::from({-10, -10, 0}, {20, 0, 0}, {0, 20, 0}); }

std::vector<Vector3d> square(double half, double z) {
  return {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
}

Vector2d to_bary(const Vector3d& x) { return {(x.x() + 10) / 20, (x.y() + 10) / 20}; }

}  // namespace

TEST_CASE("beam footprint: a mirror's beam falls on a floor as its outline projected along the beam", "[footprint]") {
  const PlaneTriangle t = floor_triangle();
  const double th = 30.0 * M_PI / 180;
  const Vector3d w(std::sin(th), 0, std::cos(th));  // toward the mirror, from the floor
  // A 1 m square 2 m up: its beam's footprint is the square shifted by −2 tan θ along x (an
  // area-preserving projection between parallel planes), 1 m² = 1/400 of the coordinates'
  // scale (the 200 m² triangle has area ½ there).
  const ConvexPolygon f = beam_footprint(t, square(0.5, 2.0), w, 0.0, 1e-6);
  REQUIRE(f.n == 4);
  CHECK(f.area() == Approx(1.0 / 400).epsilon(1e-9));
  const Vector2d c = f.centroid(), want = to_bary({-2 * std::tan(th), 0, 0});
  CHECK((c - want).norm() < 1e-9);
  // Widened by a spread: a convex superset, no larger than the square grown by the spread's
  // reach (2 m / cos θ along the beam, times tan spread) on every side.
  const double spread = 0.05;
  const ConvexPolygon g = beam_footprint(t, square(0.5, 2.0), w, spread, 1e-6);
  REQUIRE(g.n >= 4);
  for (int k = 0; k < f.n; ++k) CHECK(contains(g, f.v[static_cast<size_t>(k)], 1e-12));
  const double reach = 2.0 / std::cos(th) * std::tan(spread) / std::cos(th);  // (stretched along x)
  CHECK(g.area() > f.area());
  CHECK(g.area() < std::pow(1.0 + 2 * reach, 2) / 400);
  // The beam from below the floor, a mirror behind it, or a beam the floor faces away from:
  // nothing.
  CHECK(beam_footprint(t, square(0.5, -2.0), w, 0.0, 1e-6).n == 0);
  CHECK(beam_footprint(t, square(0.5, 2.0), Vector3d(std::sin(th), 0, -std::cos(th)), 0.0, 1e-6).n == 0);
  // A mirror crossing the floor's plane: only its part above it casts a footprint (a √2 × 1 m
  // rectangle tilted 45° about y through the floor: its upper half projects onto 0 ≤ x ≤ 0.5,
  // 0.5 m², along the vertical).
  std::vector<Vector3d> tilted = {{-0.5, -0.5, -0.5}, {0.5, -0.5, 0.5}, {0.5, 0.5, 0.5}, {-0.5, 0.5, -0.5}};
  for (Vector3d& x : tilted) x += Vector3d(-3, -3, 0);  // (inside the triangle: x + y < 0)
  const ConvexPolygon h = beam_footprint(t, tilted, Vector3d::UnitZ(), 0.0, 1e-9);
  REQUIRE(h.n >= 3);
  CHECK(h.area() == Approx(0.5 / 400).epsilon(1e-6));
  // A footprint reaching past the triangle's edge is clipped to it: the square centred on the
  // edge b2 = 0 keeps the half inside.
  const ConvexPolygon e = beam_footprint(t, {{-0.5, -10.5, 1}, {0.5, -10.5, 1}, {0.5, -9.5, 1}, {-0.5, -9.5, 1}},
                                         Vector3d::UnitZ(), 0.0, 1e-9);
  CHECK(e.area() == Approx(0.5 / 400).epsilon(1e-9));
}

TEST_CASE("beam footprint: one hull per plane, clipped to each of its triangles", "[footprint]") {
  // The 20 m square floor as two triangles; a 1 m square mirror 2 m up, its beam at 30°
  // landing across their shared diagonal. The plane's hull clipped to each triangle gives that
  // triangle's footprint (as beam_footprint does it alone), and the two add up to the 1 m² of
  // the projection.
  const PlaneTriangle lower = PlaneTriangle::from({-10, -10, 0}, {20, 0, 0}, {20, 20, 0});
  const PlaneTriangle upper = PlaneTriangle::from({-10, -10, 0}, {20, 20, 0}, {0, 20, 0});
  const double th = 30.0 * M_PI / 180;
  const Vector3d w(std::sin(th), 0, std::cos(th));
  std::vector<Vector3d> mirror = square(0.5, 2.0);
  for (Vector3d& x : mirror) x += Vector3d(2 * std::tan(th), 0, 0);  // (its footprint centred on the diagonal)
  const std::vector<Vector3d> hull = beam_hull_on_plane(lower.p0, lower.n, mirror, w, 0.0, 1e-6);
  REQUIRE(hull.size() == 4);
  double total = 0.0;
  for (const PlaneTriangle& t : {lower, upper}) {
    const ConvexPolygon f = clip_hull_to_triangle(t, hull), g = beam_footprint(t, mirror, w, 0.0, 1e-6);
    REQUIRE(f.n >= 3);
    CHECK(f.area() == Approx(g.area()).epsilon(1e-12));
    total += f.area() * 2.0 * 0.5 * t.e1.cross(t.e2).norm();  // (b-coordinates: the triangle has area ½)
  }
  CHECK(total == Approx(1.0).epsilon(1e-9));
  // A beam the plane faces away from: no hull.
  CHECK(beam_hull_on_plane(lower.p0, lower.n, mirror, Vector3d(std::sin(th), 0, -std::cos(th)), 0.0, 1e-6).empty());
}

TEST_CASE("planar outline: the hull of a face group's vertices, counter-clockwise about its normal", "[footprint]") {
  // Two triangles of a square plus an interior and an edge point: the hull is the 4 corners.
  const Vector3d n = Vector3d(1, 1, 0).normalized(), u = Vector3d(0, 0, 1), v = n.cross(u);
  std::vector<Vector3d> pts;
  for (auto [a, b] : {std::pair{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}, {0.0, 0.0}, {2.0, 1.0}, {0.0, 1.0}, {1.0, 0.5}, {1.0, 0.0}})
    pts.push_back(a * u + b * v + Vector3d(3, -3, 0));
  const std::vector<Vector3d> h = planar_outline(pts, n);
  REQUIRE(h.size() == 4);
  double area = 0.0;  // signed, about n
  for (size_t k = 0; k < h.size(); ++k) area += 0.5 * (h[k] - h[0]).cross(h[(k + 1) % h.size()] - h[0]).dot(n);
  CHECK(area == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("mirror footprints: pdf() is the projected-area density of sample()", "[footprint]") {
  // Part 0: triangles 0 and 1 (projected areas 3 and 5 m²); two overlapping footprints on
  // triangle 0 and one on triangle 1, with guesses 1, 2 and 3.
  const double facing[2] = {3.0, 5.0};
  auto poly = [](std::initializer_list<Vector2d> v) {
    ConvexPolygon p;
    for (const Vector2d& x : v) p.v[static_cast<size_t>(p.n++)] = x;
    return p;
  };
  const ConvexPolygon a = poly({{0.1, 0.1}, {0.5, 0.1}, {0.5, 0.4}, {0.1, 0.4}});
  const ConvexPolygon b = poly({{0.3, 0.2}, {0.7, 0.2}, {0.3, 0.6}});
  const ConvexPolygon c = poly({{0.0, 0.0}, {0.2, 0.0}, {0.0, 0.2}});
  MirrorFootprints fp(1);
  fp.add(0, 0, a, 2 * a.area() * facing[0], 1.0, MirrorFootprints::kAimMirrors);
  fp.add(0, 0, b, 2 * b.area() * facing[0], 2.0, MirrorFootprints::kAimNone);
  fp.add(0, 1, c, 2 * c.area() * facing[1], 3.0, 0);  // (a source index: sample() hands it back)
  fp.finish({2.0});
  CHECK(fp.share(0) == Approx(0.5 * 6.0 / 8.0));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // ∫ pdf dA⊥ over both triangles by uniform points: 1. And the share of draws on triangle 0
  // with b1 < 0.35 against ∫ pdf there.
  const int n = 400000;
  double integral = 0.0, region = 0.0;
  for (unsigned tri = 0; tri < 2; ++tri)
    for (int i = 0; i < n; ++i) {
      double b1 = u(rng), b2 = u(rng);
      if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
      const double p = fp.pdf(0, tri, {b1, b2}) * facing[tri] / n;
      integral += p;
      if (tri == 0 && b1 < 0.35) region += p;
    }
  CHECK(integral == Approx(1.0).margin(0.01));
  int in_region = 0, wrong_aim = 0;
  for (int i = 0; i < n; ++i) {
    unsigned tri;
    Vector2d x;
    const int aim = fp.sample(0, u(rng), u(rng), tri, x);
    REQUIRE(fp.pdf(0, tri, x) > 0.0);  // every draw lands where the density says it can
    wrong_aim += tri == 1 ? aim != 0 : aim == 0;  // each draw says which footprint it came from
    in_region += tri == 0 && x.x() < 0.35;
  }
  const double share = static_cast<double>(in_region) / n;
  INFO("share of draws " << share << ", integral of pdf " << region);
  CHECK(share == Approx(region).margin(4 * std::sqrt(region * (1 - region) / n) + 0.005));
  CHECK(wrong_aim == 0);
  // A point on no footprint has density 0; an empty set of footprints draws nothing.
  CHECK(fp.pdf(0, 1, {0.5, 0.4}) == 0.0);
  MirrorFootprints none(1);
  none.finish({1.0});
  CHECK(none.share(0) == 0.0);
}
