#include "dynamics/environment/kepler_environment.hpp"
#include "dynamics/geometry/shadow.hpp"
#include "dynamics/orbit/tle.hpp"

#include <erfa.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>

#include "dynamics/core/error.hpp"

namespace glint {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Eigen::Matrix3d c2i_at(const Epoch& t) {
  const auto tt = t.tt_jd();
  double m[3][3];
  eraC2i06a(tt.first, tt.second, m);
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

Eigen::Vector3d sun_at(const Epoch& t) {
  const auto tt = t.tt_jd();  // TDB ≈ TT here (≤ 1.7 ms)
  double pvh[2][3], pvb[2][3];
  eraEpv00(tt.first, tt.second, pvh, pvb);
  return -Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]) * kAstronomicalUnit_m;
}

Eigen::Matrix3d r3(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

}  // namespace

KeplerElements kepler_from_tle(const std::string& l1, const std::string& l2, const std::string& where) {
  Tle tle;
  try {
    tle = parse_tle({l1, l2});  // the strict parser: columns, checksums, implied decimals
  } catch (const InputError& e) {
    throw InputError(e.code(), where.empty() ? e.where() : where + " (" + e.where() + ")", e.message());
  }
  KeplerElements el;
  const double deg = M_PI / 180.0;
  el.epoch = tle.epoch;
  el.i_rad = tle.inclination_deg * deg;
  el.raan_rad = tle.raan_deg * deg;
  el.e = tle.eccentricity;
  el.argp_rad = tle.arg_perigee_deg * deg;
  el.mean_anomaly_rad = tle.mean_anomaly_deg * deg;
  if (!(tle.mean_motion_rev_day > 0)) throw InputError(ErrorCode::invalid_tle, where, "mean motion must be positive");
  const double n = tle.mean_motion_rev_day * kTwoPi / 86400.0;
  el.a_m = std::cbrt(kMuEarth_m3ps2 / (n * n));
  return el;
}

KeplerEnvironment::KeplerEnvironment(KeplerElements el, const Epoch& start, double span_s)
    : el_(el), n_radps_(std::sqrt(kMuEarth_m3ps2 / (el.a_m * el.a_m * el.a_m))), t0_(start) {
  if (!(el.a_m > 0) || !(el.e >= 0 && el.e < 1)) throw InputError(ErrorCode::invalid_value, "", "Kepler elements need a > 0, 0 <= e < 1");
  pqw_to_gcrs_ = (Eigen::AngleAxisd(el.raan_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(el.i_rad, Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(el.argp_rad, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  const int n = static_cast<int>(std::ceil(std::max(0.0, span_s) / step_s_)) + 2;
  for (int k = 0; k < n; ++k) {
    const Epoch t = start + k * step_s_;
    c2i_.push_back(c2i_at(t));
    sun_.push_back(sun_at(t));
  }
}

void KeplerEnvironment::state(const Epoch& t, Eigen::Vector3d& r, Eigen::Vector3d& v) const {
  const double M = el_.mean_anomaly_rad + n_radps_ * (t - el_.epoch);
  double E = M;
  for (int it = 0; it < 30; ++it) {
    const double d = (E - el_.e * std::sin(E) - M) / (1 - el_.e * std::cos(E));
    E -= d;
    if (std::abs(d) < 1e-15) break;
  }
  const double c = std::cos(E), s = std::sin(E), b = std::sqrt(1 - el_.e * el_.e);
  const double rr = el_.a_m * (1 - el_.e * c);
  const Eigen::Vector3d r_pqw(el_.a_m * (c - el_.e), el_.a_m * b * s, 0);
  const double f = std::sqrt(kMuEarth_m3ps2 * el_.a_m) / rr;
  const Eigen::Vector3d v_pqw(-f * s, f * b * c, 0);
  r = pqw_to_gcrs_ * r_pqw;
  v = pqw_to_gcrs_ * v_pqw;
}

EnvironmentSample KeplerEnvironment::at(const Epoch& t) const {
  EnvironmentSample s;
  state(t, s.r_sat_gcrs_m, s.v_sat_gcrs_mps);
  const double x = (t - t0_) / step_s_;
  const long k = static_cast<long>(std::floor(x));
  Eigen::Matrix3d c2i;
  if (k >= 0 && k + 1 < static_cast<long>(c2i_.size())) {
    const double f = x - k;
    c2i = (1 - f) * c2i_[k] + f * c2i_[k + 1];
    s.r_sun_gcrs_m = (1 - f) * sun_[k] + f * sun_[k + 1];
  } else {
    c2i = c2i_at(t);
    s.r_sun_gcrs_m = sun_at(t);
  }
  const auto utc = t.utc_jd();  // UT1 = UTC
  const double era = eraEra00(utc.first, utc.second);
  s.itrs_from_gcrs = r3(era) * c2i;
  s.sunlit_fraction = sunlit_fraction(s.r_sat_gcrs_m, s.r_sun_gcrs_m);
  return s;
}

}  // namespace glint
