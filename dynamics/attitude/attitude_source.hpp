#pragma once
// AttitudeSource: q_BN(t) and ω_B(t) at any epoch, one interface for every attitude driver
// (analytic torque-free, perturbed numerical, tabulated, pointing laws). Const evaluation is
// thread-safe: the light-curve pipeline evaluates epochs in parallel.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/attitude/quaternion.hpp"
#include "dynamics/attitude/torque_free.hpp"
#include "dynamics/environment/orbit_environment.hpp"
#include "dynamics/propagation/attitude_propagator.hpp"
#include "dynamics/time/epoch.hpp"

namespace glint {

class AttitudeSource {
 public:
  virtual ~AttitudeSource() = default;
  virtual AttitudeState at(const Epoch& t) const = 0;
};

class TorqueFreeSource : public AttitudeSource {
 public:
  TorqueFreeSource(TorqueFreeSolution solution, const Epoch& t0) : sol_(std::move(solution)), t0_(t0) {}
  AttitudeState at(const Epoch& t) const override { return sol_.at(t - t0_); }
  const TorqueFreeSolution& solution() const { return sol_; }

 private:
  TorqueFreeSolution sol_;
  Epoch t0_;
};

/// Propagates once over [start, start + span] at construction and serves the dense output.
class PerturbedSource : public AttitudeSource {
 public:
  PerturbedSource(AttitudePropagator& propagator, const RigidBody& body, const PropagatorState& x0, const Epoch& start,
                  double span_s, const std::function<void(double)>& progress = {});
  /// The propagated history on [start, start + span]; up to kBackwardMargin_s before start (a
  /// light curve samples the attitude at emission times, a light time earlier than its epochs)
  /// the torque-free motion from the initial state, since torques act negligibly over seconds.
  AttitudeState at(const Epoch& t) const override;
  const PropagationStats& stats() const { return stats_; }
  static constexpr double kBackwardMargin_s = 10.0;

 private:
  DenseAttitudeTrajectory dense_;
  Epoch start_;
  PropagationStats stats_;
  PropagatorState x0_;
  std::optional<TorqueFreeSolution> backward_;  ///< empty when ω0 = 0 or on the separatrix
};

/// CSV of epochs and quaternions: header `epoch_utc,q_w,q_x,q_y,q_z` optionally followed by
/// `omega_x_radps,omega_y_radps,omega_z_radps`; epochs strictly increasing. SLERP between rows;
/// ω from the table (linear) or, without those columns, the constant rate of each SLERP segment.
class TabulatedSource : public AttitudeSource {
 public:
  static std::shared_ptr<TabulatedSource> load_csv(const std::string& path);
  TabulatedSource(std::vector<Epoch> epochs, std::vector<Eigen::Quaterniond> q, std::vector<Eigen::Vector3d> omega);
  AttitudeState at(const Epoch& t) const override;
  const Epoch& first_epoch() const { return t_.front(); }
  const Epoch& last_epoch() const { return t_.back(); }

 private:
  std::vector<Epoch> t_;
  std::vector<Eigen::Quaterniond> q_;
  std::vector<Eigen::Vector3d> w_;  // empty: derive from the table
};

/// Pointing laws for active satellites: a body axis (boresight) at a target direction and a second
/// body axis as close as possible to a constraint direction.
///   inertial: fixed q_BN, ω = 0;
///   nadir:    boresight → −r̂ (nadir), secondary → velocity;
///   sun:      boresight → Sun, secondary → orbit normal r × v.
/// ω_B is the central difference of q_BN over ±0.5 s (the law has no closed-form rate for a
/// general orbit environment).
class PointingSource : public AttitudeSource {
 public:
  enum class Law { inertial, nadir, sun };
  /// `where`: the location of the pointing settings (a JSON pointer), for errors.
  PointingSource(Law law, std::shared_ptr<const OrbitEnvironment> env, const Eigen::Quaterniond& q_inertial,
                 const Eigen::Vector3d& boresight_B, const Eigen::Vector3d& secondary_B, const std::string& where = "pointing");
  AttitudeState at(const Epoch& t) const override;
  Eigen::Quaterniond attitude(const Epoch& t) const;

 private:
  Law law_;
  std::shared_ptr<const OrbitEnvironment> env_;
  Eigen::Quaterniond q_inertial_;
  Eigen::Matrix3d body_triad_;  // columns e1 (boresight), e2, e3 in B
};

/// "inertial", "nadir", "sun": the names of PointingSource::Law in enumerator order.
const std::vector<std::string>& pointing_law_names();
std::string_view to_string(PointingSource::Law law);

/// Rotation R_BN taking the triad built from (target, constraint) in N onto (p, s) in B.
Eigen::Matrix3d align_axes(const Eigen::Vector3d& p_B, const Eigen::Vector3d& s_B, const Eigen::Vector3d& target_N,
                           const Eigen::Vector3d& constraint_N);

}  // namespace glint
