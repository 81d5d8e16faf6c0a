// Tumbling elements (thesis §4.1) and their use as initial conditions: elements → state → elements.
#include <catch2/catch.hpp>

#include <cstdio>

#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/attitude/tumbling_elements.hpp"
#include "dynamics/core/error.hpp"
#include "tests/dynamics/two_body_environment.hpp"

using namespace glint;

namespace {
std::shared_ptr<const OrbitEnvironment> geo_env(const Epoch& t0) { return test::circular_orbit_environment(t0, 42164e3, 0.2); }
RigidBody goes() {
  Eigen::Matrix3d I;
  I << 3475.2, 54.6, 29.4, 54.6, 3526.4, -15.3, 29.4, -15.3, 980.9;
  return RigidBody::from_inertia(I);
}
}  // namespace

TEST_CASE("elements -> initial state -> elements round trip in every mode", "[elements]") {
  const Epoch t0 = parse_iso8601_utc("2018-04-19T05:00:00Z");
  const auto env = geo_env(t0);
  const RigidBody body = goes();
  for (const std::string mode : {"LAM+", "LAM-", "SAM+", "SAM-"}) {
    const bool lam = mode[0] == 'L';
    TumblingElementsInput el;
    el.mode = mode;
    el.id_kgm2 = lam ? 2000.0 : 3500.0;
    el.p_e_s = 1200.0;
    el.alpha_deg = 202.0;
    el.beta_deg = 77.0;
    el.phi0_deg = 33.0;
    el.polhode_phase = 0.3;
    const InitialAttitude init = resolve_elements(el, body, env.get(), t0);
    const TorqueFreeSolution sol(body, init.q0_BN, init.omega0_B_radps);
    for (double t : {0.0, 5000.0}) {
      const EnvironmentSample e = env->at(t0 + t);
      const TumblingElements te = tumbling_elements(body, sol.at(t), t0 + t, e.r_sun_gcrs_m - e.r_sat_gcrs_m);
      INFO(mode << " t=" << t);
      CHECK(to_string(te.mode) == mode);
      // 1e-9: the served ω comes from the interpolated elliptic-function table (≲ 1e-10).
      CHECK(te.i_d_kgm2 == Approx(*el.id_kgm2).epsilon(1e-9));
      CHECK(te.omega_e_radps == Approx(2 * M_PI / 1200.0).epsilon(1e-9));
      if (t == 0.0) {  // α, β drift slowly with the Sun afterwards
        CHECK(te.alpha_rad * 180 / M_PI == Approx(202.0).epsilon(1e-9));
        CHECK(te.beta_rad * 180 / M_PI == Approx(77.0).epsilon(1e-9));
      }
      CHECK(te.p_psi_s == Approx(sol.periods().p_psi_s).epsilon(1e-8));
    }
  }
}

TEST_CASE("elements from a period ratio and P_psi; RA/Dec pole", "[elements]") {
  const RigidBody body = goes();
  TumblingElementsInput el;
  el.mode = "SAM-";
  el.period_ratio = 3.5;
  el.p_psi_s = 1500.0;
  el.ra_deg = 40.0;
  el.dec_deg = -20.0;
  const InitialAttitude init = resolve_elements(el, body, nullptr, Epoch());
  const TorqueFreeSolution sol(body, init.q0_BN, init.omega0_B_radps);
  CHECK(sol.periods().p_psi_s == Approx(1500.0).epsilon(1e-9));
  CHECK(sol.periods().p_psi_s / sol.periods().p_phi_s == Approx(3.5).epsilon(1e-9));
  const Eigen::Vector3d h = sol.h_inertial().normalized();
  CHECK(std::asin(h.z()) * 180 / M_PI == Approx(-20.0).epsilon(1e-12));
  CHECK(std::atan2(h.y(), h.x()) * 180 / M_PI == Approx(40.0).epsilon(1e-12));
}

TEST_CASE("inconsistent tumbling elements are refused", "[elements]") {
  const RigidBody body = goes();
  TumblingElementsInput el;
  el.pointer = "/attitude/elements";
  el.mode = "LAM+";
  el.id_kgm2 = 3500.0;  // a SAM value
  el.omega_e_radps = 0.01;
  el.ra_deg = 0.0;
  el.dec_deg = 0.0;
  CHECK_THROWS_WITH(resolve_elements(el, body, nullptr, Epoch()), Catch::Contains("/attitude/elements") && Catch::Contains("LAM range"));
  el.id_kgm2.reset();
  el.period_ratio = 0.01;
  CHECK_THROWS_AS(resolve_elements(el, body, nullptr, Epoch()), InputError);
  // A prolate body (I_i = I_s) has no SAM states.
  const RigidBody prolate = RigidBody::from_inertia(Eigen::Vector3d(100, 100, 30).asDiagonal());
  el.mode = "SAM+";
  el.period_ratio = 3.0;
  CHECK_THROWS_AS(resolve_elements(el, prolate, nullptr, Epoch()), InputError);
  // α/β without an orbit.
  el.period_ratio.reset();
  el.id_kgm2 = 3500.0;
  el.ra_deg.reset();
  el.alpha_deg = 10.0;
  el.beta_deg = 20.0;
  CHECK_THROWS_AS(resolve_elements(el, body, nullptr, Epoch()), InputError);
}

TEST_CASE("frame O: beta is 0 for a pole at the Sun and 90 deg (alpha 0) at the ecliptic pole", "[elements]") {
  const Epoch t = parse_iso8601_utc("2020-06-01T00:00:00Z");
  const Eigen::Vector3d sun(0.3, 0.9, 0.35);
  const Eigen::Matrix3d O = sun_tracking_from_gcrs(t, sun);
  CHECK((O * O.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  CHECK(O.determinant() == Approx(1.0));
  CHECK((O.row(2).transpose() - sun.normalized()).norm() < 1e-15);
  // Ecliptic pole at J2000 in GCRS ≈ (0, −sin ε, cos ε), ε = 23.44°.
  const double eps = 23.4392911 * M_PI / 180;
  CHECK(O.row(0).dot(Eigen::Vector3d(0, -std::sin(eps), std::cos(eps))) > 0.9);
}
