#include "server/pipeline/scenario_objects.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/core/error.hpp"
#include "dynamics/orbit/tle.hpp"
#include "renderer/model/load_model.hpp"

namespace glint::server {
namespace {

void apply_articulation(render::Model& model, const std::string& joint_name, const ArticulationSpec& spec) {
  const std::string where = "/object/articulation/" + joint_name;
  int j = -1;
  for (std::size_t i = 0; i < model.joints.size(); ++i)
    if (model.joints[i].name == joint_name) j = static_cast<int>(i);
  if (j < 0) {
    std::string known;
    for (const auto& jt : model.joints) known += (known.empty() ? "" : ", ") + jt.name;
    throw InputError(ErrorCode::unknown_joint, where, "model " + model.name + " has no joint '" + joint_name + "'; its joints: " + (known.empty() ? "none" : known));
  }
  render::Joint& joint = model.joints[j];
  auto check = [&](double a, const std::string& ptr) {
    if (a < joint.min_rad - 1e-12 || a > joint.max_rad + 1e-12)
      throw InputError(ErrorCode::out_of_range, ptr, "angle " + std::to_string(a * 180 / M_PI) + " deg is outside the joint's limits [" +
                                               std::to_string(joint.min_rad * 180 / M_PI) + ", " + std::to_string(joint.max_rad * 180 / M_PI) + "] deg");
  };
  switch (spec.law) {
    case ArticulationSpec::Law::fixed:
      check(spec.angle_rad, where + "/angle_deg");
      joint.law = render::ArticulationLaw::fixed;
      joint.default_rad = spec.angle_rad;
      break;
    case ArticulationSpec::Law::sun_tracking:
      joint.law = render::ArticulationLaw::sun_tracking;
      break;
    case ArticulationSpec::Law::table:
      for (std::size_t i = 0; i < spec.table_angle_rad.size(); ++i) check(spec.table_angle_rad[i], where + "/angle_deg/" + std::to_string(i));
      joint.law = render::ArticulationLaw::table;
      joint.table_time_s = spec.table_t_s;
      joint.table_rad = spec.table_angle_rad;
      break;
  }
}

void apply_material(render::Model& model, const std::string& part_name, const std::string& material) {
  auto part = std::find_if(model.parts.begin(), model.parts.end(), [&](const render::Part& p) { return p.name == part_name; });
  if (part == model.parts.end()) {
    std::string known;
    for (const auto& p : model.parts) known += (known.empty() ? "" : ", ") + p.name;
    throw InputError(ErrorCode::unknown_part, "/object/materials/" + part_name, "model " + model.name + " has no part '" + part_name + "'; its parts: " + known);
  }
  auto it = std::find(model.materials.begin(), model.materials.end(), material);
  std::uint16_t index = static_cast<std::uint16_t>(it - model.materials.begin());
  if (it == model.materials.end()) model.materials.push_back(material);
  std::fill(part->mesh.material_of_triangle.begin(), part->mesh.material_of_triangle.end(), index);
}

}  // namespace

render::Model load_configured_model(const ObjectSpec& object, const std::string& assets_dir) {
  render::Model model;
  try {
    model = render::load_model(assets_dir + "/models", object.model);
  } catch (const InputError& e) {
    throw InputError(e.code(), "/object/model", e.message());
  }
  for (const auto& [joint, spec] : object.articulation) apply_articulation(model, joint, spec);
  for (const auto& [part, material] : object.material_overrides) apply_material(model, part, material);
  return model;
}

render::MaterialLibrary load_materials_for(const render::Model& model, const ObjectSpec& object, const std::string& assets_dir) {
  render::MaterialLibrary all = render::MaterialLibrary::load_directory(assets_dir + "/materials");
  for (const auto& [part, material] : object.material_overrides)
    all.get(material, "/object/materials/" + part);  // an override names its own field
  render::MaterialLibrary used;
  for (const auto& name : model.materials) used.add(all.get(name, "model " + model.name + " material"));
  return used;
}

render::RenderSettings render_settings(const RenderSpec& spec) {
  render::RenderSettings s;
  s.bands = spec.bands;
  s.spp = spec.spp;
  s.target_rel_noise = spec.target_rel_noise;
  s.max_spp = spec.max_spp;
  s.max_depth = spec.max_depth;
  s.resolution = spec.resolution;
  s.seed = spec.seed;
  s.earthshine = spec.earthshine;
  s.earth_albedo = spec.earth_albedo;
  return s;
}

std::unique_ptr<render::RenderEngine> make_engine(const render::Model& model, const render::MaterialLibrary& materials,
                                                  const RenderSpec& spec, int threads) {
  (void)threads;  // the engine parallelises with TBB; callers bound it with tbb::global_control
  return render::make_path_tracer(model, materials, render_settings(spec));
}

std::shared_ptr<const OrbitPropagator> make_orbit(const OrbitSpec& orbit) {
  if (orbit.kind == OrbitSpec::Kind::tle) return make_orbit_from_tle(parse_tle(orbit.tle_lines));
  return make_orbit_from_state(orbit.state_epoch, StateGcrs{orbit.r_gcrs_m, orbit.v_gcrs_mps});
}

Site make_site(const ObserverSpec& observer, const std::string& assets_dir) {
  if (observer.site) return find_site(assets_dir, *observer.site);
  return Site::from_degrees("custom", observer.lat_deg, observer.lon_deg, observer.alt_m, "/observer");
}

int choose_exposure_samples(const TimeSpec& time, double spin_rate_radps) {
  if (time.exposure_s <= 0.0) return 1;
  if (time.exposure_samples > 0) return time.exposure_samples;
  const double step_rad = 2.0 * M_PI / 180.0;
  double n = std::ceil(spin_rate_radps * time.exposure_s / step_rad);
  return static_cast<int>(std::min(256.0, std::max(4.0, n)));
}

}  // namespace glint::server
