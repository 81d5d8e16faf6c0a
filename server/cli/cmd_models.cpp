// `glint models`: the model catalogue. `glint models` lists every model and preset;
// `glint models show NAME [--angles joint=deg,...]` prints parts, joints, materials and the
// mass properties (principal inertias and axes) at those joint angles.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "dynamics/core/constants.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/model/facets.hpp"
#include "renderer/model/load_model.hpp"
#include "renderer/model/mass_properties.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"
#include "server/output/model_summary.hpp"

namespace glint::cli {

namespace {

using nlohmann::json;
using namespace glint::render;
constexpr double kDeg = kPi / 180.0;

struct ModelsOptions {
  std::string format = "text";
  std::string name;
  std::string angles;
  std::string show_format = "text";
};

std::string models_dir(const GlobalOptions& g) { return assets_dir(g) + "/models"; }



void run_list(const GlobalOptions& g, const ModelsOptions& o) {
  const auto list = list_models(models_dir(g));
  if (o.format == "json") {
    json a = json::array();
    for (const auto& s : list)
      a.push_back({{"name", s.name}, {"model", s.model}, {"preset", s.is_preset}, {"description", s.description}});
    std::cout << a.dump(2) << "\n";
    return;
  }
  if (o.format == "csv") {
    std::cout << "name,model,preset,description\n";
    for (const auto& s : list)
      std::cout << s.name << "," << s.model << "," << (s.is_preset ? "true" : "false") << ",\"" << s.description << "\"\n";
    return;
  }
  for (const auto& s : list) {
    std::string kind = s.is_preset ? "preset of " + s.model : "model";
    std::printf("%-14s %-18s %s\n", s.name.c_str(), kind.c_str(), s.description.c_str());
  }
}

void print_vec(const char* label, const Eigen::Vector3d& v, const char* unit) {
  std::printf("  %-22s [%.6g, %.6g, %.6g] %s\n", label, v.x(), v.y(), v.z(), unit);
}

void run_show(const GlobalOptions& g, const ModelsOptions& o) {
  Model m = load_model(models_dir(g), o.name);
  JointAngles q = o.angles.empty() ? default_angles(m) : parse_joint_angles(m, o.angles, "--angles");
  if (o.show_format == "json") {
    std::cout << server::model_summary_json(m, q).dump(2) << "\n";
    return;
  }
  const MassState ms = mass_properties_at(m, q);
  std::printf("%s%s: %s\n", m.name.c_str(), m.preset.empty() ? "" : (" (preset " + m.preset + ")").c_str(), m.description.c_str());
  std::printf("source: %s\n\nparts:\n", m.source_dir.c_str());
  for (const auto& p : m.parts) {
    std::string mats;
    std::vector<bool> used(m.materials.size(), false);
    for (auto t : p.mesh.material_of_triangle) used[t] = true;
    for (size_t i = 0; i < used.size(); ++i)
      if (used[i]) mats += (mats.empty() ? "" : ", ") + m.materials[i];
    std::printf("  %-14s parent %-12s joint %-16s %6zu triangles  %s  [%s]\n", p.name.c_str(),
                p.parent < 0 ? "-" : m.parts[p.parent].name.c_str(), p.joint < 0 ? "-" : m.joints[p.joint].name.c_str(),
                p.mesh.triangles.size(), p.closed ? "closed" : "open  ", mats.c_str());
  }
  std::printf("\njoints:\n");
  if (m.joints.empty()) std::printf("  (none)\n");
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const Joint& j = m.joints[i];
    std::printf("  %-16s child %-12s axis [%g, %g, %g] through [%g, %g, %g] m  limits [%g, %g] deg  law %s  angle %g deg (default %g)\n",
                j.name.c_str(), m.parts[j.child_part].name.c_str(), j.axis_parent.x(), j.axis_parent.y(), j.axis_parent.z(),
                j.origin_parent_m.x(), j.origin_parent_m.y(), j.origin_parent_m.z(), j.min_rad / kDeg, j.max_rad / kDeg,
                std::string(to_string(j.law)).c_str(), q[i] / kDeg, j.default_rad / kDeg);
  }
  std::printf("\nmaterials (solar-torque rho, s):\n");
  for (size_t i = 0; i < m.materials.size(); ++i)
    std::printf("  %-18s rho %.2f  s %.2f\n", m.materials[i].c_str(), m.optical[i].albedo, m.optical[i].specular_fraction);
  double area = 0;
  for (const auto& f : m.facets) area += f.area_m2;
  std::printf("\nfacets: %zu (total area %.3f m^2)\n", m.facets.size(), area);
  std::printf("\nmass properties at these joint angles:\n");
  std::printf("  %-22s %.6g kg\n", "mass", ms.mass_kg);
  print_vec("centre of mass (B)", ms.com_body_m, "m");
  for (int r = 0; r < 3; ++r)
    std::printf("  %-22s [%12.4f %12.4f %12.4f] kg m^2\n", r == 0 ? "inertia about com (B)" : "", ms.inertia_body_kgm2(r, 0),
                ms.inertia_body_kgm2(r, 1), ms.inertia_body_kgm2(r, 2));
  std::printf("  %-22s %.4f, %.4f, %.4f kg m^2\n", "principal inertias", ms.principal_kgm2(0), ms.principal_kgm2(1), ms.principal_kgm2(2));
  for (int c = 0; c < 3; ++c) {
    std::string label = "principal axis " + std::to_string(c + 1) + " (B)";
    std::printf("  %-22s [%.4f, %.4f, %.4f]\n", label.c_str(), ms.body_from_principal(0, c), ms.body_from_principal(1, c),
                ms.body_from_principal(2, c));
  }
  if (m.mass.has_magnetic_tensor) {
    const auto& M = m.mass.magnetic_tensor_body;
    std::printf("  %-22s diag [%g, %g, %g] kg^-1 m^2 s^3 A^2\n", "magnetic tensor", M(0, 0), M(1, 1), M(2, 2));
  }
  if (!m.presets.empty()) {
    std::printf("\npresets:\n");
    for (const auto& [name, angles] : m.presets) {
      std::string a;
      for (const auto& [jn, rad] : angles) a += (a.empty() ? "" : ", ") + jn + "=" + std::to_string(int(std::lround(rad / kDeg)));
      std::printf("  %-10s %s (%s)\n", name.c_str(), m.preset_descriptions.at(name).c_str(), a.c_str());
    }
  }
}

}  // namespace

Command add_models_command(CLI::App& app, const GlobalOptions& global) {
  auto opts = std::make_shared<ModelsOptions>();
  CLI::App* sub = app.add_subcommand("models", "List the spacecraft models and presets; `models show NAME` for details");
  sub->add_option("--format", opts->format, "Output format")->check(CLI::IsMember({"text", "csv", "json"}))->capture_default_str();
  CLI::App* show = sub->add_subcommand("show", "Parts, joints, materials and mass properties of one model or preset");
  show->add_option("name", opts->name, "Model or preset name (see `glint models`)")->required();
  show->add_option("--angles", opts->angles, "Joint angles, e.g. theta_sa=17,theta_tt=-60 (degrees; others at their defaults)");
  show->add_option("--format", opts->show_format, "Output format")->check(CLI::IsMember({"text", "json"}))->capture_default_str();
  return {sub, [opts, show, &global]() {
            if (show->parsed())
              run_show(global, *opts);
            else
              run_list(global, *opts);
          }};
}

}  // namespace glint::cli
