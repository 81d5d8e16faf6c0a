// Analytic torque-free solution (thesis §2.3) against an independent numerical integration of
// Euler's equations, plus periods, limiting cases and the inverse problem.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_3.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "dynamics/attitude/torque_free.hpp"
#include "dynamics/core/error.hpp"
#include "reference_integration.hpp"

using namespace glint;

namespace {

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

struct Case {
  Eigen::Matrix3d I;
  Eigen::Quaterniond q0;
  Eigen::Vector3d w0;
  TumbleMode expected;
};

// A random triaxial body in a random body frame, with a state of the requested mode at a random
// polhode phase (I_d between 15% and 85% of the mode's range).
Case random_case(std::mt19937_64& rng, TumbleMode mode) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double is = 100.0, ii = 60.0 + 35.0 * u(rng);
  const double il = std::max(is - ii, 10.0) + 1.0 + (ii - 6.0 - std::max(is - ii, 10.0)) * u(rng);
  const Eigen::Matrix3d R = random_rotation(rng);  // columns: b1, b2, b3 (int, max, min) in B
  Eigen::Matrix3d I = R * Eigen::Vector3d(ii, is, il).asDiagonal() * R.transpose();
  const bool lam = is_lam(mode);
  const double f = 0.15 + 0.7 * u(rng);
  const double id = lam ? il + f * (ii - il) : ii + f * (is - ii);
  const double we = 0.05 + 0.3 * u(rng);
  const double s = (mode == TumbleMode::lam_plus || mode == TumbleMode::sam_plus) ? 1.0 : -1.0;
  const double k2 = lam ? (is - ii) * (id - il) / ((ii - il) * (is - id)) : (ii - il) * (is - id) / ((is - ii) * (id - il));
  const double tau = 10.0 * u(rng);
  double cn, dn;
  const double sn = boost::math::jacobi_elliptic(std::sqrt(k2), tau, &cn, &dn);
  Eigen::Vector3d wp;
  if (lam)
    wp << s * we * std::sqrt(id * (id - il) / (ii * (ii - il))) * sn, we * std::sqrt(id * (id - il) / (is * (is - il))) * cn,
        s * we * std::sqrt(id * (is - id) / (il * (is - il))) * dn;
  else
    wp << we * std::sqrt(id * (is - id) / (ii * (is - ii))) * sn, s * we * std::sqrt(id * (id - il) / (is * (is - il))) * dn,
        s * we * std::sqrt(id * (is - id) / (il * (is - il))) * cn;
  std::normal_distribution<double> g;
  Case c{I, Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized(), R * wp, mode};
  return c;
}

}  // namespace

TEST_CASE("analytic torque-free motion matches numerical integration for 20 random bodies", "[torque_free]") {
  // Tolerances (issue 4): attitude ≤ 1e-8 rad after 100 P_ψ; H and T relative drift ≤ 1e-10.
  std::mt19937_64 rng(20260413);
  const TumbleMode modes[4] = {TumbleMode::lam_plus, TumbleMode::lam_minus, TumbleMode::sam_plus, TumbleMode::sam_minus};
  double worst_angle = 0, worst_w = 0, worst_h = 0, worst_t = 0;
  for (int i = 0; i < 20; ++i) {
    const Case c = random_case(rng, modes[i % 4]);
    const RigidBody body = RigidBody::from_inertia(c.I);
    const TorqueFreeSolution sol(body, c.q0, c.w0);
    // The family is fixed by I_d; the ± label follows the sign of ω on the code's b3 (LAM) or b2
    // (SAM) axis, whose direction is a convention of RigidBody.
    const Eigen::Vector3d wp = body.principal_from_body() * c.w0;
    REQUIRE(is_lam(sol.mode()) == is_lam(c.expected));
    const bool plus = is_lam(sol.mode()) ? wp[2] > 0 : wp[1] > 0;
    REQUIRE((sol.mode() == TumbleMode::lam_plus || sol.mode() == TumbleMode::sam_plus) == plus);
    const double t_end = 100.0 * sol.periods().p_psi_s;
    const double h0 = (c.I * c.w0).norm(), t0 = 0.5 * c.w0.dot(c.I * c.w0);
    testref::integrate_free(c.I, testref::pack(c.q0, c.w0), {0.37 * t_end, t_end}, [&](double t, const testref::State& x) {
      const AttitudeState a = sol.at(t);
      const Eigen::Vector3d w = testref::w_of(x);
      worst_angle = std::max(worst_angle, attitude_angle_rad(a.q_BN, testref::q_of(x)));
      worst_w = std::max(worst_w, (a.omega_B_radps - w).norm() / w.norm());
      worst_h = std::max(worst_h, std::abs((c.I * w).norm() / h0 - 1));
      worst_t = std::max(worst_t, std::abs(0.5 * w.dot(c.I * w) / t0 - 1));
    });
  }
  std::printf("[torque_free] 20 bodies, 100 P_psi: max attitude diff %.3e rad, max |dw|/|w| %.3e, "
              "H drift %.3e, T drift %.3e\n", worst_angle, worst_w, worst_h, worst_t);
  CHECK(worst_angle <= 1e-8);
  CHECK(worst_w <= 1e-8);
  CHECK(worst_h <= 1e-10);
  CHECK(worst_t <= 1e-10);
}

TEST_CASE("P_phi from the formula equals the measured mean precession of b3 about H", "[torque_free]") {
  // Tolerance 1e-9 relative (issue 4). φ of b̂3 about H is measured from the numerical run: the
  // azimuth of b̂3 in the plane ⊥ H, unwrapped; after exactly N P_ψ the periodic part repeats.
  std::mt19937_64 rng(77);
  const TumbleMode modes[4] = {TumbleMode::lam_plus, TumbleMode::sam_minus, TumbleMode::lam_minus, TumbleMode::sam_plus};
  double worst = 0;
  for (int i = 0; i < 8; ++i) {
    const Case c = random_case(rng, modes[i % 4]);
    const RigidBody body = RigidBody::from_inertia(c.I);
    const TorqueFreeSolution sol(body, c.q0, c.w0);
    const TumblingPeriods p = sol.periods();
    const Eigen::Vector3d hN = sol.h_inertial().normalized();
    Eigen::Vector3d ex = hN.unitOrthogonal(), ey = hN.cross(ex);
    const Eigen::Vector3d b3_B = body.principal_from_body().row(2).transpose();
    const int n_psi = 40;
    const double t_end = n_psi * p.p_psi_s;
    const int samples = static_cast<int>(std::ceil(t_end / p.p_phi_s * 16)) + 16;
    std::vector<double> times;
    for (int k = 0; k <= samples; ++k) times.push_back(t_end * k / samples);
    double phi_unwrapped = 0, prev = 0;
    bool first = true;
    testref::integrate_free(c.I, testref::pack(c.q0, c.w0), times, [&](double, const testref::State& x) {
      const Eigen::Vector3d b3 = body_from_inertial(testref::q_of(x)).transpose() * b3_B;
      const double az = std::atan2(b3.dot(ey), b3.dot(ex));
      if (first) { prev = az; first = false; return; }
      double d = az - prev;
      d -= 2 * M_PI * std::round(d / (2 * M_PI));
      phi_unwrapped += d;
      prev = az;
    });
    const double measured = t_end / (std::abs(phi_unwrapped) / (2 * M_PI));
    worst = std::max(worst, std::abs(measured / p.p_phi_s - 1));
    // Literal thesis 2.31 (independent of the mean-rate form used in the code).
    const double il = body.i_long(), ii = body.i_intermediate(), is = body.i_short(), id = sol.i_d();
    const bool lam = is_lam(sol.mode());
    const double k2 = lam ? (is - ii) * (id - il) / ((ii - il) * (is - id)) : (ii - il) * (is - id) / ((is - ii) * (id - il));
    const double n = lam ? il * (is - ii) / (is * (ii - il)) : il * (is - id) / (is * (id - il));
    const double K = boost::math::ellint_1(std::sqrt(k2)), Pi = boost::math::ellint_3(std::sqrt(k2), -n);
    const double p231 = 2 * M_PI / sol.omega_e() * il / id / (1 - (is - il) / is * Pi / K);
    CHECK(p.p_phi_s == Approx(p231).epsilon(1e-12));
  }
  std::printf("[torque_free] P_phi formula vs measured precession: max rel diff %.3e\n", worst);
  CHECK(worst <= 1e-9);
}

TEST_CASE("GOES 8 periods for I_d = 3520 kg m^2 (thesis Fig. 6.2 inputs)", "[torque_free]") {
  const double il = 980.5, ii = 3432.1, is = 3570.0, id = 3520.0;
  const double ratio = period_ratio(il, ii, is, id, false);
  // Thesis 2.35 literally, independent of the mean-rate form used in the code.
  const double k2 = (ii - il) * (is - id) / ((is - ii) * (id - il)), n = il * (is - id) / (is * (id - il));
  const double K = boost::math::ellint_1(std::sqrt(k2)), Pi = boost::math::ellint_3(std::sqrt(k2), -n);
  const double r235 = 2 / M_PI * std::sqrt(id * ii * is / (il * (is - ii) * (id - il))) * (K - (is - il) / is * Pi);
  CHECK(ratio == Approx(r235).epsilon(1e-12));
  // ω_e is not given in the thesis caption; choose it so P_φ̄ = 7.04 min and report P_ψ.
  const TumblingPeriods unit = tumbling_periods(il, ii, is, id, 1.0, false);
  const double we = unit.p_phi_s / (7.04 * 60.0);
  const TumblingPeriods p = tumbling_periods(il, ii, is, id, we, false);
  std::printf("[torque_free] GOES 8 I_d=3520: P_psi/P_phi = %.6f; with omega_e = %.6e rad/s (P_e = %.3f min): "
              "P_phi = %.4f min, P_psi = %.4f min (thesis caption: 7.04, 25.83)\n",
              ratio, we, 2 * M_PI / we / 60, p.p_phi_s / 60, p.p_psi_s / 60);
  CHECK(p.p_psi_s / p.p_phi_s == Approx(ratio).epsilon(1e-12));
}

TEST_CASE("limiting cases give finite states that match numerical integration", "[torque_free]") {
  struct L { const char* name; Eigen::Vector3d I; Eigen::Vector3d w; };
  const L cases[] = {
      {"uniform about major axis", {30, 50, 80}, {0, 0, 0.2}},
      {"uniform about minor axis", {30, 50, 80}, {0.3, 0, 0}},
      {"axisymmetric I_i = I_s (prolate)", {30, 80, 80}, {0.1, 0.05, 0.07}},
      {"axisymmetric I_i = I_l (oblate)", {40, 40, 70}, {0.1, 0.05, 0.2}},
      {"sphere", {50, 50, 50}, {0.1, -0.2, 0.05}},
      {"near minor axis", {30, 50, 80}, {0.3, 1e-6, 1e-6}},
      {"near major axis", {30, 50, 80}, {1e-7, 1e-7, 0.2}},
  };
  for (const L& c : cases) {
    INFO(c.name);
    const Eigen::Matrix3d I = c.I.asDiagonal();
    const RigidBody body = RigidBody::from_inertia(I);
    const Eigen::Quaterniond q0 = Eigen::Quaterniond(0.6, 0.2, -0.3, 0.7).normalized();
    const TorqueFreeSolution sol(body, q0, c.w);
    const double t_end = 50.0 * 2 * M_PI / c.w.norm();
    testref::integrate_free(I, testref::pack(q0, c.w), {t_end}, [&](double t, const testref::State& x) {
      const AttitudeState a = sol.at(t);
      REQUIRE(a.q_BN.coeffs().allFinite());
      REQUIRE(a.omega_B_radps.allFinite());
      // Tolerance 1e-8 rad, as the general case (intermediate-axis spin is unstable: the
      // numerical run departs from it only through round-off, 50 turns is short enough).
      CHECK(attitude_angle_rad(a.q_BN, testref::q_of(x)) < 1e-8);
    });
  }
}

TEST_CASE("separatrix states and zero rates are refused with a clear error", "[torque_free]") {
  const Eigen::Matrix3d I = Eigen::Vector3d(30, 50, 80).asDiagonal();
  const RigidBody body = RigidBody::from_inertia(I);
  // I_d = I_i exactly: H² = 2 T I_i with ω1² I1(I1 − I2) + ω3² I3(I3 − I2) = 0.
  const double w1 = 0.1, w3 = w1 * std::sqrt(30.0 * 20.0 / (80.0 * 30.0));
  CHECK_THROWS_WITH(TorqueFreeSolution(body, Eigen::Quaterniond::Identity(), {w1, 0.01, w3}, "/attitude/omega0_radps"),
                    Catch::Contains("separatrix"));
  CHECK_THROWS_AS(TorqueFreeSolution(body, Eigen::Quaterniond::Identity(), {0, 0, 0}), InputError);
  // Spin about the intermediate axis is an unstable equilibrium: exactly on it or 1e-9 rad off
  // it (the true motion flips within ~400 s, checked below by integrating Euler's equations) is
  // refused as near-separatrix, never reported as uniform rotation (issue #11, item 14).
  CHECK_THROWS_WITH(TorqueFreeSolution(body, Eigen::Quaterniond::Identity(), {0, 0.25, 0}), Catch::Contains("separatrix"));
  const Eigen::Vector3d off(0.25 * 1e-9, 0.25, 0.0);
  CHECK_THROWS_WITH(TorqueFreeSolution(body, Eigen::Quaterniond::Identity(), off), Catch::Contains("separatrix"));
  double min_w2 = 1.0;
  std::vector<double> times;
  for (double t = 5.0; t <= 600.0; t += 5.0) times.push_back(t);
  testref::integrate_free(I, testref::pack(Eigen::Quaterniond::Identity(), off), times,
                          [&](double, const testref::State& x) { min_w2 = std::min(min_w2, x[5] / 0.25); });
  CHECK(min_w2 < 0.0);  // ω along b2 reverses sign: not uniform rotation
  // Stable axes keep the uniform shortcut.
  CHECK(TorqueFreeSolution(body, Eigen::Quaterniond::Identity(), {0, 0, 0.2}).mode() == TumbleMode::uniform);
  CHECK(TorqueFreeSolution(body, Eigen::Quaterniond::Identity(), {0.3, 0, 0}).mode() == TumbleMode::uniform);
  // 1e-6 from the separatrix is served, and finite.
  const TorqueFreeSolution near(body, Eigen::Quaterniond::Identity(), {w1, 0.01, w3 * (1 + 1e-6)});
  CHECK(near.at(1e4).q_BN.coeffs().allFinite());
}

TEST_CASE("inverse problem: period ratio and mode give back I_d", "[torque_free]") {
  const double il = 980.5, ii = 3432.1, is = 3570.0;
  for (double id : {1500.0, 3000.0, 3400.0}) {
    const double r = period_ratio(il, ii, is, id, true);
    CHECK(id_from_period_ratio(il, ii, is, r, true) == Approx(id).epsilon(1e-10));
  }
  for (double id : {3450.0, 3520.0, 3565.0}) {
    const double r = period_ratio(il, ii, is, id, false);
    CHECK(id_from_period_ratio(il, ii, is, r, false) == Approx(id).epsilon(1e-10));
  }
  CHECK_THROWS_AS(id_from_period_ratio(il, ii, is, 0.5, false, "/attitude/elements/period_ratio"), InputError);
}

TEST_CASE("tabulated elliptic functions agree with direct Boost.Math evaluation", "[torque_free]") {
  // Tolerance 5e-10 rad / 1e-10 relative in ω (20x inside the 1e-8 budget): cubic Hermite on 256
  // intervals per unit K, error ~ h⁴/384 · f⁗, largest for φ 1e-6 from the separatrix at |t| = 1e5 s.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1e5, 1e5);
  double worst = 0, worst_w = 0;
  const double w1 = 0.1, w3 = w1 * std::sqrt(30.0 * 20.0 / (80.0 * 30.0));
  const Eigen::Vector3d states[] = {{w1, 0.01, w3 * (1 + 1e-6)}, {w1, 0.01, w3 * (1 - 1e-6)}, {0.3, 0.01, 0.02},
                                    {0.01, 0.02, 0.2}, {0.1, 0.1, 0.1}};
  const RigidBody body = RigidBody::from_inertia(Eigen::Vector3d(30, 50, 80).asDiagonal());
  for (const Eigen::Vector3d& w : states) {
    const TorqueFreeSolution sol(body, Eigen::Quaterniond(0.2, 0.4, 0.1, -0.8).normalized(), w);
    for (int k = 0; k < 20000; ++k) {
      const double t = u(rng);
      const AttitudeState a = sol.at(t), b = sol.at_direct(t);
      worst = std::max(worst, attitude_angle_rad(a.q_BN, b.q_BN));
      worst_w = std::max(worst_w, (a.omega_B_radps - b.omega_B_radps).norm() / b.omega_B_radps.norm());
    }
  }
  std::printf("[torque_free] table vs direct Boost.Math (incl. 1e-6 from the separatrix): %.3e rad, |dw|/|w| %.3e\n", worst,
              worst_w);
  CHECK(worst < 5e-10);
  CHECK(worst_w < 1e-10);
}
