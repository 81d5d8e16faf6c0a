#pragma once
// Gravity-gradient torque.
//  - point mass (thesis 2.41): τ = 3μ/R³ R̂ × I R̂;
//  - high order (Sagnières eqs. 7-8): τ from the body-frame gravity-gradient matrix
//    G = C^T (∂a/∂r) C, with ∂a/∂r the geopotential Hessian. We take that Hessian exactly by
//    forward-mode differentiation of Cunningham's Cartesian recursion (spherical_harmonics.hpp)
//    instead of the spherical chain rule of eqs. 9-15 and appendix A: same quantity, no pole
//    singularity (docs/attitude.md records the decision).
#include <memory>

#include "dynamics/core/constants.hpp"
#include "dynamics/attitude/rigid_body.hpp"
#include "dynamics/environment/geopotential.hpp"
#include "dynamics/torques/torque_model.hpp"

namespace glint {

/// Sagnières eq. 7: torque [N·m] of gravity-gradient matrix G_B [1/s²] on inertia I_B [kg·m²].
Eigen::Vector3d gravity_gradient_torque(const Eigen::Matrix3d& G_B, const Eigen::Matrix3d& I_B);

class PointMassGravityGradient : public TorqueModel {
 public:
  PointMassGravityGradient(const RigidBody& body, double mu_m3ps2 = kEarthGM_m3ps2) : I_(body.inertia()), mu_(mu_m3ps2) {}
  Eigen::Vector3d torque_B(const TorqueInput& in) const override;
  std::string name() const override { return "gravity_gradient_point_mass"; }

 private:
  Eigen::Matrix3d I_;
  double mu_;
};

class GeopotentialGravityGradient : public TorqueModel {
 public:
  GeopotentialGravityGradient(const RigidBody& body, std::shared_ptr<const Geopotential> field)
      : I_(body.inertia()), field_(std::move(field)) {}
  Eigen::Vector3d torque_B(const TorqueInput& in) const override;
  std::string name() const override { return "gravity_gradient_geopotential"; }

 private:
  Eigen::Matrix3d I_;
  std::shared_ptr<const Geopotential> field_;
};

}  // namespace glint
