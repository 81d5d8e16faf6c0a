#include "dynamics/attitude/rigid_body.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

#include "dynamics/core/error.hpp"

namespace glint {

RigidBody RigidBody::from_inertia(const Eigen::Matrix3d& I, const std::string& where) {
  auto fail = [&](const std::string& why) {
    std::ostringstream os;
    os << "inertia tensor [kg m^2] must be a symmetric positive-definite 3x3 matrix of a physical body; " << why;
    throw InputError(ErrorCode::invalid_inertia, where, os.str());
  };
  if (!I.allFinite()) fail("found a non-finite entry");
  const double scale = I.cwiseAbs().maxCoeff();
  if (!(scale > 0)) fail("found all zeros");
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) fail("found an asymmetric matrix");
  const Eigen::Matrix3d sym = 0.5 * (I + I.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  if (!(ev[0] > 0)) {
    std::ostringstream os;
    os << "found principal moments " << ev.transpose() << " (not all positive)";
    fail(os.str());
  }
  if (ev[0] + ev[1] < ev[2] * (1.0 - 1e-9)) {
    std::ostringstream os;
    os << "principal moments " << ev.transpose() << " violate I_l + I_i >= I_s";
    fail(os.str());
  }
  RigidBody b;
  b.inertia_ = sym;
  b.inertia_inv_ = sym.inverse();
  b.i_l_ = ev[0];
  b.i_i_ = ev[1];
  b.i_s_ = ev[2];
  // Eigenvector signs are arbitrary; fix them so each of b1, b2 has its largest body component
  // positive (deterministic LAM+/SAM+ labels), then b3 = b1 × b2 makes the frame right-handed.
  auto oriented = [](Eigen::Vector3d v) {
    v.normalize();
    Eigen::Index k;
    v.cwiseAbs().maxCoeff(&k);
    return v[k] < 0 ? Eigen::Vector3d(-v) : v;
  };
  const Eigen::Vector3d b1 = oriented(es.eigenvectors().col(1));  // intermediate
  const Eigen::Vector3d b2 = oriented(es.eigenvectors().col(2));  // maximum
  const Eigen::Vector3d b3 = b1.cross(b2).normalized();              // minimum, right-handed
  b.p_from_b_.row(0) = b1.transpose();
  b.p_from_b_.row(1) = b2.transpose();
  b.p_from_b_.row(2) = b3.transpose();
  return b;
}

SpinScalars spin_scalars(const RigidBody& body, const Eigen::Vector3d& omega_B) {
  SpinScalars s;
  s.h_kgm2ps = body.angular_momentum_B(omega_B).norm();
  s.t_j = body.kinetic_energy(omega_B);
  if (s.t_j > 0) {
    s.i_d_kgm2 = s.h_kgm2ps * s.h_kgm2ps / (2.0 * s.t_j);
    s.omega_e_radps = 2.0 * s.t_j / s.h_kgm2ps;
  }
  return s;
}

}  // namespace glint
