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
