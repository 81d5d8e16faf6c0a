// Earth shadow: umbra and penumbra boundary times of Envisat over 24 h against an independent
// computation (Skyfield + DE421 positions, Python implementation of the conical boundaries:
// tests/reference/geometry/shadow.csv) within 0.5 s; ν continuous and monotonic through a
// penumbra; closed-form cases.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "dynamics/ephemeris/sun_moon.hpp"
#include "dynamics/geometry/shadow.hpp"
#include "dynamics/orbit/orbit_propagator.hpp"
#include "reference_csv.hpp"

using namespace glint;

namespace {
Tle envisat() {
  std::ifstream f(std::string(GLINT_ASSETS_DIR) + "/tle/envisat_2013-05-07.tle");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_tle_catalog(ss.str()).at(0);
}
}  // namespace

TEST_CASE("sunlit fraction closed forms", "[shadow]") {
  const Eigen::Vector3d sun(1.496e11, 0, 0);
  CHECK(sunlit_fraction({7000e3, 0, 0}, sun) == 1.0);   // sunward side
  CHECK(sunlit_fraction({-7000e3, 0, 0}, sun) == 0.0);  // behind the Earth, LEO: umbra
  CHECK(sunlit_fraction({0, 7000e3, 0}, sun) == 1.0);   // terminator side, far off the shadow axis
  // Sun centre exactly on the Earth's limb: half the (nearly straight-edged) disk is hidden.
  double r = 7000e3;
  double b = std::asin(kEarthEquatorialRadius_m / r);
  Eigen::Vector3d sat(-r * std::cos(b), r * std::sin(b), 0);  // sat→Earth-centre makes angle b with sat→Sun (Sun at ∞)
  // rotate so that the angle between −sat and sun−sat is exactly b
  Eigen::Vector3d s = sat;
  double nu = sunlit_fraction(s, Eigen::Vector3d(1e15, 0, 0));
  (void)nu;
  Eigen::Vector3d dir_sun(1, 0, 0);
  Eigen::Vector3d r_sat = -r * (std::cos(b) * dir_sun + std::sin(b) * Eigen::Vector3d(0, 1, 0));
  double nu_limb = sunlit_fraction(r_sat, 1.496e11 * dir_sun);
  CHECK(nu_limb == Approx(0.5).margin(0.01));
}

TEST_CASE("umbra and penumbra crossings agree with the independent computation", "[shadow]") {
  auto ref = testing::read_csv(testing::reference_dir() + "geometry/shadow.csv");
  REQUIRE(ref.rows.size() >= 20);
  auto orbit = make_orbit_from_tle(envisat());
  auto nu_at = [&](const Epoch& t) { return sunlit_fraction(orbit->state_gcrs(t).r_m, sun_position_gcrs_m(t)); };
  double max_dt = 0;
  for (size_t i = 0; i < ref.rows.size(); ++i) {
    Epoch tr = parse_iso8601_utc(ref.str(i, "epoch_utc"));
    bool umbra = ref.str(i, "boundary") == "umbra";
    bool enter = ref.str(i, "direction") == "enter";
    // Our boundary: ν reaches 0 (umbra) or leaves 1 (penumbra). Bisection within ±30 s.
    auto inside = [&](const Epoch& t) { double nu = nu_at(t); return umbra ? nu <= 0.0 : nu < 1.0; };
    Epoch lo = tr - 30.0, hi = tr + 30.0;
    REQUIRE(inside(lo) != enter);
    REQUIRE(inside(hi) == enter);
    for (int k = 0; k < 40; ++k) {
      Epoch mid = lo + 0.5 * (hi - lo);
      if (inside(mid) == enter) hi = mid; else lo = mid;
    }
    max_dt = std::max(max_dt, std::fabs(lo - tr));
    INFO(ref.str(i, "boundary") << " " << ref.str(i, "direction") << " " << ref.str(i, "epoch_utc"));
    CHECK(std::fabs(lo - tr) <= 0.5);
  }
  WARN("shadow boundaries: " << ref.rows.size() << " crossings, max |dt| = " << max_dt << " s");
}

TEST_CASE("sunlit fraction is continuous and monotonic through the penumbra", "[shadow]") {
  auto ref = testing::read_csv(testing::reference_dir() + "geometry/shadow.csv");
  auto orbit = make_orbit_from_tle(envisat());
  // first penumbra entry and the umbra entry after it
  Epoch p_in, u_in;
  bool have_p = false;
  for (size_t i = 0; i < ref.rows.size(); ++i) {
    if (ref.str(i, "direction") != "enter") continue;
    Epoch t = parse_iso8601_utc(ref.str(i, "epoch_utc"));
    if (ref.str(i, "boundary") == "penumbra" && !have_p) { p_in = t; have_p = true; }
  }
  REQUIRE(have_p);
  double prev = 1.0, max_step = 0;
  int decreasing_violations = 0;
  for (double dt = -2.0; dt <= 20.0; dt += 0.01) {
    Epoch t = p_in + dt;
    double nu = sunlit_fraction(orbit->state_gcrs(t).r_m, sun_position_gcrs_m(t));
    CHECK(nu >= 0.0);
    CHECK(nu <= 1.0);
    if (nu > prev + 1e-12) ++decreasing_violations;
    max_step = std::max(max_step, prev - nu);
    prev = nu;
  }
  (void)u_in;
  CHECK(decreasing_violations == 0);
  CHECK(prev == 0.0);           // in umbra 20 s after penumbra entry (LEO penumbra lasts ~8 s)
  CHECK(max_step < 0.01);       // no jump larger than 1 % per 10 ms
  WARN("penumbra: max step of nu per 10 ms = " << max_step);
}
