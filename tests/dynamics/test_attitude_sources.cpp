// Attitude sources: tabulated SLERP, pointing laws, the scenario config and the source factory.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <thread>

#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/core/error.hpp"
#include "tests/dynamics/two_body_environment.hpp"

using namespace glint;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = std::string("/tmp/glint_test_") + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("tabulated source: SLERP is exact for constant-rate rotation; rate from the table", "[attitude]") {
  const Epoch t0 = parse_iso8601_utc("2024-01-01T00:00:00Z");
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(0.5, 0.1, -0.7, 0.3).normalized();
  const Eigen::Vector3d w(0.02, -0.01, 0.03);
  std::string csv = "epoch_utc,q_w,q_x,q_y,q_z\n";
  for (int k = 0; k <= 10; ++k) {
    const Eigen::Quaterniond q = rotate_by_body_rate(q0, w, 10.0 * k);
    char line[256];
    std::snprintf(line, sizeof line, "%s,%.17g,%.17g,%.17g,%.17g\n", format_iso8601_utc(t0 + 10.0 * k, 3).c_str(),
                  (k % 2 ? -1 : 1) * q.w(), (k % 2 ? -1 : 1) * q.x(), (k % 2 ? -1 : 1) * q.y(), (k % 2 ? -1 : 1) * q.z());
    csv += line;  // alternate signs: q and −q are one attitude
  }
  const auto src = TabulatedSource::load_csv(write_temp("table.csv", csv));
  for (double t : {0.0, 3.3, 47.9, 100.0}) {
    const AttitudeState a = src->at(t0 + t);
    CHECK(attitude_angle_rad(a.q_BN, rotate_by_body_rate(q0, w, t)) < 1e-12);
    CHECK((a.omega_B_radps - w).norm() < 1e-12);
  }
  CHECK_THROWS_AS(src->at(t0 + 101.0), ComputeError);
  CHECK_THROWS_AS(TabulatedSource::load_csv(write_temp("bad1.csv", "epoch,q_w,q_x,q_y,q_z\n")), InputError);
  CHECK_THROWS_WITH(TabulatedSource::load_csv(write_temp("bad2.csv", "epoch_utc,q_w,q_x,q_y,q_z\n2024-01-01T00:00:00Z,1,0,0,0\n"
                                                                     "2024-01-01T00:00:01Z,0.5,0,0,0\n")),
                    Catch::Contains(":3") && Catch::Contains("unit"));
  CHECK_THROWS_AS(TabulatedSource::load_csv(write_temp("bad3.csv", "epoch_utc,q_w,q_x,q_y,q_z\n2024-01-01T00:00:01Z,1,0,0,0\n"
                                                                   "2024-01-01T00:00:00Z,1,0,0,0\n")),
                  InputError);
}

TEST_CASE("pointing laws: nadir and Sun boresight, orbit-rate body rate", "[attitude]") {
  const Epoch t0 = parse_iso8601_utc("2024-03-01T00:00:00Z");
  const auto env = test::circular_orbit_environment(t0, 7000e3, 0.9);
  const PointingSource nadir(PointingSource::Law::nadir, env, {}, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  const PointingSource sun(PointingSource::Law::sun, env, {}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  const double n = std::sqrt(kEarthGM_m3ps2 / std::pow(7000e3, 3));
  for (double t : {0.0, 1234.0}) {
    const EnvironmentSample e = env->at(t0 + t);
    const AttitudeState a = nadir.at(t0 + t);
    const Eigen::Matrix3d R = body_from_inertial(a.q_BN);
    CHECK((R * (-e.r_sat_gcrs_m.normalized()) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    CHECK((R * e.v_sat_gcrs_mps).x() > 0);
    // Circular orbit: the nadir frame turns at the mean motion about the orbit normal (−y_B here).
    CHECK(a.omega_B_radps.norm() == Approx(n).epsilon(1e-6));
    const AttitudeState s = sun.at(t0 + t);
    CHECK((body_from_inertial(s.q_BN) * (e.r_sun_gcrs_m - e.r_sat_gcrs_m).normalized() - Eigen::Vector3d::UnitX()).norm() < 1e-12);
  }
  const PointingSource fixed(PointingSource::Law::inertial, nullptr, Eigen::Quaterniond(0, 1, 0, 0), {}, {});
  CHECK(fixed.at(t0).omega_B_radps.norm() == 0.0);
}

TEST_CASE("attitude config: accepted forms and errors that name the pointer", "[attitude]") {
  using nlohmann::json;
  const AttitudeConfig a = parse_attitude_config(json::parse(R"({"model":"torque_free","q0":[1,0,0,0],"omega0_radps":[0,0,0.1]})"), "/attitude");
  CHECK(a.model == AttitudeModel::torque_free);
  CHECK(a.initial.omega0_B_radps.z() == 0.1);
  const AttitudeConfig b = parse_attitude_config(json::parse(R"({"model":"perturbed","elements":{"mode":"SAM+","id_over_is":0.98,
      "p_e_s":600,"pole":{"ra_deg":10,"dec_deg":20}},"torques":{"gravity_gradient":{"model":"geopotential","degree":12},
      "eddy_current":{"magnetic_tensor":[[1,0,0],[0,1,0],[0,0,1]]}},"dissipation":{"slug":{"inertia_kgm2":18,"damping_kgm2ps":0.18}},
      "integrator":{"method":"rkf78","rel_tol":1e-9}})"), "/attitude");
  CHECK(b.initial.elements->id_over_is == 0.98);
  CHECK(b.torques.gravity_gradient == GravityGradientModel::geopotential);
  CHECK(b.dissipation.slug->inertia_kgm2 == 18);
  CHECK(b.integrator.method == IntegratorMethod::rkf78);
  CHECK_THROWS_WITH(parse_attitude_config(json::parse(R"({"model":"torque_free","q0":[1,0,0,0],"omega0_radps":[0,0,1],"foo":1})"), "/attitude"),
                    Catch::Contains("/attitude/foo"));
  CHECK_THROWS_WITH(parse_attitude_config(json::parse(R"({"model":"torque_free","q0":[2,0,0,0],"omega0_radps":[0,0,1]})"), "/attitude"),
                    Catch::Contains("/attitude/q0"));
  CHECK_THROWS_WITH(parse_attitude_config(json::parse(R"({"model":"spinning"})"), "/attitude"), Catch::Contains("/attitude/model"));
  CHECK_THROWS_WITH(parse_attitude_config(json::parse(R"({"model":"perturbed","q0":[1,0,0,0],"omega0_radps":[0,0,1],
      "torques":{"gravity_gradient":{"model":"geopotential","degree":40}}})"), "/attitude"),
                    Catch::Contains("/attitude/torques/gravity_gradient/degree"));
  CHECK_THROWS_AS(parse_attitude_config(json::parse(R"({"model":"pointing","law":"nadir","boresight_body":[0,0,1],"secondary_body":[0,0,2]})"), "/attitude"),
                  InputError);
}

TEST_CASE("factory: a torque-free 'perturbed' source equals the analytic source", "[attitude]") {
  using nlohmann::json;
  const RigidBody body = RigidBody::from_inertia(Eigen::Vector3d(40, 70, 90).asDiagonal());
  const Epoch t0 = parse_iso8601_utc("2024-01-01T00:00:00Z");
  const auto tf = make_attitude_source(parse_attitude_config(json::parse(R"({"model":"torque_free","q0":[1,0,0,0],"omega0_radps":[0.1,0.02,0.05]})"), "/a"),
                                       body, nullptr, t0, 600, {});
  const auto pe = make_attitude_source(parse_attitude_config(json::parse(R"({"model":"perturbed","q0":[1,0,0,0],"omega0_radps":[0.1,0.02,0.05],
      "integrator":{"abs_tol":1e-13,"rel_tol":1e-13}})"), "/a"), body, nullptr, t0, 600, {});
  for (double t : {0.0, 17.3, 333.3, 600.0}) CHECK(attitude_angle_rad(tf->at(t0 + t).q_BN, pe->at(t0 + t).q_BN) < 1e-9);
  // SRP without facets is a clear error.
  CHECK_THROWS_WITH(make_attitude_source(parse_attitude_config(json::parse(R"({"model":"perturbed","q0":[1,0,0,0],"omega0_radps":[0,0,0.1],
      "torques":{"srp":{}}})"), "/a"), body, nullptr, t0, 60, {}), Catch::Contains("facets"));
}

TEST_CASE("sources evaluate identically from several threads", "[attitude]") {
  using nlohmann::json;
  const RigidBody body = RigidBody::from_inertia(Eigen::Vector3d(40, 70, 90).asDiagonal());
  const Epoch t0 = parse_iso8601_utc("2024-01-01T00:00:00Z");
  const auto tf = make_attitude_source(parse_attitude_config(json::parse(R"({"model":"torque_free","q0":[1,0,0,0],"omega0_radps":[0.1,0.02,0.05]})"), "/a"),
                                       body, nullptr, t0, 600, {});
  const auto pe = make_attitude_source(parse_attitude_config(json::parse(R"({"model":"perturbed","q0":[1,0,0,0],"omega0_radps":[0.1,0.02,0.05]})"), "/a"),
                                       body, nullptr, t0, 600, {});
  const int n = 4000;
  std::vector<double> serial(2 * n), parallel(2 * n);
  for (int i = 0; i < n; ++i) {
    serial[i] = tf->at(t0 + 0.15 * i).q_BN.w();
    serial[n + i] = pe->at(t0 + 0.15 * i).q_BN.w();
  }
  std::vector<std::thread> pool;
  for (int th = 0; th < 4; ++th)
    pool.emplace_back([&, th] {
      for (int i = th; i < n; i += 4) {
        parallel[i] = tf->at(t0 + 0.15 * i).q_BN.w();
        parallel[n + i] = pe->at(t0 + 0.15 * i).q_BN.w();
      }
    });
  for (auto& t : pool) t.join();
  CHECK(serial == parallel);  // bitwise: const evaluation has no shared mutable state
}
