// The per-vertex mirror-image guides (renderer/integrator/mirror_guides.hpp): pdf() must be
// the exact solid-angle density of sample()'s successful draws, or the path tracer's mixture
// would be biased. Checked against quantities computed here independently: the solid angle of
// the two caps' intersection by uniform sampling of the whole sphere, and the probability of
// a successful draw into a half-space against ∫ pdf over it.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "renderer/integrator/mirror_guides.hpp"

using namespace glint::render;
using Eigen::Vector3d;

namespace {

constexpr double kPiT = 3.14159265358979323846;

// Uniform on the cap of half-angle θ about unit axis a (its own frame, not ConeSampler's).
Vector3d uniform_cap(std::mt19937_64& rng, const Vector3d& a, double cos_theta) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double z = 1.0 - u(rng) * (1.0 - cos_theta), phi = 2.0 * kPiT * u(rng);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  const Vector3d t = a.unitOrthogonal(), b = a.cross(t);
  return s * std::cos(phi) * t + s * std::sin(phi) * b + z * a;
}

// An image whose cone (11° half-angle, the aluminium tape's) points along +x, its face group
// a sphere of radius 0.5 m centred 'd' metres from the origin along 'toward'.
MirrorImage image(const Vector3d& axis, const Vector3d& toward, double d) {
  return {ConeSampler(axis.normalized(), std::cos(11.0 * kPiT / 180)), d * toward.normalized(), 0.5};
}

// Whether w lies in both the cone and the cap the sphere fills as seen from the origin: the
// support of the image's density, written out here independently of the class.
bool in_support(const MirrorImage& m, const Vector3d& w) {
  const double d = m.centre.norm();
  const bool in_sphere_cap = d <= m.radius || w.dot(m.centre / d) >= std::sqrt(1.0 - m.radius * m.radius / (d * d));
  return m.cone.contains(w) && in_sphere_cap;
}

}  // namespace

TEST_CASE("mirror guides: an image is aimed at only where its cone meets the face's sphere", "[render][mirror]") {
  const Vector3d x = Vector3d::Zero();
  const MirrorImage ahead = image({1, 0, 0}, {1, 0.1, 0}, 5.0);  // the sphere inside the cone
  const MirrorImage aside = image({1, 0, 0}, {0, 1, 0}, 5.0);    // 90° off the cone's axis
  const MirrorImage around = image({1, 0, 0}, {0, 1, 0}, 0.3);   // the point inside the sphere
  const MirrorImage imgs[] = {ahead, aside, around};
  CHECK(VertexMirrors(&ahead, 1, x).size() == 1);
  CHECK(VertexMirrors(&aside, 1, x).size() == 0);
  CHECK(VertexMirrors(&around, 1, x).size() == 1);
  CHECK(VertexMirrors(imgs, 3, x).size() == 2);
}

TEST_CASE("mirror guides: the density integrates to the draws' success rate and 1/pdf to the support's solid angle",
          "[render][mirror]") {
  const Vector3d x = Vector3d::Zero();
  // far (the sphere's cap, 2.9°, is smaller than the cone), near (the cone is the smaller),
  // straddling (the caps overlap in part), inside the sphere, and two images at once
  const std::vector<std::vector<MirrorImage>> cases = {
      {image({1, 0, 0}, {1, 0.05, 0}, 10.0)},
      {image({1, 0, 0}, {1, 0, 0.1}, 0.9)},
      {image({1, 0, 0}, {1, 0.3, 0}, 3.0)},
      {image({0, 0, 1}, {1, 0, 0}, 0.2)},
      {image({1, 0, 0}, {1, 0.05, 0}, 10.0), image({0.9, 0.1, 0.3}, {1, 0.3, 0.2}, 2.0)},
  };
  for (size_t c = 0; c < cases.size(); ++c) {
    const auto& imgs = cases[c];
    const VertexMirrors vm(imgs.data(), static_cast<int>(imgs.size()), x);
    REQUIRE(vm.size() == static_cast<int>(imgs.size()));
    std::mt19937_64 rng(7 + c);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // (1) draws: success rate, success rate into the half-space y > 0, and E[1{ok}/pdf]
    const int n = 400000;
    double ok = 0, ok_half = 0, inv_pdf = 0;
    for (int i = 0; i < n; ++i) {
      Vector3d w;
      if (!vm.sample(u(rng), u(rng), u(rng), w)) continue;
      const double p = vm.pdf(w);
      REQUIRE(p > 0.0);
      ok += 1, ok_half += w.y() > 0 ? 1 : 0, inv_pdf += 1.0 / p;
    }
    // (2) uniformly over a 35° cap about the first cone's axis, which holds every support here
    // (checked: pdf() vanishes on its rim): ∫ pdf, ∫ pdf over y > 0, the support's solid angle
    const Vector3d a0 = imgs[0].cone.frame.z;
    const double cos35 = std::cos(35.0 * kPiT / 180), cap_sr = 2 * kPiT * (1 - cos35);
    for (int i = 0; i < 360; ++i) {
      const Vector3d t = a0.unitOrthogonal(), b = a0.cross(t);
      const double phi = i * kPiT / 180, sin35 = std::sqrt(1 - cos35 * cos35);
      CHECK(vm.pdf(cos35 * a0 + sin35 * (std::cos(phi) * t + std::sin(phi) * b)) == 0.0);
    }
    const int m = 4000000;
    double int_pdf = 0, int_half = 0, support = 0;
    for (int i = 0; i < m; ++i) {
      const Vector3d w = uniform_cap(rng, a0, cos35);
      const double p = vm.pdf(w);
      int_pdf += p, int_half += w.y() > 0 ? p : 0.0;
      bool in_any = false;
      for (const auto& im : imgs) in_any = in_any || in_support(im, w);
      support += in_any ? 1 : 0;
      CHECK(((p > 0.0) == in_any));
    }
    int_pdf *= cap_sr / m, int_half *= cap_sr / m, support *= cap_sr / m;
    INFO("case " << c << ": success " << ok / n << " vs ∫pdf " << int_pdf << "; half " << ok_half / n << " vs "
                 << int_half << "; E[1/pdf] " << inv_pdf / n << " vs support " << support);
    CHECK(ok / n == Approx(int_pdf).epsilon(0.02));
    CHECK(ok_half / n == Approx(int_half).epsilon(0.03).margin(0.002));
    if (imgs.size() == 1) CHECK(inv_pdf / n == Approx(support).epsilon(0.03));  // one image: a uniform density
  }
}

namespace {

// A face in the plane z = 0 (normal +z) lit by the Sun at incidence θ_sun, seen from the origin
// through its image's cone (11°, the tape's) and its sphere (radius r, centre at distance d along
// the cone's axis); lobe N = 1000 (0: the cone alone).
MirrorImage lobe_image(double incidence_deg, double d, double r, double lobe) {
  const double t = incidence_deg * kPiT / 180;
  const Vector3d n(0, 0, 1), s(std::sin(t), 0, std::cos(t));
  const Vector3d axis = s - 2.0 * s.dot(n) * n;  // the direction of travel that the face sends to the Sun
  MirrorImage m{ConeSampler(axis, std::cos(11.0 * kPiT / 180)), d * axis, r};
  m.normal = n, m.sun = s, m.lobe_exponent = lobe;
  return m;
}

// The glint a point sees along w in the face: the half-vector law (n·h)^N, h between the Sun
// and −w — what the lobe draws are for.
double glint_seen(const MirrorImage& m, const Vector3d& w) {
  const Vector3d h = (m.sun - w).normalized();
  const double c = m.normal.dot(h);
  return w.dot(m.normal) < 0.0 && c > 0.0 ? std::pow(c, 1000.0) : 0.0;
}

}  // namespace

TEST_CASE("mirror guides: lobe draws have the density pdf() gives", "[render][mirror]") {
  const Vector3d x = Vector3d::Zero();
  // outside the sphere (its 19.5° cap holds the 11° cone), and inside it (no cap)
  for (const MirrorImage& img : {lobe_image(73, 3.0, 1.0, 1000), lobe_image(30, 3.0, 1.0, 1000), lobe_image(73, 0.5, 1.0, 1000)}) {
    const VertexMirrors vm(&img, 1, x);
    REQUIRE(vm.size() == 1);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vector3d a = img.cone.frame.z;
    const double cos3 = std::cos(3.0 * kPiT / 180), cos10 = std::cos(10.0 * kPiT / 180);
    // E[1{w ∈ C} / pdf(w)] over the draws is the solid angle of C wherever pdf > 0 on C
    const int n = 1000000;
    double in3 = 0, in10 = 0, ok = 0, ok_in35 = 0;
    const double cos35 = std::cos(35.0 * kPiT / 180);
    for (int i = 0; i < n; ++i) {
      Vector3d w;
      if (!vm.sample(u(rng), u(rng), u(rng), w)) continue;
      const double p = vm.pdf(w);
      REQUIRE(p > 0.0);
      ok += 1;
      if (w.dot(a) >= cos3) in3 += 1.0 / p;
      if (w.dot(a) >= cos10) in10 += 1.0 / p;
      if (w.dot(a) >= cos35) ok_in35 += 1;
    }
    CHECK(in3 / n == Approx(2 * kPiT * (1 - cos3)).epsilon(0.02));
    CHECK(in10 / n == Approx(2 * kPiT * (1 - cos10)).epsilon(0.02));
    // ∫ pdf over the 35° cap (uniform points, and the lobe's core by a fine cap of its own) is
    // the share of draws that land there
    const int m = 4000000;
    double int_pdf = 0;
    for (int i = 0; i < m; ++i) {
      const bool core = i % 2 == 0;  // half the points in the 3° core, where the lobe peaks
      const Vector3d w = uniform_cap(rng, a, core ? cos3 : cos35);
      const double p = vm.pdf(w);
      if (core) int_pdf += p * 2 * kPiT * (1 - cos3);
      else if (w.dot(a) < cos3) int_pdf += p * 2 * kPiT * (1 - cos35);
    }
    int_pdf /= m / 2;
    INFO("incidence " << std::acos(img.sun.z()) * 180 / kPiT << ", d " << img.centre.norm() << ": draws in 35° "
                      << ok_in35 / n << " vs ∫pdf " << int_pdf);
    CHECK(ok_in35 / n == Approx(int_pdf).epsilon(0.02));
  }
}

TEST_CASE("mirror guides: at grazing incidence the lobe draws cut the glint's variance", "[render][mirror]") {
  // The same integral ∫ glint dω by the cone alone and by the cone + lobe mixture: equal means
  // (both unbiased), and the mixture's relative variance several times lower at 73° incidence,
  // where the glint is a sheet 3.5× thinner across the plane of incidence than along it.
  const Vector3d x = Vector3d::Zero();
  const MirrorImage with = lobe_image(73, 3.0, 1.0, 1000), without = lobe_image(73, 3.0, 1.0, 0);
  double mean[2], rel_var[2];
  int k = 0;
  for (const MirrorImage& img : {with, without}) {
    const VertexMirrors vm(&img, 1, x);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 2000000;
    double s1 = 0, s2 = 0;
    for (int i = 0; i < n; ++i) {
      Vector3d w;
      if (!vm.sample(u(rng), u(rng), u(rng), w)) continue;
      const double y = glint_seen(img, w) / vm.pdf(w);
      s1 += y, s2 += y * y;
    }
    mean[k] = s1 / n, rel_var[k] = (s2 / n - mean[k] * mean[k]) / (mean[k] * mean[k]);
    ++k;
  }
  INFO("mean " << mean[0] << " vs " << mean[1] << "; relative variance " << rel_var[0] << " vs " << rel_var[1]);
  // the cone-only estimate's own standard error is √(rel_var/n) ≈ 0.4%: 2% is > 4σ
  CHECK(mean[0] == Approx(mean[1]).epsilon(0.02));
  CHECK(rel_var[1] > 4.0 * rel_var[0]);
}
