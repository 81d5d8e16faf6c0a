#include "dynamics/attitude/tumbling_elements.hpp"

#include <erfa.h>

#include <cmath>
#include <limits>

#include "dynamics/core/constants.hpp"

namespace glint {

TumbleMode classify_spin(const RigidBody& body, const Eigen::Vector3d& w) {
  const Eigen::Vector3d h = body.inertia() * w;
  if (w.norm() == 0.0 || h.cross(w).norm() <= 1e-8 * h.norm() * w.norm()) return TumbleMode::uniform;
  const SpinScalars s = spin_scalars(body, w);
  const double ii = body.i_intermediate();
  if (std::abs(s.i_d_kgm2 - ii) <= 1e-9 * ii) return TumbleMode::separatrix;
  const Eigen::Vector3d wp = body.principal_from_body() * w;
  if (s.i_d_kgm2 < ii) return wp[2] >= 0 ? TumbleMode::lam_plus : TumbleMode::lam_minus;
  return wp[1] >= 0 ? TumbleMode::sam_plus : TumbleMode::sam_minus;
}

Eigen::Matrix3d sun_tracking_from_gcrs(const Epoch& t, const Eigen::Vector3d& sun_dir) {
  const auto tt = t.tt_jd();
  double rm[3][3];
  eraEcm06(tt.first, tt.second, rm);  // ecliptic-of-date from GCRS: row 3 is the ecliptic pole
  const Eigen::Vector3d pole(rm[2][0], rm[2][1], rm[2][2]);
  const Eigen::Vector3d Z = sun_dir.normalized();
  const Eigen::Vector3d X = (pole - pole.dot(Z) * Z).normalized();
  Eigen::Matrix3d O;
  O.row(0) = X.transpose();
  O.row(1) = Z.cross(X).transpose();
  O.row(2) = Z.transpose();
  return O;
}

TumblingElements tumbling_elements(const RigidBody& body, const AttitudeState& s, const Epoch& t, const Eigen::Vector3d& sun_dir) {
  TumblingElements e;
  const Eigen::Vector3d& w = s.omega_B_radps;
  const SpinScalars sc = spin_scalars(body, w);
  e.h_gcrs_kgm2ps = body_from_inertial(s.q_BN).transpose() * (body.inertia() * w);
  e.kinetic_energy_j = sc.t_j;
  e.i_d_kgm2 = sc.i_d_kgm2;
  e.omega_e_radps = sc.omega_e_radps;
  e.mode = classify_spin(body, w);
  if (sc.h_kgm2ps > 0) {
    const Eigen::Vector3d h_O = sun_tracking_from_gcrs(t, sun_dir) * e.h_gcrs_kgm2ps.normalized();
    e.beta_rad = std::acos(std::max(-1.0, std::min(1.0, h_O.z())));
    e.alpha_rad = std::atan2(h_O.y(), h_O.x());
    if (e.alpha_rad < 0) e.alpha_rad += 2 * kPi;
  }
  const double inf = std::numeric_limits<double>::infinity();
  if (e.mode == TumbleMode::separatrix || sc.h_kgm2ps == 0) {
    e.p_phi_s = e.p_psi_s = inf;
  } else {
    const bool lam = sc.i_d_kgm2 < body.i_intermediate();
    const TumblingPeriods p =
        tumbling_periods(body.i_long(), body.i_intermediate(), body.i_short(), sc.i_d_kgm2, sc.omega_e_radps, lam);
    e.p_phi_s = p.p_phi_s;
    e.p_psi_s = p.p_psi_s;
    if (e.mode == TumbleMode::uniform && !std::isfinite(e.p_phi_s)) e.p_phi_s = 2 * kPi / w.norm();
  }
  return e;
}

}  // namespace glint
