// Sites: GCRS positions against Skyfield (tests/reference/geometry/sites.csv, 240 epochs
// 1995–2045, the same UT1 − UTC, no polar motion) ≤ 1 m; the site list; range checks; airmass.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynamics/core/error.hpp"
#include "dynamics/frames/frames.hpp"
#include "dynamics/site/site.hpp"
#include "reference_csv.hpp"

using namespace glint;

TEST_CASE("site GCRS positions agree with Skyfield to 1 m", "[site][frames]") {
  auto t = testing::read_csv(testing::reference_dir() + "geometry/sites.csv");
  REQUIRE(t.rows.size() >= 200);
  double max_exact = 0, max_cached = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    Epoch e = parse_iso8601_utc(t.str(i, "epoch_utc"));
    Site s = find_site(GLINT_ASSETS_DIR, t.str(i, "site"));
    CHECK(s.lat_deg() == Approx(t.num(i, "lat_deg")).margin(1e-9));
    EarthOrientation eo{t.num(i, "dut1_s"), 0.0, 0.0};
    Eigen::Vector3d ref(t.num(i, "x_m"), t.num(i, "y_m"), t.num(i, "z_m"));
    Eigen::Vector3d exact = gcrs_from_itrs(e, eo) * s.r_itrs_m();
    Eigen::Vector3d cached = CelestialFrames::shared().gcrs_from_itrs(e, eo) * s.r_itrs_m();
    max_exact = std::max(max_exact, (exact - ref).norm());
    max_cached = std::max(max_cached, (cached - ref).norm());
  }
  WARN("site GCRS: max |dr| exact ERFA " << max_exact << " m, cached/interpolated " << max_cached << " m");
  CHECK(max_exact <= 1.0);
  CHECK(max_cached <= 1.0);
}

TEST_CASE("site list has the photometry observatories and rejects unknown names", "[site]") {
  auto sites = load_sites(GLINT_ASSETS_DIR);
  CHECK(sites.size() >= 5);
  for (const char* n : {"MRO", "Lowell", "USNO Flagstaff", "AMOS", "Zimmerwald", "magdalena ridge observatory", "Maui"})
    CHECK_NOTHROW(find_site(GLINT_ASSETS_DIR, n));
  try {
    find_site(GLINT_ASSETS_DIR, "Mauna Kea");
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(e.code() == glint::ErrorCode::unknown_site);
    CHECK(std::string(e.what()).find("Zimmerwald") != std::string::npos);
  }
}

TEST_CASE("explicit site coordinates are range checked", "[site]") {
  CHECK_THROWS_AS(Site::from_degrees("x", 91.0, 0, 0), InputError);
  CHECK_THROWS_AS(Site::from_degrees("x", 0, 360.5, 0), InputError);
  CHECK(Site::from_degrees("x", 0, 360.0, 0).lon_rad == 0.0);  // 360 is 0, as the schema says (docs/limits.md)
  CHECK_THROWS_AS(Site::from_degrees("x", 0, 0, 20000.0), InputError);
  CHECK_THROWS_AS(Site::from_degrees("x", std::nan(""), 0, 0), InputError);
  Site s = Site::from_degrees("x", 10.0, 350.0, 0.0);
  CHECK(s.lon_deg() == Approx(-10.0));
  // WGS-84 closed forms: equator radius a, pole b = a(1 − f).
  CHECK(Site::from_degrees("eq", 0, 0, 0).r_itrs_m().norm() == Approx(6378137.0).margin(1e-6));
  CHECK(Site::from_degrees("np", 90, 0, 0).r_itrs_m().z() == Approx(6356752.314245).margin(1e-5));
  Geodetic g = geodetic_from_itrs(Site::from_degrees("x", 33.9849, -107.1894, 3230).r_itrs_m());
  CHECK(g.alt_m == Approx(3230.0).margin(1e-6));
}

TEST_CASE("Kasten-Young airmass", "[site]") {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  // Kasten & Young (1989): zenith 1.0, z = 60° → 1.9927 (their table), horizon 37.92; at
  // z = 80° the formula gives 5.586 by hand (their rigorous table: 5.5998, the fit is 0.25 % off).
  CHECK(airmass_kasten_young(90 * deg) == Approx(1.0).margin(1e-3));
  CHECK(airmass_kasten_young(30 * deg) == Approx(1.9927).margin(2e-3));
  CHECK(airmass_kasten_young(10 * deg) == Approx(5.5861).margin(1e-3));
  CHECK(airmass_kasten_young(0.0) == Approx(37.92).margin(0.05));
  CHECK(std::isnan(airmass_kasten_young(-1 * deg)));
}
