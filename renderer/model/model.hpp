#pragma once
// The articulated spacecraft model shared by the renderer (scene building), the dynamics
// adapters (mass properties, solar-torque facets) and the CLI. Loaded from
// assets/models/<name>/model.json (format: docs/model-format.md). Geometry is in metres in
// each part's own frame; a Pose places every part in the body frame B.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/core/constants.hpp"

namespace glint::render {

struct Mesh {
  std::vector<Eigen::Vector3f> positions;                 ///< [m] part frame
  std::vector<std::array<std::uint32_t, 3>> triangles;    ///< counter-clockwise seen from outside
  std::vector<std::uint16_t> material_of_triangle;        ///< index into Model::materials
  std::vector<Eigen::Vector3f> normals;  ///< optional unit shading normal per vertex, part frame; empty = flat facets
};

/// How a joint's angle is chosen per epoch (docs/model-format.md, "law").
enum class ArticulationLaw {
  fixed,         ///< the angle given (preset, --articulation, or default_rad)
  sun_tracking,  ///< turn sun_side_normal_child toward the Sun about the hinge axis
  table,         ///< linear interpolation in (table_time_s, table_rad)
};
/// "fixed", "sun_tracking", "table": the names of ArticulationLaw in enumerator order (model
/// files, scenarios, `glint models`).
const std::vector<std::string>& articulation_law_names();
std::string_view to_string(ArticulationLaw law);

struct Joint {
  std::string name;
  int child_part = -1;              ///< index into Model::parts moved by this joint
  Eigen::Vector3d axis_parent;      ///< unit hinge axis, parent part frame
  Eigen::Vector3d origin_parent_m;  ///< [m] a point on the hinge axis, parent part frame
  double default_rad = 0.0;         ///< [rad]
  double min_rad = -kPi, max_rad = kPi;  ///< [rad] limits (inclusive)
  /// Unit normal (child part frame) that a Sun-tracking law turns toward the Sun.
  Eigen::Vector3d sun_side_normal_child = Eigen::Vector3d::UnitZ();
  ArticulationLaw law = ArticulationLaw::fixed;
  std::vector<double> table_time_s;  ///< [s] since the scenario start, strictly increasing (law == table)
  std::vector<double> table_rad;     ///< [rad] angle at each table_time_s
};

struct Part {
  std::string name;
  int parent = -1;                          ///< -1: attached to the body frame
  int joint = -1;                           ///< joint that moves this part, -1 if rigid
  Eigen::Isometry3d parent_from_part_rest = Eigen::Isometry3d::Identity();  ///< placement at joint angle 0
  Mesh mesh;
  bool closed = true;  ///< mesh must be watertight (false: an open, one-sided surface such as a plate)
};

/// Mass properties of a rigid part (used to update the inertia when joints move).
struct PartMass {
  int part = -1;
  double mass_kg = 0.0;
  Eigen::Vector3d com_part_m = Eigen::Vector3d::Zero();    ///< [m] part frame
  Eigen::Matrix3d inertia_com_part = Eigen::Matrix3d::Zero();  ///< [kg m^2] about own com, part frame
};

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d com_body_m = Eigen::Vector3d::Zero();       ///< [m] body frame, joints at reference_rad
  Eigen::Matrix3d inertia_body_kgm2 = Eigen::Matrix3d::Zero(); ///< [kg m^2] about com, B axes, joints at reference_rad
  std::vector<PartMass> moving_parts;  ///< parts whose inertia is re-placed when their joint moves
  /// [rad] joint angles at which com_body_m and inertia_body_kgm2 hold (empty: all 0).
  std::vector<double> reference_rad;
  /// Eddy-current magnetic tensor M (Sagnieres & Sharf 2018 eq. 28) [kg^-1 m^2 s^3 A^2], B axes.
  bool has_magnetic_tensor = false;
  Eigen::Matrix3d magnetic_tensor_body = Eigen::Matrix3d::Zero();
};

/// Solar-torque optical properties of one material (thesis Table 2.2).
struct Optical {
  double albedo = 0.0;             ///< rho
  double specular_fraction = 0.0;  ///< s
};

/// A flat facet for solar-radiation torques (thesis 2.36–2.37).
struct Facet {
  int part = -1;
  Eigen::Vector3d normal_part;       ///< unit outward normal, part frame
  Eigen::Vector3d centroid_part_m;   ///< [m] part frame
  double area_m2 = 0.0;
  double albedo = 0.0;               ///< ρ: total reflectance
  double specular_fraction = 0.0;    ///< s: specular share of ρ
};

struct Model {
  std::string name;
  std::string description;
  std::vector<std::string> materials;   ///< material names, resolved by the material library
  std::vector<Part> parts;              ///< parents precede children
  std::vector<Joint> joints;
  MassProperties mass;
  std::vector<Facet> facets;
  std::map<std::string, std::map<std::string, double>> presets;  ///< preset -> joint -> [rad]
  std::string source_dir;               ///< folder the descriptor came from
  std::vector<Optical> optical;         ///< per entry of `materials`: rho and s for solar torques
  std::map<std::string, std::string> preset_descriptions;  ///< preset -> one line
  std::string preset;                   ///< preset applied as default angles ("" if none)
};

/// Mass properties at one set of joint angles.
struct MassState {
  double mass_kg = 0.0;
  Eigen::Vector3d com_body_m = Eigen::Vector3d::Zero();         ///< [m] B
  Eigen::Matrix3d inertia_body_kgm2 = Eigen::Matrix3d::Zero();  ///< [kg m^2] about com, B axes
  Eigen::Vector3d principal_kgm2 = Eigen::Vector3d::Zero();     ///< ascending
  Eigen::Matrix3d body_from_principal = Eigen::Matrix3d::Identity();  ///< columns: principal axes in B (right-handed)
};

/// One line of `glint models`: a model or one of its presets.
struct ModelSummary {
  std::string name;         ///< what load_model accepts: model folder name or preset name
  std::string model;        ///< model folder name
  std::string description;  ///< one line
  bool is_preset = false;
};

/// Joint angles by joint index [rad].
using JointAngles = std::vector<double>;

/// Where every part is in the body frame for one set of joint angles.
struct Pose {
  std::vector<Eigen::Isometry3d> body_from_part;
};

}  // namespace glint::render
