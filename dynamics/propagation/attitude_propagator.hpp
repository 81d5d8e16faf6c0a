#pragma once
// Perturbed attitude propagation: Euler's equations with external torques and internal
// dissipation, plus quaternion kinematics (thesis 2.4, 2.9, 2.39-2.40; Sagnières 2-4, 26),
// integrated by Boost.Odeint's adaptive Dormand–Prince 5(4) (with its native continuous
// extension stored per step as dense output) or Runge–Kutta–Fehlberg 7(8) (steps land on the
// requested epochs; no dense output).
//
// State: q_BN (4), ω_B (3), then σ_B (3) of the Rahn–Barba slug (rate relative to B), then ω_d,B (3)
// of the Kane damper (its inertial rate in B components), each present only when configured.
//   I ω̇ = −ω × Iω + M + μσ + k_d(ω_d − ω)
//   σ̇ = −ω̇ − ω × σ − (μ/J) σ                     (thesis 2.40, derivative in B)
//   ω̇_d = −(k_d/J_d)(ω_d − ω) − ω × ω_d           (Sagnières 26; spherical damper, derivative in B)
//
// | integrator parameter | default | meaning                                           |
// | method               | dopri5  | dopri5 (dense output) or rkf78                     |
// | abs_tol, rel_tol     | 1e-10   | Odeint error-checker tolerances                    |
// | initial_step_s       | 1       | first trial step [s]                               |
// | max_step_s           | 0       | step cap [s]; 0 = none (cap to resolve eclipses)   |
#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/attitude/quaternion.hpp"
#include "dynamics/attitude/rigid_body.hpp"
#include "dynamics/environment/orbit_environment.hpp"
#include "dynamics/torques/torque_model.hpp"

namespace glint {

// Each settings struct carries the location its values came from (a JSON pointer set by the
// scenario layer's parser; a plain name by default), so errors name the field without this layer
// knowing the scenario's layout.
struct SlugDamper {
  double inertia_kgm2 = 0;     ///< J
  double damping_kgm2ps = 0;   ///< μ
  Eigen::Vector3d sigma0_B_radps = Eigen::Vector3d::Zero();  ///< initial slug rate relative to B
  std::string pointer = "slug";  ///< where the settings came from, for errors
};
struct KaneDamper {
  double inertia_kgm2 = 0;    ///< J_d (spherical damper)
  double damping_kgm2ps = 0;  ///< k_d
  std::optional<Eigen::Vector3d> omega0_B_radps;  ///< initial inertial damper rate in B; default ω0
  std::string pointer = "kane_damper";  ///< where the settings came from, for errors
};
struct DissipationConfig {
  std::optional<SlugDamper> slug;
  std::optional<KaneDamper> kane;
};
enum class IntegratorMethod { dopri5, rkf78 };
/// "dopri5", "rkf78": the names of IntegratorMethod in enumerator order (scenario and echo).
const std::vector<std::string>& integrator_method_names();
std::string_view to_string(IntegratorMethod method);

struct IntegratorConfig {
  IntegratorMethod method = IntegratorMethod::dopri5;
  double abs_tol = 1e-10, rel_tol = 1e-10;
  double initial_step_s = 1.0;
  double max_step_s = 0.0;
  std::string pointer = "integrator";  ///< where the settings came from, for errors
};
struct PropagationStats {
  long accepted_steps = 0, rejected_steps = 0, rhs_calls = 0;
};

struct PropagatorState {
  Eigen::Quaterniond q_BN{1, 0, 0, 0};
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_B = Eigen::Vector3d::Zero();     ///< slug (if any)
  Eigen::Vector3d omega_d_B = Eigen::Vector3d::Zero();   ///< Kane damper (if any)
};

/// Most dense-output steps one propagation may store (~0.7 GB at 352 B per step;
/// docs/limits.md). append() refuses more with ComputeError(ErrorCode::budget_exceeded).
inline constexpr std::size_t kMaxDenseSteps = 2'000'000;
/// Dense-output steps a dopri5 run over `span_s` at body rate |ω| needs, estimated from
/// measured runs (~15 steps per radian turned at rel_tol 1e-10, scaling as tol^(-1/5)), at
/// least span / max_step_s when a step cap is set. Used to refuse absurd runs before starting.
double estimate_dense_steps(const IntegratorConfig& integrator, double omega_radps, double span_s);

/// Stored Dormand–Prince dense output over [0, span]: thread-safe const evaluation.
class DenseAttitudeTrajectory {
 public:
  AttitudeState at(double t_s) const;  ///< t in [0, span]; clamps nothing: throws ComputeError outside
  double span_s() const { return t_.empty() ? 0.0 : t_.back() + h_.back(); }
  size_t steps() const { return t_.size(); }
  void append(double t0, double h, const double coeffs[7][6]);

 private:
  std::vector<double> t_, h_, c_;  // c_: 42 per step, component-major
};

class AttitudePropagator {
 public:
  AttitudePropagator(const RigidBody& body, std::vector<std::shared_ptr<const TorqueModel>> torques,
                     DissipationConfig dissipation, IntegratorConfig integrator,
                     std::shared_ptr<const OrbitEnvironment> env, const Epoch& start);

  /// Integrates from x0 at t = 0 to t_end, calling on_sample at each of `sample_times` (ascending,
  /// in [0, t_end]); fills `dense` when given (dopri5 only); progress(t) after each step.
  void run(const PropagatorState& x0, double t_end, const std::vector<double>& sample_times,
           const std::function<void(double, const PropagatorState&)>& on_sample,
           DenseAttitudeTrajectory* dense = nullptr, const std::function<void(double)>& progress = {});

  const PropagationStats& stats() const { return stats_; }
  /// Total angular momentum (body + slug/damper) in B [kg·m²/s] and total kinetic energy [J].
  Eigen::Vector3d total_angular_momentum_B(const PropagatorState& x) const;
  double total_kinetic_energy(const PropagatorState& x) const;
  /// Right-hand side (public for tests): dx/dt at t.
  void rhs(const std::vector<double>& x, std::vector<double>& dx, double t) const;
  size_t dimension() const { return dim_; }
  std::vector<double> pack(const PropagatorState& s) const;
  PropagatorState unpack(const std::vector<double>& x) const;

 private:
  RigidBody body_;
  std::vector<std::shared_ptr<const TorqueModel>> torques_;
  DissipationConfig diss_;
  IntegratorConfig cfg_;
  std::shared_ptr<const OrbitEnvironment> env_;
  Epoch start_;
  size_t dim_ = 7, slug_at_ = 0, kane_at_ = 0;
  mutable long calls_ = 0;
  PropagationStats stats_;
};

}  // namespace glint
