// The raster engine's Sun-disk quadrature (renderer/raster/sun_disk.hpp) against closed forms:
// the rule's directions lie inside the path tracer's disk, a surface facing the Sun receives
// exactly the irradiance of a uniform disk, and ∫ cos^m over the cone matches its closed form;
// Lambertian lobes keep the point Sun, the mirror needs many points.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/integrator/path_tracer.hpp"
#include "renderer/material/material.hpp"
#include "renderer/raster/sun_disk.hpp"

using namespace glint::render;

namespace {
const MaterialLibrary& library() {
  static const MaterialLibrary lib = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  return lib;
}
int points_for(const std::string& material) {
  return raster::disk_rule_for(*library().get(material, "test").make_bxdf({band_index("V")}), 1).points;
}
}  // namespace

TEST_CASE("Sun-disk rule: inside the disk, exact for a surface facing the Sun, cos^m moments", "[raster][sun-disk]") {
  const Vec3 sun = Vec3(0.3, -0.5, 0.8).normalized();
  const double cos_a = std::cos(kSunAngularRadiusRad);
  for (int n : raster::kDiskRuleSizes) {
    const raster::SunDiskRule r = raster::sun_disk_rule(sun, n);
    REQUIRE(r.dirs.size() == static_cast<size_t>(n));
    double irradiance = 0.0;
    for (size_t k = 0; k < r.dirs.size(); ++k) {
      CHECK(r.dirs[k].norm() == Approx(1.0).epsilon(1e-12));
      CHECK(r.dirs[k].dot(sun) >= cos_a - 1e-12);
      irradiance += r.weights[k] * r.dirs[k].dot(sun);
    }
    CHECK(irradiance == Approx(1.0).epsilon(1e-12));
    if (n == 1) CHECK(r.dirs[0] == sun);
    // The centroid is the Sun's centre: opposite pairs, so linear variations integrate exactly.
    Vec3 mean = Vec3::Zero();
    for (const Vec3& d : r.dirs) mean += d;
    CHECK((mean / n).normalized().dot(sun) == Approx(1.0).epsilon(1e-14));
  }
  // ∫_cone cos^m δ dω / ∫_cone cos δ dω = (2/(m+1)) (1 − cos^{m+1} α) / sin² α, for a steep
  // m whose value changes across the disk (m = 2e5: cos^m at the rim ≈ e^{-2.2}).
  const double m = 2e5;
  const double expected = 2.0 / (m + 1.0) * (1.0 - std::pow(cos_a, m + 1.0)) / (1.0 - cos_a * cos_a);
  const raster::SunDiskRule r = raster::sun_disk_rule(sun, raster::kDiskRuleSizes.back());
  double got = 0.0;
  for (size_t k = 0; k < r.dirs.size(); ++k) got += r.weights[k] * std::pow(r.dirs[k].dot(sun), m);
  CHECK(got == Approx(expected).epsilon(1e-3));
}

TEST_CASE("Sun-disk rule size per material: one point for Lambertian lobes, many for the mirror", "[raster][sun-disk]") {
  CHECK(points_for("lambert50") == 1);
  CHECK(points_for("white_paint") == 1);
  CHECK(points_for("graphite") == 1);
  const int solar = points_for("solar_cell"), tape = points_for("aluminium_tape"), mirror = points_for("mirror");
  CHECK(solar > 1);
  CHECK(mirror >= solar);
  CHECK(mirror >= tape);
  CHECK(mirror >= 96);
  auto cut_deg = [](const std::string& material) {
    return raster::disk_rule_for(*library().get(material, "test").make_bxdf({band_index("V")}), 1).cut_rad * 180 / M_PI;
  };
  // the rule is needed near the mirror direction only: a narrower lobe has a smaller cut
  CHECK(cut_deg("mirror") > 0.27);
  CHECK(cut_deg("mirror") < cut_deg("solar_cell"));
  CHECK(cut_deg("solar_cell") < 30.0);
  WARN("Sun-disk cut [deg]: mli " << cut_deg("mli") << ", aluminium_tape " << cut_deg("aluminium_tape") << ", solar_cell "
                                  << cut_deg("solar_cell") << ", mirror " << cut_deg("mirror"));
  WARN("Sun-disk points: mli " << points_for("mli") << ", aluminised_kapton " << points_for("aluminised_kapton")
                               << ", bare_aluminium " << points_for("bare_aluminium") << ", aluminium_tape " << tape
                               << ", solar_cell " << solar << ", mirror " << mirror);
}
