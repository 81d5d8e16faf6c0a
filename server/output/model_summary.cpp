#include "server/output/model_summary.hpp"

#include <cmath>

#include "renderer/model/articulation.hpp"
#include "renderer/model/facets.hpp"
#include "renderer/model/mass_properties.hpp"

namespace glint::server {

namespace {
using nlohmann::json;
using namespace glint::render;
constexpr double kDeg = M_PI / 180.0;

json vec_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json mat_json(const Eigen::Matrix3d& m) {
  json a = json::array();
  for (int i = 0; i < 3; ++i) a.push_back(json::array({m(i, 0), m(i, 1), m(i, 2)}));
  return a;
}

}  // namespace

json model_summary_json(const Model& m, const JointAngles& q) {
  const MassState ms = mass_properties_at(m, q);
  json j;
  j["name"] = m.name;
  j["preset"] = m.preset;
  j["description"] = m.description;
  for (const auto& p : m.parts) {
    std::vector<std::string> mats;
    std::vector<bool> used(m.materials.size(), false);
    for (auto t : p.mesh.material_of_triangle) used[t] = true;
    for (size_t i = 0; i < used.size(); ++i)
      if (used[i]) mats.push_back(m.materials[i]);
    j["parts"].push_back({{"name", p.name},
                          {"parent", p.parent < 0 ? "" : m.parts[p.parent].name},
                          {"joint", p.joint < 0 ? "" : m.joints[p.joint].name},
                          {"triangles", p.mesh.triangles.size()},
                          {"closed", p.closed},
                          {"materials", mats}});
  }
  j["joints"] = json::array();
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const Joint& jt = m.joints[i];
    j["joints"].push_back({{"name", jt.name},
                           {"child", m.parts[jt.child_part].name},
                           {"axis_parent", vec_json(jt.axis_parent)},
                           {"origin_parent_m", vec_json(jt.origin_parent_m)},
                           {"limits_deg", {jt.min_rad / kDeg, jt.max_rad / kDeg}},
                           {"default_deg", jt.default_rad / kDeg},
                           {"angle_deg", q[i] / kDeg},
                           {"law", std::string(to_string(jt.law))},
                           {"sun_side_normal_child", vec_json(jt.sun_side_normal_child)}});
  }
  for (size_t i = 0; i < m.materials.size(); ++i)
    j["materials"].push_back({{"name", m.materials[i]}, {"rho", m.optical[i].albedo}, {"s", m.optical[i].specular_fraction}});
  double area = 0;
  for (const auto& f : m.facets) area += f.area_m2;
  j["facets"] = {{"count", m.facets.size()}, {"area_m2", area}};
  j["mass"] = {{"mass_kg", ms.mass_kg},
               {"com_body_m", vec_json(ms.com_body_m)},
               {"inertia_body_kgm2", mat_json(ms.inertia_body_kgm2)},
               {"principal_kgm2", vec_json(ms.principal_kgm2)},
               {"principal_axes_body", mat_json(ms.body_from_principal.transpose())}};  // rows = axes
  if (m.mass.has_magnetic_tensor) j["mass"]["magnetic_tensor"] = mat_json(m.mass.magnetic_tensor_body);
  j["presets"] = json::object();
  for (const auto& [name, angles] : m.presets) {
    json a = json::object();
    for (const auto& [jn, rad] : angles) a[jn] = rad / kDeg;
    j["presets"][name] = {{"description", m.preset_descriptions.at(name)}, {"angles_deg", a}};
  }
  return j;
}

}  // namespace glint::server
