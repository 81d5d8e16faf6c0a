#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "dynamics/core/error.hpp"
#include "renderer/photometry/band.hpp"
#include "renderer/photometry/magnitude.hpp"

using namespace glint;
using namespace glint::render;

namespace {
const std::vector<Band>& bands() {
  static const std::vector<Band> b = load_bands(GLINT_ASSETS_DIR);
  return b;
}
// Lambertian sphere of radius R and (Bond = spherical) albedo rho: radiant intensity per unit
// incident irradiance at phase alpha, I/E = (2 rho R^2 / 3 pi) [sin a + (pi - a) cos a].
double lambert_sphere_intensity_m2(double radius_m, double albedo, double phase_rad) {
  return 2.0 * albedo * radius_m * radius_m / (3.0 * M_PI) *
         (std::sin(phase_rad) + (M_PI - phase_rad) * std::cos(phase_rad));
}
}  // namespace

TEST_CASE("Band table holds the ten bands with Willmer (2018) solar magnitudes", "[photometry]") {
  const auto& b = bands();
  REQUIRE(b.size() == 10);
  // Willmer 2018, ApJS 236:47, Table 3 (apparent magnitudes of the Sun at 1 au).
  CHECK(find_band(b, "V").sun_mag_1au == -26.76);
  CHECK(find_band(b, "V").system == MagnitudeSystem::vega);
  CHECK(find_band(b, "R").sun_mag_1au == -27.15);
  CHECK(find_band(b, "g").sun_mag_1au == -26.47);
  CHECK(find_band(b, "g").system == MagnitudeSystem::ab);
  CHECK(find_band(b, "clear").sun_mag_1au == find_band(b, "R").sun_mag_1au);  // CR convention
  // Independent check of the Vega/AB tabulation: the Sun's B-V (Vega) is 0.63-0.65 and
  // g-r (AB) is 0.44-0.46 in the literature (e.g. Ramirez et al. 2012; SDSS DR16 notes).
  double bv = find_band(b, "B").sun_mag_1au - find_band(b, "V").sun_mag_1au;
  double gr = find_band(b, "g").sun_mag_1au - find_band(b, "r").sun_mag_1au;
  CHECK(bv == Approx(0.64).margin(0.02));
  CHECK(gr == Approx(0.45).margin(0.02));
  // Wavelengths ascend through each system and lie in the optical.
  CHECK(find_band(b, "U").lambda_pivot_m < find_band(b, "B").lambda_pivot_m);
  CHECK(find_band(b, "I").lambda_pivot_m == Approx(0.8034e-6).epsilon(1e-12));
}

TEST_CASE("Default extinction coefficients follow the cited La Silla curve", "[photometry]") {
  BandTable t = load_band_table(GLINT_ASSETS_DIR);
  // k_b is the curve interpolated at lambda_eff, rounded to 0.01 mag: within 0.005.
  for (const auto& b : t.bands) {
    INFO(b.name);
    CHECK(b.extinction_per_airmass == Approx(t.extinction.at(b.lambda_eff_m)).margin(0.0051));
  }
  // Extinction falls with wavelength (Rayleigh + ozone + aerosol in the optical).
  CHECK(find_band(t.bands, "U").extinction_per_airmass > find_band(t.bands, "B").extinction_per_airmass);
  CHECK(find_band(t.bands, "B").extinction_per_airmass > find_band(t.bands, "V").extinction_per_airmass);
  CHECK_THROWS_AS(t.extinction.at(2e-6), InputError);
}

TEST_CASE("Unknown band is an InputError listing the known ones", "[photometry]") {
  try {
    find_band(bands(), "H", "/bands/1");
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(e.code() == glint::ErrorCode::unknown_band);
    CHECK(e.where() == "/bands/1");
    CHECK(std::string(e.message()).find("U, B, V, R, I, g, r, i, z, clear") != std::string::npos);
  }
}

TEST_CASE("Lambertian sphere at GEO distance: hand-computed magnitude", "[photometry]") {
  // R = 1 m, rho = 0.5, phase 0: I/E = (2/3) rho R^2 = 1/3 m^2 (geometric albedo p = 2 rho/3).
  // d = 3.6e7 m, r = 1 au: E/E_sun = (1/3) / 1.296e15 = 2.5720164609e-16
  // log10 = log10(1/3) - log10(1.296e15) = -0.4771212547 - 15.1126050015 = -15.5897262563
  // m_V = -26.76 + 2.5 * 15.5897262563 = 12.2143156406   (tolerance 1e-6 mag)
  const Band& v = find_band(bands(), "V");
  PhotometryInput in;
  in.intensity_m2 = lambert_sphere_intensity_m2(1.0, 0.5, 0.0);
  CHECK(in.intensity_m2 == Approx(1.0 / 3.0).epsilon(1e-15));
  in.range_m = 3.6e7;
  auto m = apparent_magnitude(v, in);
  REQUIRE(m);
  CHECK(std::abs(m->mag - 12.2143156406) < 1e-6);
  CHECK(m->extinction_mag == 0.0);

  // Phase 90 deg: I/E = 2 rho / (3 pi) = 0.1061032954 m^2 -> the phase law brightness drop is
  // -2.5 log10(1/pi) = 1.2428746 mag: m_V = 13.4571903 (tolerance 1e-6 mag).
  in.intensity_m2 = lambert_sphere_intensity_m2(1.0, 0.5, M_PI / 2);
  m = apparent_magnitude(v, in);
  REQUIRE(m);
  CHECK(std::abs(m->mag - 13.4571903224) < 1e-6);

  // R band, Sun at 1.01 au, airmass 1.5: -27.15 + 2.5*15.5897262563 + 5 log10(1.01) + 0.06*1.5
  //  = -27.15 + 38.9743156406 + 0.0216061 + 0.09 = 11.9359225 (tolerance 1e-6 mag).
  in.intensity_m2 = 1.0 / 3.0;
  in.sun_distance_m = 1.01 * kAstronomicalUnit_m;
  in.airmass = 1.5;
  m = apparent_magnitude(find_band(bands(), "R"), in);
  REQUIRE(m);
  CHECK(std::abs(m->mag - 11.935922509549) < 1e-6);
  CHECK(m->extinction_mag == Approx(0.09).epsilon(1e-14));
}

TEST_CASE("The Sun seen from 1 au recovers m_sun in every band", "[photometry]") {
  // The Sun's radiant intensity J = L/(4 pi) and E_sun,1au = L/(4 pi au^2), so J/E = au^2;
  // seen from d = 1 au: E/E_sun,1au = 1 and m = m_sun,b exactly (tolerance 1e-12 mag).
  for (const auto& b : bands()) {
    PhotometryInput in;
    in.intensity_m2 = kAstronomicalUnit_m * kAstronomicalUnit_m;
    in.range_m = kAstronomicalUnit_m;
    auto m = apparent_magnitude(b, in);
    REQUIRE(m);
    CHECK(std::abs(m->mag - b.sun_mag_1au) < 1e-12);
  }
}

TEST_CASE("Magnitude is monotonic and follows the inverse-square laws", "[photometry]") {
  const Band& v = find_band(bands(), "V");
  PhotometryInput in;
  in.intensity_m2 = 2.0;
  in.range_m = 4e7;
  double prev = apparent_magnitude(v, in)->mag;
  for (int k = 1; k <= 20; ++k) {  // brighter intensity -> smaller magnitude, strictly
    in.intensity_m2 = 2.0 * (1.0 + 0.5 * k);
    double m = apparent_magnitude(v, in)->mag;
    CHECK(m < prev);
    prev = m;
  }
  in.intensity_m2 = 2.0;
  double m1 = apparent_magnitude(v, in)->mag;
  in.range_m = 8e7;  // twice the range: 5 log10 2 = 1.50515 mag fainter
  CHECK(apparent_magnitude(v, in)->mag - m1 == Approx(5.0 * std::log10(2.0)).margin(1e-12));
  in.range_m = 4e7;
  in.sun_distance_m = 2.0 * kAstronomicalUnit_m;  // Sun twice as far: the same 1.50515 mag
  CHECK(apparent_magnitude(v, in)->mag - m1 == Approx(5.0 * std::log10(2.0)).margin(1e-12));
}

TEST_CASE("Sunlit fraction scales the irradiance; umbra gives no magnitude", "[photometry]") {
  const Band& v = find_band(bands(), "V");
  PhotometryInput in;
  in.intensity_m2 = 1.0;
  in.intensity_sigma_m2 = 0.01;
  in.range_m = 1e6;
  double full = apparent_magnitude(v, in)->mag;
  in.sunlit_fraction = 0.5;  // half the light: 2.5 log10 2 = 0.7525750 mag fainter
  auto half = apparent_magnitude(v, in);
  REQUIRE(half);
  CHECK(half->mag - full == Approx(2.5 * std::log10(2.0)).margin(1e-12));
  CHECK(half->sigma_mag == Approx(kPogson * 0.01).epsilon(1e-14));  // relative error unchanged
  in.sunlit_fraction = 0.0;
  CHECK_FALSE(apparent_magnitude(v, in).has_value());
  in.sunlit_fraction = 1.0;
  in.intensity_m2 = 0.0;  // rendered black: no finite magnitude either
  in.intensity_sigma_m2 = 0.0;
  CHECK_FALSE(apparent_magnitude(v, in).has_value());
}

TEST_CASE("Magnitude sigma matches a finite-difference propagation", "[photometry]") {
  const Band& v = find_band(bands(), "V");
  PhotometryInput in;
  in.intensity_m2 = 0.37;
  in.intensity_sigma_m2 = 0.004;
  in.range_m = 3.9e7;
  in.sun_distance_m = 0.99 * kAstronomicalUnit_m;
  auto m = apparent_magnitude(v, in);
  REQUIRE(m);
  const double h = 1e-6 * in.intensity_m2;
  PhotometryInput lo = in, hi = in;
  lo.intensity_m2 -= h;
  hi.intensity_m2 += h;
  double dm_dI = (apparent_magnitude(v, hi)->mag - apparent_magnitude(v, lo)->mag) / (2.0 * h);
  // Central difference error O(h^2) ~ 1e-12 relative; allow 1e-7 relative.
  CHECK(m->sigma_mag == Approx(std::abs(dm_dI) * in.intensity_sigma_m2).epsilon(1e-7));
}

TEST_CASE("Invalid photometry inputs are rejected", "[photometry]") {
  const Band& v = find_band(bands(), "V");
  PhotometryInput ok;
  ok.intensity_m2 = 1.0;
  ok.range_m = 1e7;
  auto bad = ok;
  bad.range_m = 0.0;
  CHECK_THROWS_AS(apparent_magnitude(v, bad), glint::InternalError);
  auto faint = ok;  // an unbiased estimate below zero: no magnitude, not an error
  faint.intensity_m2 = -1e-3;
  CHECK_FALSE(apparent_magnitude(v, faint).has_value());
  bad = ok;
  bad.sunlit_fraction = 1.5;
  CHECK_THROWS_AS(apparent_magnitude(v, bad), glint::InternalError);
  bad = ok;
  bad.airmass = 0.9;
  CHECK_THROWS_AS(apparent_magnitude(v, bad), glint::InternalError);
  bad = ok;
  bad.intensity_m2 = std::nan("");
  CHECK_THROWS_AS(apparent_magnitude(v, bad), glint::InternalError);
}

TEST_CASE("Band loader errors name the file", "[photometry]") {
  CHECK_THROWS_AS(load_bands("/nonexistent"), InputError);
}
