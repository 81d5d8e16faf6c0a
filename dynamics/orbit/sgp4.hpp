#pragma once
// SGP4/SDP4 (Vallado, Crawford, Hujsak & Kelso 2006, "Revisiting Spacetrack Report #3",
// AIAA 2006-6753; the 2020 revision of their C++ code), written here from the published
// algorithm: near-Earth SGP4 with drag, deep-space SDP4 with lunar-solar periodics and the
// 12 h / 24 h resonance integrator. Output is TEME in km and km/s, as the theory defines it;
// the metre/second interface is OrbitPropagator (orbit_propagator.hpp).
//
// Parameters
//   gravity   wgs72 (default, the constants of the element sets) | wgs72old | wgs84
//   mode      improved 'i' (default) | afspc 'a' (the operational AFSPC quirks: GMST from
//             the 1970 formula, node wrap in the Lyddane branch)
//
// The propagator is immutable after construction and propagate() is const: the deep-space
// resonance integrator restarts at each call from the nearest of its 720-min nodes (stored at
// construction for ±60 days), which gives the same numbers as Vallado's stateful version and
// lets threads share one object.
#include <array>
#include <string>
#include <vector>

#include "dynamics/core/error.hpp"

namespace glint {

enum class Sgp4Gravity { wgs72old, wgs72, wgs84 };
enum class Sgp4Mode { improved, afspc };

/// Mean elements in SGP4's units (what a TLE gives after unit conversion).
struct Sgp4Elements {
  double epoch_days_1950 = 0.0;  ///< [day] UTC since 1949-12-31T00:00 (JD 2433281.5)
  double bstar = 0.0;            ///< [1/earth radii] drag term
  double ndot = 0.0;             ///< [rad/min²] first derivative of mean motion / 2 (unused by SGP4)
  double nddot = 0.0;            ///< [rad/min³] second derivative / 6 (unused by SGP4)
  double ecco = 0.0;             ///< eccentricity
  double argpo_rad = 0.0;        ///< argument of perigee
  double inclo_rad = 0.0;        ///< inclination
  double mo_rad = 0.0;           ///< mean anomaly
  double no_kozai_rad_min = 0.0; ///< [rad/min] Kozai mean motion
  double nodeo_rad = 0.0;        ///< right ascension of the ascending node
};

/// SGP4's error codes. 5 (epoch elements sub-orbital) is kept for the numbering; like the
/// 2020 reference code we never raise it, decay is caught by 6 during propagation.
enum class Sgp4Status : int {
  ok = 0,
  mean_eccentricity = 1,      ///< mean e outside [0, 1) (or < −0.001)
  mean_motion = 2,            ///< mean motion ≤ 0
  perturbed_eccentricity = 3, ///< perturbed e outside [0, 1]
  semi_latus_rectum = 4,      ///< p < 0
  suborbital_epoch = 5,
  decayed = 6,                ///< radius < 1 Earth radius
  time_out_of_range = 7,      ///< Glint's guard, not a reference code: tsince not finite or |tsince| > 1e8 min
};

const char* sgp4_status_name(Sgp4Status s);

/// The public error code of a failed status ("sgp4_decayed"); ok is not an error.
ErrorCode sgp4_error_code(Sgp4Status s);

/// Thrown by Sgp4::propagate_or_throw: a valid element set that SGP4 cannot propagate to t.
class Sgp4Error : public ComputeError {
 public:
  Sgp4Error(Sgp4Status status, double tsince_min, const std::string& message)
      : ComputeError(sgp4_error_code(status), message), status_(status), tsince_min_(tsince_min) {}
  Sgp4Status status() const { return status_; }
  int code_number() const { return static_cast<int>(status_); }
  double tsince_min() const { return tsince_min_; }

 private:
  Sgp4Status status_;
  double tsince_min_;
};

struct TemeStateKm {
  std::array<double, 3> r_km{};    ///< [km] TEME
  std::array<double, 3> v_kmps{};  ///< [km/s] TEME
};

class Sgp4 {
 public:
  explicit Sgp4(const Sgp4Elements& el, Sgp4Gravity gravity = Sgp4Gravity::wgs72, Sgp4Mode mode = Sgp4Mode::improved);

  /// State at tsince [min] from epoch. Returns the status; `out` is filled when ok, and also
  /// for `decayed` (the reference code computes the state before flagging the decay).
  Sgp4Status propagate(double tsince_min, TemeStateKm& out) const noexcept;
  /// As propagate(), throwing Sgp4Error on any status other than ok.
  TemeStateKm propagate_or_throw(double tsince_min) const;

  bool deep_space() const { return method_deep_; }
  double gsto_rad() const { return gsto_; }
  double period_min() const;
  const Sgp4Elements& elements() const { return el_; }
  double earth_radius_km() const { return radiusearthkm_; }
  double mu_km3s2() const { return mu_; }

 private:
  void init();
  void dpper(char init, double t, double& ep, double& inclp, double& nodep, double& argpp, double& mp) const;
  void resonance_rates(double xli, double xni, double atime, double& xndt, double& xldot, double& xnddt) const;
  void dspace(double t, double tc, double& em, double& argpm, double& inclm, double& mm, double& nodem, double& nm) const;

  Sgp4Elements el_;
  Sgp4Mode mode_;
  // gravity constants
  double tumin_ = 0, mu_ = 0, radiusearthkm_ = 0, xke_ = 0, j2_ = 0, j3_ = 0, j4_ = 0, j3oj2_ = 0;
  // elements as modified by initialisation (deep-space periodics at epoch)
  double ecco_ = 0, inclo_ = 0, nodeo_ = 0, argpo_ = 0, mo_ = 0, no_unkozai_ = 0, bstar_ = 0;
  bool method_deep_ = false;
  int isimp_ = 0;
  double aycof_ = 0, con41_ = 0, cc1_ = 0, cc4_ = 0, cc5_ = 0, d2_ = 0, d3_ = 0, d4_ = 0, delmo_ = 0, eta_ = 0,
         argpdot_ = 0, omgcof_ = 0, sinmao_ = 0, t2cof_ = 0, t3cof_ = 0, t4cof_ = 0, t5cof_ = 0, x1mth2_ = 0,
         x7thm1_ = 0, mdot_ = 0, nodedot_ = 0, xlcof_ = 0, xmcof_ = 0, nodecf_ = 0;
  // deep space
  int irez_ = 0;
  double d2201_ = 0, d2211_ = 0, d3210_ = 0, d3222_ = 0, d4410_ = 0, d4422_ = 0, d5220_ = 0, d5232_ = 0, d5421_ = 0,
         d5433_ = 0, dedt_ = 0, del1_ = 0, del2_ = 0, del3_ = 0, didt_ = 0, dmdt_ = 0, dnodt_ = 0, domdt_ = 0, e3_ = 0,
         ee2_ = 0, peo_ = 0, pgho_ = 0, pho_ = 0, pinco_ = 0, plo_ = 0, se2_ = 0, se3_ = 0, sgh2_ = 0, sgh3_ = 0,
         sgh4_ = 0, sh2_ = 0, sh3_ = 0, si2_ = 0, si3_ = 0, sl2_ = 0, sl3_ = 0, sl4_ = 0, gsto_ = 0, xfact_ = 0,
         xgh2_ = 0, xgh3_ = 0, xgh4_ = 0, xh2_ = 0, xh3_ = 0, xi2_ = 0, xi3_ = 0, xl2_ = 0, xl3_ = 0, xl4_ = 0,
         xlamo_ = 0, zmol_ = 0, zmos_ = 0;
  // resonance integrator states (xli, xni) at ±k·720 min, k = 0…120
  std::vector<std::array<double, 2>> res_fwd_, res_bwd_;
};

/// Greenwich mean sidereal time, IAU 1982 (Vallado's gstime), from a UT1 Julian date [rad].
double gstime_1982_rad(double jd_ut1);

}  // namespace glint
