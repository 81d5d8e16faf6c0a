// The sampler of directions toward the Sun's mirror images (renderer/sampling/
// mirror_image_sampler.hpp): its pdf must be the exact solid-angle density of its draws, or the
// path tracer's continuation mixture and MIS weights would be biased. Checked against closed
// forms: E[1/pdf · 1{d in cap}] is the cap's solid angle 2π(1 − cos θ), for caps inside and
// beyond the uniform cone; and E[4π pdf] = 1 under uniform directions (normalisation).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dynamics/core/constants.hpp"
#include "renderer/sampling/mirror_image_sampler.hpp"

using namespace glint::render;
using glint::kPi;

namespace {

struct MeanSe {
  double mean, se;
};

template <class F>
MeanSe average(int n, F f) {
  double s1 = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = f();
    s1 += x, s2 += x * x;
  }
  const double m = s1 / n;
  return {m, std::sqrt(std::max(0.0, s2 / n - m * m) / n)};
}

}  // namespace

TEST_CASE("mirror image sampler: E[1/pdf] over a cap is the cap's solid angle", "[render][mirror]") {
  const Vec3 axis = Vec3(0.3, -0.4, 0.87).normalized();
  const double sun = 0.0047;
  for (const double lobe : {0.0365, 0.063, 0.3}) {  // cover glass, aluminium tape, a wide one
    const MirrorImageSampler s(axis, lobe, sun);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const double theta : {1.0 * lobe, 3.0 * lobe + sun, 4.5 * lobe}) {  // inside, at, beyond the cone
      const double cos_t = std::cos(theta);
      const MeanSe e = average(1000000, [&] {
        const auto d = s.sample(u(rng), u(rng));
        return d && d->dot(axis) >= cos_t ? 1.0 / s.pdf(*d) : 0.0;
      });
      const double omega = 2.0 * kPi * (1.0 - cos_t);
      INFO("lobe " << lobe << " theta " << theta << ": " << e.mean << " +- " << e.se << " vs " << omega);
      CHECK(std::abs(e.mean - omega) < 4.0 * e.se);
      CHECK(e.se < 0.01 * omega);  // so that a 4% error in pdf fails the check above
    }
  }
}

TEST_CASE("mirror image sampler: pdf integrates to one over the sphere", "[render][mirror]") {
  const MirrorImageSampler s(Vec3(-0.2, 0.9, 0.1).normalized(), 0.5, 0.0047);  // wide: uniform points see it
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  const MeanSe e = average(400000, [&] { return 4.0 * kPi * s.pdf(Vec3(g(rng), g(rng), g(rng)).normalized()); });
  INFO(e.mean << " +- " << e.se);
  CHECK(std::abs(e.mean - 1.0) < 4.0 * e.se);
  CHECK(e.se < 0.01);
}
