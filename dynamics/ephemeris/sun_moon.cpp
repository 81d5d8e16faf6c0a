#include "dynamics/ephemeris/sun_moon.hpp"

#include <erfa.h>

#include "dynamics/core/constants.hpp"
#include "dynamics/time/time_scales.hpp"

namespace glint {
namespace {
constexpr double kAuPerDayToMps = kAstronomicalUnit_m / 86400.0;
}

BarycentricSunEarth barycentric_sun_earth(const Epoch& t) {
  auto [d1, d2] = to_jd(t, TimeScale::tdb);
  double pvh[2][3], pvb[2][3];
  eraEpv00(d1, d2, pvh, pvb);  // status 1 only warns outside 1900–2100
  BarycentricSunEarth out;
  for (int i = 0; i < 3; ++i) {
    out.earth_m[i] = pvb[0][i] * kAstronomicalUnit_m;
    out.earth_mps[i] = pvb[1][i] * kAuPerDayToMps;
    out.sun_m[i] = (pvb[0][i] - pvh[0][i]) * kAstronomicalUnit_m;
    out.sun_mps[i] = (pvb[1][i] - pvh[1][i]) * kAuPerDayToMps;
  }
  return out;
}

Eigen::Vector3d sun_position_gcrs_m(const Epoch& t) {
  auto [d1, d2] = to_jd(t, TimeScale::tdb);
  double pvh[2][3], pvb[2][3];
  eraEpv00(d1, d2, pvh, pvb);
  return Eigen::Vector3d(-pvh[0][0], -pvh[0][1], -pvh[0][2]) * kAstronomicalUnit_m;
}

Eigen::Vector3d moon_position_gcrs_m(const Epoch& t) {
  auto [t1, t2] = t.tt_jd();
  double pv[2][3];
  eraMoon98(t1, t2, pv);
  return Eigen::Vector3d(pv[0][0], pv[0][1], pv[0][2]) * kAstronomicalUnit_m;
}

}  // namespace glint
