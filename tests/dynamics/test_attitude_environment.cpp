// The orbit environment the attitude torques see (PropagatedEnvironment: the geometry layer's
// cached Sun and Earth orientation over an orbit propagator): its Sun and ITRS rotation against
// direct ERFA calls, and the two-body energy of a Kepler orbit through it.
#include <catch2/catch.hpp>

#include <erfa.h>

#include "dynamics/attitude/quaternion.hpp"
#include "dynamics/core/constants.hpp"
#include "tests/dynamics/two_body_environment.hpp"

using namespace glint;

TEST_CASE("orbit environment: Sun and itrs_from_gcrs match ERFA, a two-body orbit keeps its energy", "[attitude]") {
  const Epoch t0 = parse_iso8601_utc("2013-05-07T10:57:14.506Z");
  const double a_m = 7.1436e6;  // Envisat-like: 14.376 rev/day, sun-synchronous
  const auto env = test::circular_orbit_environment(t0, a_m, 98.4303 * kPi / 180.0);
  for (double t : {0.0, 1234.5, 100000.0, 250000.0}) {
    const Epoch ep = t0 + t;
    const EnvironmentSample s = env->at(ep);
    const auto tt = ep.tt_jd();
    const auto utc = ep.utc_jd();
    double rc2t[3][3];
    eraC2t06a(tt.first, tt.second, utc.first, utc.second, 0.0, 0.0, rc2t);
    Eigen::Matrix3d ref;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ref(i, j) = rc2t[i][j];
    // Hourly-node interpolation of the Earth orientation (documented: < 3.4e-11 rad).
    CHECK((s.itrs_from_gcrs - ref).norm() < 1e-9);
    double pvh[2][3], pvb[2][3];
    eraEpv00(tt.first, tt.second, pvh, pvb);
    const Eigen::Vector3d sun = -Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]) * kAstronomicalUnit_m;
    CHECK((s.r_sun_gcrs_m.normalized() - sun.normalized()).norm() < 1e-7);
    const double energy = 0.5 * s.v_sat_gcrs_mps.squaredNorm() - kEarthGM_m3ps2 / s.r_sat_gcrs_m.norm();
    CHECK(energy == Approx(-kEarthGM_m3ps2 / (2 * a_m)).epsilon(1e-12));
    CHECK(s.r_sat_gcrs_m.norm() == Approx(a_m).epsilon(1e-12));
    CHECK(s.sunlit_fraction >= 0.0);
    CHECK(s.sunlit_fraction <= 1.0);
  }
}
