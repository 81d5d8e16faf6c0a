// The two-body Kepler environment used by attitude torques until the SGP4 environment plugs in:
// its tabulated Sun and ITRS rotation against direct ERFA calls, and two-body invariants.
#include <catch2/catch.hpp>

#include <erfa.h>

#include "dynamics/attitude/quaternion.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/environment/kepler_environment.hpp"

using namespace glint;

TEST_CASE("Kepler environment: Sun and itrs_from_gcrs match ERFA, orbit keeps its energy", "[attitude]") {
  const KeplerElements el = kepler_from_tle("1 27386U 02009A   13127.45641789  .00000089  00000-0  44087-4 0  3555",
                                            "2 27386  98.4303 196.5510 0001204  87.6383 272.4946 14.37606880585289");
  CHECK(el.a_m == Approx(7.1436e6).epsilon(1e-3));  // 14.376 rev/day
  CHECK(format_iso8601_utc(el.epoch, 3) == "2013-05-07T10:57:14.506Z");  // day 127.45641789
  const KeplerEnvironment env(el, el.epoch, 3 * 86400.0);
  for (double t : {0.0, 1234.5, 100000.0, 250000.0}) {
    const Epoch ep = el.epoch + t;
    const EnvironmentSample s = env.at(ep);
    const auto tt = ep.tt_jd();
    const auto utc = ep.utc_jd();
    double rc2t[3][3];
    eraC2t06a(tt.first, tt.second, utc.first, utc.second, 0.0, 0.0, rc2t);
    Eigen::Matrix3d ref;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ref(i, j) = rc2t[i][j];
    // Hourly linear interpolation of C2I: ≤ 1e-9 rad (the C2I matrix turns ~1e-8 rad per hour).
    CHECK((s.itrs_from_gcrs - ref).norm() < 1e-9);
    double pvh[2][3], pvb[2][3];
    eraEpv00(tt.first, tt.second, pvh, pvb);
    const Eigen::Vector3d sun = -Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]) * kAstronomicalUnit_m;
    CHECK((s.r_sun_gcrs_m.normalized() - sun.normalized()).norm() < 1e-7);  // chord error of 1 h steps
    const double energy = 0.5 * s.v_sat_gcrs_mps.squaredNorm() - kEarthGM_m3ps2 / s.r_sat_gcrs_m.norm();
    CHECK(energy == Approx(-kEarthGM_m3ps2 / (2 * el.a_m)).epsilon(1e-12));
    CHECK(s.sunlit_fraction >= 0.0);
    CHECK(s.sunlit_fraction <= 1.0);
  }
  CHECK_THROWS_AS(kepler_from_tle("1 bad", "2 bad"), InputError);
}
