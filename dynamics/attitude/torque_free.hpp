#pragma once
// Analytic torque-free motion of a triaxial rigid body (Benson thesis §2.3, after Sugimoto et al.):
// ω(t) from Jacobi elliptic functions (2.16-2.19 LAM, 2.25-2.28 SAM), θ and ψ from 2.13-2.15,
// φ(t) from the incomplete elliptic integral of the third kind continued past K (2.22-2.24, 2.30),
// periods P_φ̄ and P_ψ (2.31-2.33), and the inverse problem period ratio → I_d (2.34-2.35).
//
// Conventions: the thesis frame P = {b1, b2, b3} = {intermediate, maximum, minimum} axes; H frame
// with ẑ along H and x̂ along ẑ_N × Ĥ (x̂_N when H ∥ ẑ_N); BH = R3(ψ) R1(θ) R3(φ).
// Π(τ, n) here is ∫_0^τ du / (1 + n sn²u) — the sign convention the derivation of 2.22 from
// φ̇ = H (I_i ω1² + I_s ω2²) / (I_i² ω1² + I_s² ω2²) gives (Boost's ellint_3 takes −n); the
// numerical test of P_φ̄ against a measured precession rate pins it.
// Uniform rotation (ω an eigenvector of I, to 1e-8 relative) is propagated exactly as constant
// body rate; states within 1e-9 (relative in I_d) of the separatrix are refused.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "dynamics/attitude/quaternion.hpp"
#include "dynamics/attitude/rigid_body.hpp"

namespace glint {

enum class TumbleMode { lam_plus, lam_minus, sam_plus, sam_minus, uniform, separatrix };
/// "LAM+", "LAM-", "SAM+", "SAM-", "uniform", "separatrix".
std::string to_string(TumbleMode mode);
inline bool is_lam(TumbleMode m) { return m == TumbleMode::lam_plus || m == TumbleMode::lam_minus; }
inline bool is_sam(TumbleMode m) { return m == TumbleMode::sam_plus || m == TumbleMode::sam_minus; }

/// Fundamental periods for principal moments I_l <= I_i <= I_s and I_d, ω_e (thesis 2.31-2.33).
/// For I_d = I_i (separatrix) both are +inf; for uniform rotation P_ψ is +inf and P_φ̄ = 2π/ω_e.
struct TumblingPeriods {
  double p_phi_s = 0;  ///< [s] mean precession period of b3 about H
  double p_psi_s = 0;  ///< [s] rotation period of b3 about itself (period of ω in B)
};
TumblingPeriods tumbling_periods(double i_l, double i_i, double i_s, double i_d, double omega_e, bool lam);
/// P_ψ / P_φ̄ (independent of ω_e; thesis 2.34-2.35).
double period_ratio(double i_l, double i_i, double i_s, double i_d, bool lam);
/// Inverse problem: I_d for a period ratio and mode family (LAM or SAM) by bisection.
/// Throws InputError(ErrorCode::inconsistent_elements, where, …) when no I_d of that family gives the ratio.
double id_from_period_ratio(double i_l, double i_i, double i_s, double ratio, bool lam, const std::string& where = "");

/// Rows x̂, ŷ, ẑ of the angular-momentum frame H in N: ẑ = Ĥ, x̂ along ẑ_N × Ĥ (thesis §2.3).
Eigen::Matrix3d h_frame_from_inertial(const Eigen::Vector3d& h_N);

class TorqueFreeSolution {
 public:
  /// Initial state at t = 0. Throws InputError for ω0 = 0 or a separatrix state (`where` names the field).
  TorqueFreeSolution(const RigidBody& body, const Eigen::Quaterniond& q0_BN, const Eigen::Vector3d& omega0_B,
                     const std::string& where = "");

  /// State at t seconds after the initial epoch (any t, also negative). Thread-safe.
  /// sn, cn, dn and Π(am(u)) over one period 2K come from a table of Boost.Math values built at
  /// construction (256 intervals per unit of K), interpolated by cubic Hermite with their exact
  /// derivatives (error ≲ 1e-11; test_torque_free checks it against at_direct()).
  AttitudeState at(double t_s) const;
  /// The same with Boost.Math called at every evaluation (reference path, ~5x slower).
  AttitudeState at_direct(double t_s) const;

  TumbleMode mode() const { return mode_; }
  double i_d() const { return i_d_; }
  double omega_e() const { return omega_e_; }
  double h() const { return h_; }
  double kinetic_energy() const { return t_; }
  const Eigen::Vector3d& h_inertial() const { return h_N_; }  ///< [kg·m²/s] H in N (constant)
  TumblingPeriods periods() const { return periods_; }

 private:
  TumbleMode mode_ = TumbleMode::uniform;
  double i1_ = 0, i2_ = 0, i3_ = 0;  // I_i, I_s, I_l (thesis b1, b2, b3)
  double i_d_ = 0, omega_e_ = 0, h_ = 0, t_ = 0;
  double a1_ = 0, a2_ = 0, a3_ = 0;  // ω amplitudes [rad/s], sign applied
  double k_ = 0, n_ = 0, rate_ = 0, kk_ = 0, pi_k_ = 0, c_phi_ = 0, tau0_ = 0, pibar0_ = 0;
  Eigen::Quaterniond q_HN_, q_BP_, q0_BN_;
  Eigen::Vector3d omega0_B_, h_N_;
  Eigen::Matrix3d R_BP_;
  TumblingPeriods periods_;
  double pibar(double tau, double sn_u, double cn_u, double u, long j) const;
  AttitudeState assemble(double t_s, long j, double sn_u, double cn_u, double dn, double pibar) const;
  double jacobi(double u, double& cn, double& dn) const;
  int n_table_ = 0;             // intervals over [0, 2K]
  double kp2_ = 1;              // k'² = 1 − k²
  std::vector<double> table_;   // per node: sn, cn, dn, P, and their u-derivatives
};

}  // namespace glint
