#pragma once
// Two-body orbit environment for attitude work until the SGP4-based geometry environment is
// plugged in: Keplerian motion in GCRS, the Sun from ERFA eraEpv00 (geocentric, light time
// ignored), itrs_from_gcrs = R3(ERA) · C2I with ERFA's IAU 2006/2000A C2I matrix, UT1 = UTC and
// zero polar motion, and the conical Earth shadow. The C2I matrix and the Sun are tabulated
// hourly over the requested span and interpolated linearly (errors ≲ 1e-8 rad; they change by
// ~1e-8 rad and 2.9e-4 rad per hour); outside the span they are computed directly.
#include <string>
#include <vector>

#include "dynamics/environment/orbit_environment.hpp"

namespace glint {

struct KeplerElements {
  double a_m = 0, e = 0, i_rad = 0, raan_rad = 0, argp_rad = 0, mean_anomaly_rad = 0;
  Epoch epoch;
};

/// Kepler elements from a TLE's mean elements (a from the mean motion, μ = 3.986004418e14),
/// treating TEME as GCRS: an approximation of the SGP4 orbit good to a few km for attitude
/// torques. Throws InputError(ErrorCode::invalid_tle, where, …) for malformed lines.
KeplerElements kepler_from_tle(const std::string& line1, const std::string& line2, const std::string& where = "");

class KeplerEnvironment : public OrbitEnvironment {
 public:
  KeplerEnvironment(KeplerElements el, const Epoch& table_start, double table_span_s);
  EnvironmentSample at(const Epoch& t) const override;
  void state(const Epoch& t, Eigen::Vector3d& r_m, Eigen::Vector3d& v_mps) const;

 private:
  KeplerElements el_;
  double n_radps_;
  Eigen::Matrix3d pqw_to_gcrs_;
  Epoch t0_;
  double step_s_ = 3600.0;
  std::vector<Eigen::Matrix3d> c2i_;
  std::vector<Eigen::Vector3d> sun_;
};

inline constexpr double kMuEarth_m3ps2 = 3.986004418e14;

}  // namespace glint
