// The statistical wrinkles' average BRDF (wrinkled_shading.cpp) has two evaluations: from the
// cosines of wo, wi and h with each normal (isotropic BxDFs), and through a shading frame per
// normal (anisotropic ones, needing the tangent). For an isotropic BxDF the tangent changes no
// value, so the two must agree wherever the frame path is forced by an anisotropic flag.
#include <catch2/catch.hpp>

#include <cmath>
#include <initializer_list>

#include "renderer/integrator/path_tracer_detail.hpp"
#include "renderer/material/ashikhmin_shirley.hpp"
#include "renderer/material/lambert.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using glint::render::test::hashed_uniform;
using namespace glint::render::path_tracer_detail;

namespace {

Vec3 random_dir(std::uint64_t i, std::uint64_t d) {
  const double z = 2 * hashed_uniform(i, d) - 1, phi = 2 * kPi * hashed_uniform(i, d + 1), r = std::sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace

TEST_CASE("wrinkle average: the cosine path equals the frame path (rel 2e-6)", "[wrinkles]") {
  const AshikhminShirley mli(Spectrum(0.05f), Spectrum(0.8f), 300, 300);
  const AshikhminShirley fractional(Spectrum(0.3f), Spectrum(0.5f), 40.5, 40.5);
  const Lambert paint(Spectrum(0.6f));
  MacroRoughness field;
  field.rms_slope = 0.08;
  int lit = 0;
  for (const BxDF* m : std::initializer_list<const BxDF*>{&mli, &fractional, &paint})
    for (int i = 0; i < 3000; ++i) {
      Interaction it;
      const Vec3 n0 = random_dir(i, 1);
      it.wrinkle_axes = ShadingFrame::from_normal(n0);
      it.wo = random_dir(i, 3);
      if (it.wo.dot(n0) < 0) it.wo = -it.wo;
      Vec3 wi = random_dir(i, 5);
      if (i % 2) wi = (2 * n0.dot(it.wo) * n0 - it.wo + 0.2 * wi).normalized();  // near the glint
      it.wrinkles = &field;
      it.bxdf = m;
      it.lobe_exponent = m == &paint ? 0.0 : 300.0;
      it.wrinkle_shift = {hashed_uniform(i, 7), hashed_uniform(i, 8)};
      it.tangent = random_dir(i, 9);
      it.isotropic = true;
      const Spectrum by_cosines = wrinkle_averaged_brdf_cos(it, wi, wi);
      it.isotropic = false;  // a frame per normal, built about the tangent
      const Spectrum by_frames = wrinkle_averaged_brdf_cos(it, wi, wi);
      // (the frame path sums the lattice's float spectra, the cosine path its doubles and makes
      // one float spectrum: they agree to float rounding, a few 1e-7; a wrong cosine is off by far more)
      REQUIRE(by_cosines[0] == Approx(by_frames[0]).epsilon(2e-6).margin(1e-300));
      if (by_frames[0] > 0) ++lit;
    }
  REQUIRE(lit > 3000);
}
