#include "renderer/model/articulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dynamics/core/constants.hpp"
#include "dynamics/core/error.hpp"

namespace glint::render {

const std::vector<std::string>& articulation_law_names() {
  static const std::vector<std::string> names{"fixed", "sun_tracking", "table"};
  return names;
}

std::string_view to_string(ArticulationLaw law) { return articulation_law_names()[static_cast<std::size_t>(law)]; }

namespace {

constexpr double kDeg = kPi / 180.0;

std::string deg_text(double rad) {
  std::ostringstream os;
  os.precision(10);
  os << rad / kDeg;
  return os.str();
}

Eigen::Isometry3d parent_from_child(const Model& model, const Part& part, const JointAngles& q) {
  if (part.joint < 0) return part.parent_from_part_rest;
  const Joint& j = model.joints[part.joint];
  Eigen::Isometry3d hinge = Eigen::Isometry3d::Identity();
  hinge.linear() = Eigen::AngleAxisd(q[part.joint], j.axis_parent).toRotationMatrix();
  hinge.translation() = j.origin_parent_m - hinge.linear() * j.origin_parent_m;
  return hinge * part.parent_from_part_rest;
}

// Placement without limit checks (used while a law searches for its angle).
Pose place(const Model& model, const JointAngles& q) {
  Pose pose;
  pose.body_from_part.reserve(model.parts.size());
  for (const Part& part : model.parts) {
    Eigen::Isometry3d local = parent_from_child(model, part, q);
    pose.body_from_part.push_back(part.parent < 0 ? local : pose.body_from_part[part.parent] * local);
  }
  return pose;
}

void check_count(const Model& model, const JointAngles& q) {
  if (q.size() != model.joints.size())
    throw InputError(ErrorCode::invalid_value, "joint angles",
                     "model '" + model.name + "' has " + std::to_string(model.joints.size()) + " joints, " +
                         std::to_string(q.size()) + " angles given");
}

void check_limits(const Model& model, const JointAngles& q) {
  check_count(model, q);
  for (size_t i = 0; i < q.size(); ++i) {
    const Joint& j = model.joints[i];
    if (!std::isfinite(q[i]) || q[i] < j.min_rad - 1e-12 || q[i] > j.max_rad + 1e-12)
      throw InputError(ErrorCode::out_of_range, j.name,
                       "angle " + deg_text(q[i]) + " deg is outside the joint's limits [" + deg_text(j.min_rad) + ", " +
                           deg_text(j.max_rad) + "] deg");
  }
}

}  // namespace

JointAngles default_angles(const Model& model) {
  JointAngles q;
  for (const auto& j : model.joints) q.push_back(j.default_rad);
  return q;
}

Pose pose_model(const Model& model, const JointAngles& angles_rad) {
  if (angles_rad.empty() && !model.joints.empty()) return pose_model(model, default_angles(model));
  check_limits(model, angles_rad);
  return place(model, angles_rad);
}

double sun_tracking_angle(const Model& model, int joint, const JointAngles& angles_rad, const Eigen::Vector3d& sun_dir_body) {
  check_count(model, angles_rad);
  if (joint < 0 || joint >= int(model.joints.size())) throw InputError(ErrorCode::invalid_value, "joint", "no joint " + std::to_string(joint));
  const double n = sun_dir_body.norm();
  if (!(n > 0.0) || !std::isfinite(n)) throw InputError(ErrorCode::invalid_value, "sun_dir_body", "Sun direction must be a non-zero finite vector");
  const Joint& j = model.joints[joint];
  const Part& child = model.parts[j.child_part];
  const Pose pose = place(model, angles_rad);
  Eigen::Matrix3d body_from_parent = Eigen::Matrix3d::Identity();
  if (child.parent >= 0) body_from_parent = pose.body_from_part[child.parent].linear();
  const Eigen::Vector3d s = body_from_parent.transpose() * (sun_dir_body / n);  // parent frame
  // Normal at angle q: v_par + cos q v_perp + sin q (a x v); s . n(q) = c0 + A cos q + B sin q.
  const Eigen::Vector3d& a = j.axis_parent;
  const Eigen::Vector3d v = child.parent_from_part_rest.linear() * j.sun_side_normal_child;
  const Eigen::Vector3d v_perp = v - a * a.dot(v);
  const double A = s.dot(v_perp), B = s.dot(a.cross(v));
  if (std::hypot(A, B) < 1e-12) return angles_rad[joint];  // Sun along the hinge: every angle is equally lit
  const double best = std::atan2(B, A);
  // The optimum inside the limits: best + 2 pi k if it fits, else the limit closest to it in angle.
  double k = std::ceil((j.min_rad - best) / (2 * kPi));
  double cand = best + 2 * kPi * k;
  if (cand <= j.max_rad + 1e-12) return std::min(cand, j.max_rad);
  auto gap = [&](double q) { return std::abs(std::remainder(q - best, 2 * kPi)); };
  return gap(j.min_rad) <= gap(j.max_rad) ? j.min_rad : j.max_rad;
}

JointAngles articulate(const Model& model, const JointAngles& angles_rad, double t_s, const Eigen::Vector3d& sun_dir_body) {
  check_count(model, angles_rad);
  JointAngles q = angles_rad;
  for (const Part& part : model.parts) {  // parents precede children
    if (part.joint < 0) continue;
    const Joint& j = model.joints[part.joint];
    switch (j.law) {
      case ArticulationLaw::fixed:
        break;
      case ArticulationLaw::sun_tracking:
        q[part.joint] = sun_tracking_angle(model, part.joint, q, sun_dir_body);
        break;
      case ArticulationLaw::table: {
        const auto& t = j.table_time_s;
        if (!(t_s >= t.front() && t_s <= t.back()))
          throw InputError(ErrorCode::out_of_range, j.name,
                           "time " + std::to_string(t_s) + " s is outside the joint's angle table [" + std::to_string(t.front()) +
                               ", " + std::to_string(t.back()) + "] s");
        size_t i = size_t(std::upper_bound(t.begin(), t.end(), t_s) - t.begin());
        i = std::clamp<size_t>(i, 1, t.size() - 1);
        const double w = (t_s - t[i - 1]) / (t[i] - t[i - 1]);
        q[part.joint] = (1 - w) * j.table_rad[i - 1] + w * j.table_rad[i];
        break;
      }
    }
  }
  check_limits(model, q);
  return q;
}

JointAngles parse_joint_angles(const Model& model, const std::string& text, const std::string& flag) {
  JointAngles q = default_angles(model);
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(ErrorCode::invalid_value, flag, "expected joint=deg, found '" + item + "'");
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    int ji = -1;
    for (size_t i = 0; i < model.joints.size(); ++i)
      if (model.joints[i].name == name) ji = int(i);
    if (ji < 0) {
      std::string names;
      for (const auto& j : model.joints) names += (names.empty() ? "" : ", ") + j.name;
      throw InputError(ErrorCode::unknown_joint, flag, "model '" + model.name + "' has no joint '" + name + "' (joints: " +
                                                  (names.empty() ? "none" : names) + ")");
    }
    char* end = nullptr;
    const double deg = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(deg))
      throw InputError(ErrorCode::invalid_value, flag, "joint '" + name + "': expected an angle in degrees, found '" + value + "'");
    q[ji] = deg * kDeg;
  }
  try {
    check_limits(model, q);
  } catch (const InputError& e) {
    throw InputError(e.code(), flag, "joint " + e.where() + ": " + e.message());
  }
  return q;
}

}  // namespace glint::render
