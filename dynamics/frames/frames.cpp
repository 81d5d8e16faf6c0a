#include "dynamics/frames/frames.hpp"
#include "dynamics/core/constants.hpp"
#include "dynamics/util/node_cache.hpp"

#include <erfa.h>
#include <erfam.h>

#include <array>
#include <climits>
#include <cstdint>
#include <cmath>
#include <mutex>
#include <unordered_map>

namespace glint {
namespace {

Eigen::Matrix3d from_erfa(const double r[3][3]) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}

// R3(angle) as a frame rotation (ERFA eraRz convention).
Eigen::Matrix3d rot_z(double a) {
  double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, s, 0, -s, c, 0, 0, 0, 1;
  return m;
}

struct Ut1Tt {
  double ut1, ut2, tt1, tt2;
};
Ut1Tt dates(const Epoch& t, const EarthOrientation& eo) {
  auto [tt1, tt2] = t.tt_jd();
  auto [u1, u2] = ut1_jd_fast(t, eo.ut1_minus_utc_s);
  return {u1, u2, tt1, tt2};
}

Eigen::Matrix3d polar_motion(const Ut1Tt& d, const EarthOrientation& eo) {
  // Always through eraPom00: the TIO locator s' (~5e-11 rad) is part of it even at zero motion.
  double rpom[3][3];
  eraPom00(eo.xp_rad, eo.yp_rad, eraSp00(d.tt1, d.tt2), rpom);
  return from_erfa(rpom);
}
}  // namespace

Eigen::Matrix3d itrs_from_gcrs(const Epoch& t, const EarthOrientation& eo) {
  Ut1Tt d = dates(t, eo);
  double rc2t[3][3];
  eraC2t06a(d.tt1, d.tt2, d.ut1, d.ut2, eo.xp_rad, eo.yp_rad, rc2t);
  return from_erfa(rc2t);
}

Eigen::Matrix3d gcrs_from_itrs(const Epoch& t, const EarthOrientation& eo) { return itrs_from_gcrs(t, eo).transpose(); }

Eigen::Matrix3d gcrs_from_teme(const Epoch& t, const EarthOrientation& eo) {
  Ut1Tt d = dates(t, eo);
  Eigen::Matrix3d itrs_from_pef = polar_motion(d, eo);
  Eigen::Matrix3d pef_from_teme = rot_z(eraGmst82(d.ut1, d.ut2));
  return gcrs_from_itrs(t, eo) * itrs_from_pef * pef_from_teme;
}

Eigen::Vector3d gcrs_velocity_from_itrs(const Eigen::Matrix3d& m, const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
  Eigen::Vector3d w(0, 0, kEarthRotationRate_radps);
  return m * (v + w.cross(r));
}

Eigen::Vector3d itrs_from_geodetic_m(const Geodetic& g) {
  double xyz[3];
  eraGd2gc(ERFA_WGS84, g.lon_rad, g.lat_rad, g.alt_m, xyz);
  return {xyz[0], xyz[1], xyz[2]};
}

Geodetic geodetic_from_itrs(const Eigen::Vector3d& r) {
  double xyz[3] = {r.x(), r.y(), r.z()};
  Geodetic g;
  eraGc2gd(ERFA_WGS84, xyz, &g.lon_rad, &g.lat_rad, &g.alt_m);
  return g;
}

Eigen::Matrix3d enu_from_itrs(double lat, double lon) {
  double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d m;
  m << -so, co, 0,             // east
      -sl * co, -sl * so, cl,  // north
      cl * co, cl * so, sl;    // up
  return m;
}

AzElRange az_el_range(const Eigen::Vector3d& d, double lat, double lon) {
  Eigen::Vector3d enu = enu_from_itrs(lat, lon) * d;
  AzElRange out;
  out.range_m = enu.norm();
  out.el_rad = std::asin(enu.z() / out.range_m);
  out.az_rad = std::atan2(enu.x(), enu.y());
  if (out.az_rad < 0) out.az_rad += 2.0 * kPi;
  return out;
}

// ---------------------------------------------------------------- cached frames
namespace {
constexpr double kNodeSpacing_s = 3600.0;

struct Xys {
  double x, y, s;
};

// Precession-nutation X, Y, s at hourly TT nodes.
Xys xys_at_node(std::int64_t k) {
  static NodeCache<Xys> cache;
  return cache.at(k, [](std::int64_t node) {
    Epoch t = Epoch::from_tt_seconds(node * static_cast<std::int64_t>(kNodeSpacing_s));
    auto [tt1, tt2] = t.tt_jd();
    Xys v;
    eraXys06a(tt1, tt2, &v.x, &v.y, &v.s);
    return v;
  });
}

Xys xys_interpolated(const Epoch& t) {
  double u = static_cast<double>(t.tt_whole_seconds()) / kNodeSpacing_s;
  std::int64_t k = static_cast<std::int64_t>(std::floor(u));
  double w = (static_cast<double>(t.tt_whole_seconds() - k * static_cast<std::int64_t>(kNodeSpacing_s)) + t.tt_fraction()) /
             kNodeSpacing_s;
  // Per-thread memo of the last interval: consecutive epochs mostly share it, and this keeps
  // the shared cache's lock out of the hot path.
  thread_local std::int64_t memo_k = INT64_MIN;
  thread_local Xys memo_a{}, memo_b{};
  if (k != memo_k) {
    memo_a = xys_at_node(k);
    memo_b = xys_at_node(k + 1);
    memo_k = k;
  }
  const Xys& a = memo_a;
  const Xys& b = memo_b;
  return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.s + w * (b.s - a.s)};
}
}  // namespace

const CelestialFrames& CelestialFrames::shared() {
  static const CelestialFrames f;
  return f;
}

Eigen::Matrix3d CelestialFrames::cirs_from_gcrs(const Epoch& t) const {
  Xys v = xys_interpolated(t);
  double rc2i[3][3];
  eraC2ixys(v.x, v.y, v.s, rc2i);
  return from_erfa(rc2i);
}

Eigen::Matrix3d CelestialFrames::gcrs_from_itrs(const Epoch& t, const EarthOrientation& eo) const {
  Ut1Tt d = dates(t, eo);
  Eigen::Matrix3d tirs_from_gcrs = rot_z(eraEra00(d.ut1, d.ut2)) * cirs_from_gcrs(t);
  return (polar_motion(d, eo) * tirs_from_gcrs).transpose();
}

Eigen::Matrix3d CelestialFrames::gcrs_from_teme(const Epoch& t, const EarthOrientation& eo) const {
  Ut1Tt d = dates(t, eo);
  // Polar motion cancels: GCRS ← CIRS ← TIRS(ERA) ← PEF(GMST82) ← TEME.
  return cirs_from_gcrs(t).transpose() * rot_z(eraGmst82(d.ut1, d.ut2) - eraEra00(d.ut1, d.ut2));
}

}  // namespace glint
