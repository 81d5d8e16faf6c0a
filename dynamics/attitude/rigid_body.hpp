#pragma once
// RigidBody: the inertia tensor of an object in its body frame B and its principal axes.
// Principal moments are sorted I_l <= I_i <= I_s. The thesis's torque-free formulas use the
// long-axis convention P = {b1, b2, b3} = {intermediate, maximum, minimum} (Benson §2.3);
// principal_from_body() gives that frame as a proper (right-handed) rotation.
#include <Eigen/Core>

#include <string>

namespace glint {

class RigidBody {
 public:
  /// Validates and decomposes a full (possibly non-diagonal) inertia tensor [kg·m²] in B.
  /// Throws InputError(ErrorCode::invalid_inertia, where, …) unless symmetric, positive definite and
  /// satisfying the triangle inequalities of a physical mass distribution.
  static RigidBody from_inertia(const Eigen::Matrix3d& inertia_B_kgm2, const std::string& where = "");

  const Eigen::Matrix3d& inertia() const { return inertia_; }          ///< [kg·m²] in B
  const Eigen::Matrix3d& inertia_inverse() const { return inertia_inv_; }
  double i_long() const { return i_l_; }          ///< [kg·m²] minimum principal moment I_l
  double i_intermediate() const { return i_i_; }  ///< [kg·m²] intermediate I_i
  double i_short() const { return i_s_; }         ///< [kg·m²] maximum I_s
  /// Rows b1 (I_i), b2 (I_s), b3 (I_l) in B components; det = +1. v_P = principal_from_body * v_B.
  /// b1 and b2 point so that their largest body component is positive; b3 = b1 × b2.
  const Eigen::Matrix3d& principal_from_body() const { return p_from_b_; }

  Eigen::Vector3d angular_momentum_B(const Eigen::Vector3d& omega_B) const { return inertia_ * omega_B; }
  double kinetic_energy(const Eigen::Vector3d& omega_B) const { return 0.5 * omega_B.dot(inertia_ * omega_B); }

 private:
  Eigen::Matrix3d inertia_, inertia_inv_, p_from_b_;
  double i_l_ = 0, i_i_ = 0, i_s_ = 0;
};

/// H²/2T [kg·m²] and 2T/H [rad/s] of a body rate (thesis 2.11-2.12).
struct SpinScalars {
  double h_kgm2ps = 0;   ///< |H|
  double t_j = 0;        ///< rotational kinetic energy
  double i_d_kgm2 = 0;   ///< dynamic moment of inertia H²/2T
  double omega_e_radps = 0;  ///< effective spin rate 2T/H
};
SpinScalars spin_scalars(const RigidBody& body, const Eigen::Vector3d& omega_B);

}  // namespace glint
