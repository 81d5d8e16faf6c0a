// Joints: limits enforced (never clamped), the GOES angle conventions of thesis 2.4, rigid
// motion, and Sun tracking against a brute-force scan of the illumination cos(incidence).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dynamics/core/error.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/model/facets.hpp"
#include "renderer/model/load_model.hpp"

using namespace glint::render;

static const std::string kModels = std::string(GLINT_ASSETS_DIR) + "/models";
static constexpr double kDeg = M_PI / 180.0;

static Eigen::Vector3d sun_normal_body(const Model& m, int joint, const JointAngles& q) {
  const Pose pose = pose_model(m, q);
  const Joint& j = m.joints[joint];
  return pose.body_from_part[j.child_part].linear() * j.sun_side_normal_child;
}

TEST_CASE("every joint moves within its limits and rejects angles outside", "[model]") {
  for (const auto& s : list_models(kModels)) {
    if (s.is_preset) continue;
    Model m = load_model(kModels, s.name);
    const JointAngles q0 = default_angles(m);
    REQUIRE_NOTHROW(pose_model(m, q0));
    for (size_t j = 0; j < m.joints.size(); ++j) {
      INFO(s.name << " joint " << m.joints[j].name);
      JointAngles q = q0;
      q[j] = m.joints[j].min_rad;
      CHECK_NOTHROW(pose_model(m, q));
      q[j] = m.joints[j].max_rad;
      CHECK_NOTHROW(pose_model(m, q));
      q[j] = m.joints[j].max_rad + 0.5 * kDeg;
      try {
        pose_model(m, q);
        FAIL("out-of-limit angle accepted");
      } catch (const glint::InputError& e) {
        CHECK(e.where() == m.joints[j].name);
        CHECK(e.code() == glint::ErrorCode::out_of_range);
      }
      q[j] = m.joints[j].min_rad - 0.5 * kDeg;
      CHECK_THROWS_AS(pose_model(m, q), glint::InputError);
    }
  }
}

TEST_CASE("GOES conventions: theta_sa about -b3 from +b2, trim tab positive toward the sun side", "[model]") {
  Model m = load_model(kModels, "goes");
  const int sa = find_joint(m, "theta_sa"), tt = find_joint(m, "theta_tt");
  JointAngles q = default_angles(m);
  q[sa] = 0;
  CHECK((sun_normal_body(m, sa, q) - Eigen::Vector3d::UnitY()).norm() < 1e-12);
  // +90 deg about -b3 turns +b2 into +b1.
  q[sa] = 90 * kDeg;
  CHECK((sun_normal_body(m, sa, q) - Eigen::Vector3d::UnitX()).norm() < 1e-12);
  q[sa] = 17 * kDeg;
  const Eigen::Vector3d n17 = sun_normal_body(m, sa, q);
  CHECK(n17.x() == Approx(std::sin(17 * kDeg)));
  CHECK(n17.y() == Approx(std::cos(17 * kDeg)));
  // Trim tab: 0 lies in the array plane; positive swings the tab toward the array sun side.
  q[sa] = 0;
  const int tab = find_part(m, "trim_tab");
  auto tab_centre = [&](double deg) {
    JointAngles qq = q;
    qq[tt] = deg * kDeg;
    const Pose p = pose_model(m, qq);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& v : m.parts[tab].mesh.positions) c += p.body_from_part[tab] * v.cast<double>();
    return Eigen::Vector3d(c / double(m.parts[tab].mesh.positions.size()));
  };
  CHECK(std::abs(tab_centre(0).y()) < 1e-6);
  CHECK(tab_centre(30).y() > 0.3);
  CHECK(tab_centre(-60).y() < -0.6);
  // Presets of thesis Table 2.1
  Model g9 = load_model(kModels, "goes9");
  CHECK(g9.preset == "goes9");
  CHECK(default_angles(g9)[sa] == Approx(156 * kDeg));
  CHECK(default_angles(g9)[tt] == Approx(-67 * kDeg));
}

TEST_CASE("articulation is rigid: distances to the hinge are preserved", "[model]") {
  Model m = load_model(kModels, "goes");
  const int sa = find_joint(m, "theta_sa");
  const Joint& j = m.joints[sa];
  JointAngles q = default_angles(m);
  q[sa] = 0;
  const Pose p0 = pose_model(m, q);
  q[sa] = 123 * kDeg;
  const Pose p1 = pose_model(m, q);
  const Part& arr = m.parts[j.child_part];
  for (const auto& v : arr.mesh.positions) {
    const Eigen::Vector3d a = p0.body_from_part[j.child_part] * v.cast<double>();
    const Eigen::Vector3d b = p1.body_from_part[j.child_part] * v.cast<double>();
    CHECK((a - j.origin_parent_m).norm() == Approx((b - j.origin_parent_m).norm()).epsilon(1e-12));
    CHECK(a.z() == Approx(b.z()).margin(1e-12));  // rotation about b3 keeps z
  }
}

TEST_CASE("Sun tracking maximises illumination (brute-force scan)", "[model]") {
  std::mt19937 rng(12345);
  std::normal_distribution<double> g(0, 1);
  for (const char* name : {"goes", "boxwing"}) {
    Model m = load_model(kModels, name);
    // Make the trim tab track too, so a nested joint (tab on the turning array) is covered.
    for (auto& j : m.joints) j.law = ArticulationLaw::sun_tracking;
    for (int trial = 0; trial < 40; ++trial) {
      Eigen::Vector3d s(g(rng), g(rng), g(rng));
      JointAngles q = default_angles(m);
      q = articulate(m, q, 0.0, s);
      for (size_t ji = 0; ji < m.joints.size(); ++ji) {
        const Joint& j = m.joints[ji];
        double best = -2, best_q = 0;
        JointAngles scan = q;
        for (int k = 0; k <= 7200; ++k) {
          scan[ji] = j.min_rad + (j.max_rad - j.min_rad) * k / 7200.0;
          double c = sun_normal_body(m, int(ji), scan).dot(s.normalized());
          if (c > best) best = c, best_q = scan[ji];
        }
        const double got = sun_normal_body(m, int(ji), q).dot(s.normalized());
        INFO(name << " joint " << j.name << " trial " << trial << " scan best " << best_q / kDeg << " got " << q[ji] / kDeg);
        CHECK(got >= best - 1e-9);              // at least as lit as the best scanned angle
        CHECK(got <= best + 1e-6);              // scan step 0.05 deg: cos gap <= (0.05 deg)^2 / 2
      }
    }
  }
}

TEST_CASE("Sun tracking respects joint limits and the table law interpolates", "[model]") {
  Model m = load_model(kModels, "goes");
  const int tt = find_joint(m, "theta_tt");
  // Sun straight along -b2 + tilt: the unconstrained optimum of the tab is outside [-90, 90]?
  // Sweep: whatever the Sun, the result stays within the limits.
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d s(g(rng), g(rng), g(rng));
    double q = sun_tracking_angle(m, tt, default_angles(m), s);
    CHECK(q >= m.joints[tt].min_rad);
    CHECK(q <= m.joints[tt].max_rad);
  }
  CHECK_THROWS_AS(sun_tracking_angle(m, tt, default_angles(m), Eigen::Vector3d::Zero()), glint::InputError);
  // Sun along the array hinge (-b3): every array angle is equally lit; the angle is kept.
  const int sa = find_joint(m, "theta_sa");
  CHECK(sun_tracking_angle(m, sa, default_angles(m), -Eigen::Vector3d::UnitZ()) == default_angles(m)[sa]);

  Joint& j = m.joints[sa];
  j.law = ArticulationLaw::table;
  j.table_time_s = {0, 100, 200};
  j.table_rad = {0, 90 * kDeg, 180 * kDeg};
  JointAngles q = articulate(m, default_angles(m), 150, Eigen::Vector3d::UnitY());
  CHECK(q[sa] == Approx(135 * kDeg));
  CHECK_THROWS_AS(articulate(m, default_angles(m), 201, Eigen::Vector3d::UnitY()), glint::InputError);
}

TEST_CASE("--angles parsing names the flag and the joint", "[model]") {
  Model m = load_model(kModels, "goes");
  JointAngles q = parse_joint_angles(m, "theta_sa=45,theta_tt=-20", "--angles");
  CHECK(q[find_joint(m, "theta_sa")] == Approx(45 * kDeg));
  CHECK(q[find_joint(m, "theta_tt")] == Approx(-20 * kDeg));
  CHECK_THROWS_WITH(parse_joint_angles(m, "theta_xx=4", "--angles"), Catch::Contains("theta_xx"));
  CHECK_THROWS_WITH(parse_joint_angles(m, "theta_tt=120", "--angles"), Catch::Contains("theta_tt"));
  CHECK_THROWS_WITH(parse_joint_angles(m, "theta_tt=abc", "--angles"), Catch::Contains("--angles"));
}

TEST_CASE("facets_in_body follow the joints", "[model]") {
  Model m = load_model(kModels, "goes8");  // theta_sa = 17 deg
  const auto facets = facets_in_body(m, pose_model(m, default_angles(m)));
  const int array = find_part(m, "solar_array");
  int cells = 0;
  for (const auto& f : facets)
    if (f.part == array && f.albedo == 0.27) {
      ++cells;
      CHECK((f.normal_part - Eigen::Vector3d(std::sin(17 * kDeg), std::cos(17 * kDeg), 0)).norm() < 1e-9);
      // the cell side's centroid stays on the hinge line's plane offset by half the thickness
      CHECK(std::hypot(f.centroid_part_m.x(), f.centroid_part_m.y()) == Approx(0.015).margin(1e-6));
    }
  CHECK(cells == 1);
}

TEST_CASE("facets_about_com: centroids from the centre of mass", "[model]") {
  Model m = load_model(kModels, "goes8");
  const auto b = facets_in_body(m, pose_model(m, default_angles(m)));
  const auto c = facets_about_com(m, default_angles(m));
  REQUIRE(b.size() == c.size());
  for (size_t i = 0; i < b.size(); ++i) {
    CHECK((b[i].centroid_part_m - c[i].centroid_part_m - Eigen::Vector3d(-0.087, -0.046, -0.161)).norm() < 1e-12);
    CHECK(b[i].normal_part == c[i].normal_part);
  }
}
