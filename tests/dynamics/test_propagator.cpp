// The product propagator (dynamics/propagation) in torque-free runs against the analytic solution:
// attitude ≤ 1e-8 rad after 100 P_ψ, H and T drift ≤ 1e-10, and the stored dense output.
#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

#include "dynamics/attitude/torque_free.hpp"
#include "dynamics/propagation/attitude_propagator.hpp"

using namespace glint;

namespace {
struct Body {
  Eigen::Matrix3d I;
  Eigen::Quaterniond q0;
  Eigen::Vector3d w0;
};
Body make_body(int i) {
  std::mt19937_64 rng(1000 + i);
  std::normal_distribution<double> g;
  const Eigen::Matrix3d R = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  const double il = 35 + 5 * i, ii = 60 + 3 * i, is = 90;
  Body b;
  b.I = R * Eigen::Vector3d(il, ii, is).asDiagonal() * R.transpose();
  b.q0 = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
  // Spin mostly about the minor (i even: LAM) or major (i odd: SAM) axis, sign alternating.
  const double s = (i / 2) % 2 ? -1.0 : 1.0;
  const Eigen::Vector3d wp = i % 2 ? Eigen::Vector3d(0.03, 0.02, s * 0.2) : Eigen::Vector3d(s * 0.2, 0.03, 0.04);
  b.w0 = R * wp;
  return b;
}
}  // namespace

TEST_CASE("propagator torque-free runs match the analytic solution (dopri5 and rkf78)", "[propagator]") {
  for (const std::string method : {"dopri5", "rkf78"}) {
    double worst = 0, worst_h = 0, worst_t = 0;
    PropagationStats total;
    for (int i = 0; i < 4; ++i) {
      const Body b = make_body(i);
      const RigidBody body = RigidBody::from_inertia(b.I);
      const TorqueFreeSolution sol(body, b.q0, b.w0);
      IntegratorConfig cfg;
      cfg.method = method == "dopri5" ? IntegratorMethod::dopri5 : IntegratorMethod::rkf78;
      cfg.abs_tol = cfg.rel_tol = method == "dopri5" ? 1e-14 : 1e-14;
      AttitudePropagator prop(body, {}, {}, cfg, nullptr, Epoch());
      const double t_end = 100 * sol.periods().p_psi_s;
      PropagatorState x0;
      x0.q_BN = b.q0;
      x0.omega_B = b.w0;
      const double h0 = (b.I * b.w0).norm(), T0 = 0.5 * b.w0.dot(b.I * b.w0);
      prop.run(x0, t_end, {0.5 * t_end, t_end}, [&](double t, const PropagatorState& x) {
        worst = std::max(worst, attitude_angle_rad(x.q_BN, sol.at(t).q_BN));
        worst_h = std::max(worst_h, std::abs((b.I * x.omega_B).norm() / h0 - 1));
        worst_t = std::max(worst_t, std::abs(0.5 * x.omega_B.dot(b.I * x.omega_B) / T0 - 1));
      });
      total.accepted_steps += prop.stats().accepted_steps;
      total.rejected_steps += prop.stats().rejected_steps;
      total.rhs_calls += prop.stats().rhs_calls;
      CHECK(prop.stats().accepted_steps > 0);
      CHECK(prop.stats().rhs_calls > prop.stats().accepted_steps);
    }
    std::printf("[propagator] %s, 4 bodies x 100 P_psi: attitude vs analytic %.3e rad, H drift %.3e, T drift %.3e; "
                "steps %ld, rejected %ld, rhs calls %ld\n",
                method.c_str(), worst, worst_h, worst_t, total.accepted_steps, total.rejected_steps, total.rhs_calls);
    CHECK(worst <= 1e-8);
    CHECK(worst_h <= 1e-10);
    CHECK(worst_t <= 1e-10);
  }
}

TEST_CASE("stored Dormand-Prince dense output matches the analytic solution between steps", "[propagator]") {
  // Tolerance: 1e-8 rad (dense output is 4th-order accurate inside a step; tol 1e-13).
  const Body b = make_body(1);
  const RigidBody body = RigidBody::from_inertia(b.I);
  const TorqueFreeSolution sol(body, b.q0, b.w0);
  IntegratorConfig cfg;
  cfg.abs_tol = cfg.rel_tol = 1e-13;
  AttitudePropagator prop(body, {}, {}, cfg, nullptr, Epoch());
  PropagatorState x0;
  x0.q_BN = b.q0;
  x0.omega_B = b.w0;
  const double span = 10 * sol.periods().p_psi_s;
  DenseAttitudeTrajectory dense;
  prop.run(x0, span, {}, {}, &dense);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, span);
  double worst = 0, worst_w = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = u(rng);
    const AttitudeState a = dense.at(t), e = sol.at(t);
    worst = std::max(worst, attitude_angle_rad(a.q_BN, e.q_BN));
    worst_w = std::max(worst_w, (a.omega_B_radps - e.omega_B_radps).norm() / e.omega_B_radps.norm());
  }
  std::printf("[propagator] dense output over %zu steps: max attitude error %.3e rad, max |dw|/|w| %.3e\n", dense.steps(),
              worst, worst_w);
  CHECK(worst <= 1e-8);
  CHECK(worst_w <= 1e-8);
  CHECK_THROWS(dense.at(span * 1.01));
}
