// Attitude benchmarks: analytic torque-free evaluations per second (one core), and perturbed
// Envisat propagation speed (simulated seconds per wall second) with the paper's baseline torques,
// a per-component cost profile of the right-hand side, and the projected 4-year run time.
#include <chrono>
#include <cstdio>

#include "dynamics/attitude/torque_free.hpp"
#include "dynamics/environment/geopotential.hpp"
#include "dynamics/environment/igrf.hpp"
#include "dynamics/environment/propagated_environment.hpp"
#include "dynamics/orbit/tle.hpp"
#include "dynamics/propagation/attitude_propagator.hpp"
#include "dynamics/torques/aerodynamic.hpp"
#include "dynamics/torques/eddy_current.hpp"
#include "dynamics/torques/gravity_gradient.hpp"
#include "../tests/dynamics/envisat_model.hpp"

using namespace glint;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int main() {
  // 1. Analytic torque-free evaluations (GOES 8 general triaxial state, full q_BN and ω_B).
  Eigen::Matrix3d I;
  I << 3475.2, 54.6, 29.4, 54.6, 3526.4, -15.3, 29.4, -15.3, 980.9;
  const RigidBody goes = RigidBody::from_inertia(I);
  for (const auto& [name, w] : {std::pair<const char*, Eigen::Vector3d>{"SAM", {0.002, 0.013, 0.004}},
                                std::pair<const char*, Eigen::Vector3d>{"LAM", {0.003, 0.002, 0.02}}}) {
    const TorqueFreeSolution sol(goes, Eigen::Quaterniond(0.3, 0.5, -0.2, 0.7).normalized(), w);
    const int n = 2000000;
    double sink = 0;
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) sink += sol.at(0.37 * i).q_BN.w();
    const double dt = seconds_since(t0);
    std::printf("bench_attitude: torque-free analytic (%s): %.2f M evaluations/s per core (%.0f ns each) [sink %.3f]\n", name,
                n / dt / 1e6, dt / n * 1e9, sink);
  }

  // 2. Envisat perturbed propagation, baseline torques (GG EGM96 d/o 12 + eddy IGRF-14 + drag).
  // The product's environment: SGP4 from the TLE, the geometry layer's cached Sun and Earth orientation.
  const Tle tle = parse_tle({envisat::kTle1, envisat::kTle2});
  const Epoch epoch = tle.epoch;
  const double span = 86400.0;
  auto env = std::make_shared<PropagatedEnvironment>(make_orbit_from_tle(tle));
  const RigidBody body = RigidBody::from_inertia(envisat::inertia());
  auto field = std::make_shared<const Geopotential>(Geopotential::load(std::string(GLINT_ASSETS_DIR) + "/geopotential/egm96_deg12.txt", 12));
  const Igrf igrf = Igrf::load(std::string(GLINT_ASSETS_DIR) + "/igrf/IGRF14.shc");
  auto gg = std::make_shared<GeopotentialGravityGradient>(body, field);
  auto eddy = std::make_shared<EddyCurrentTorque>(envisat::magnetic_tensor(), igrf, epoch, span);
  auto aero = std::make_shared<AerodynamicTorque>(envisat::facets());
  // Profile: cost of each piece of one right-hand-side evaluation.
  {
    const int n = 200000;
    const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    const Eigen::Vector3d w(0, 0, 0.05);
    double sink = 0;
    auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) sink += env->at(epoch + 0.4 * i).r_sat_gcrs_m.x();  
    std::printf("bench_attitude: profile: environment (SGP4 + cached Sun/ERA + shadow) %.0f ns\n", seconds_since(t0) / n * 1e9);
    const EnvironmentSample e = env->at(epoch);
    const Epoch ep = epoch;
    const TorqueInput in{ep, e, R, w};
    for (const auto& [label, tm] : {std::pair<const char*, const TorqueModel*>{"gravity gradient d/o 12", gg.get()},
                                    {"eddy current IGRF-14", eddy.get()}, {"aerodynamic 28 facets", aero.get()}}) {
      t0 = Clock::now();
      for (int i = 0; i < n; ++i) sink += tm->torque_B(in).x();
      std::printf("bench_attitude: profile: %s %.0f ns\n", label, seconds_since(t0) / n * 1e9);
    }
    if (sink == 12345.678) std::printf("!");
  }
  IntegratorConfig cfg;
  cfg.abs_tol = cfg.rel_tol = 1e-9;
  AttitudePropagator prop(body, {gg, eddy, aero}, {}, cfg, env, epoch);
  PropagatorState x0;
  envisat::initial_state(*env, epoch, x0.q_BN, x0.omega_B);
  const auto t0 = Clock::now();
  prop.run(x0, span, {span}, {});
  const double wall = seconds_since(t0);
  const double rate = span / wall;
  const PropagationStats& s = prop.stats();
  std::printf("bench_attitude: Envisat perturbed (GG d/o 12 + eddy + drag, dopri5 tol 1e-9): %.0f simulated s per wall s "
              "(1 day in %.2f s; %ld steps, %ld rejected, %ld calls, %.2f us per call)\n",
              rate, wall, s.accepted_steps, s.rejected_steps, s.rhs_calls, wall / s.rhs_calls * 1e6);
  std::printf("bench_attitude: projected 4-year (1461 d) Envisat run: %.1f min on one core\n", 1461 * 86400.0 / rate / 60);
  return 0;
}
