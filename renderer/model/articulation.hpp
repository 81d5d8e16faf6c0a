#pragma once
// Joint angles -> part placements, and the articulation laws (fixed, Sun tracking, table).
//
// A joint turns its child part about the hinge (unit axis a and point o in the parent part's
// frame) by angle q, right-handed about a:
//   parent_from_child(q) = T(o) * R(a, q) * T(-o) * parent_from_part_rest.
#include <Eigen/Core>

#include "renderer/model/model.hpp"

namespace glint::render {

/// The default angle of every joint (after a preset, if one was applied) [rad].
JointAngles default_angles(const Model& model);

/// Places every part in the body frame: the one pose builder (renderer, mass properties,
/// facets, CLI, tests). Empty `angles_rad` = default_angles(model). Throws InputError (where =
/// the joint name) if an angle is outside its joint's limits, or if the count of angles is
/// wrong; never clamps.
Pose pose_model(const Model& model, const JointAngles& angles_rad = {});

/// The angle of `joint` in its limits that turns its sun-side normal closest to the Sun
/// (maximising cos of the incidence angle), with the other joints at `angles_rad` (its
/// ancestors place the hinge). If the Sun lies along the hinge axis every angle is equally
/// good and the current angle is kept. sun_dir_body need not be unit; zero is an InputError.
double sun_tracking_angle(const Model& model, int joint, const JointAngles& angles_rad,
                          const Eigen::Vector3d& sun_dir_body);

/// Applies each joint's law at time t_s [s since the scenario start]: `fixed` keeps the
/// angle in `angles_rad`, `sun_tracking` uses sun_tracking_angle, `table` interpolates
/// linearly (InputError if t_s is outside the table). Parents are resolved before children.
JointAngles articulate(const Model& model, const JointAngles& angles_rad, double t_s,
                       const Eigen::Vector3d& sun_dir_body);

/// Parses "joint=deg,joint=deg" (CLI --angles / --articulation) over default_angles(model).
/// InputError (where = `flag`) for an unknown joint, a bad number or an out-of-limit angle.
JointAngles parse_joint_angles(const Model& model, const std::string& text, const std::string& flag);

}  // namespace glint::render
