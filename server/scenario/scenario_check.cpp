#include "server/scenario/scenario_check.hpp"

#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/orbit/orbit_propagator.hpp"
#include "dynamics/orbit/tle.hpp"
#include "dynamics/site/site.hpp"
#include "renderer/integrator/make_render_engine.hpp"
#include "renderer/photometry/band.hpp"
#include "server/pipeline/scenario_objects.hpp"

namespace glint::server {
namespace {

// Re-raises an error from a layer with the scenario's JSON pointer in front, keeping its code.
[[noreturn]] void rethrow_at(const InputError& e, const std::string& pointer) {
  std::string where = e.where().empty() ? pointer : pointer + " (" + e.where() + ")";
  throw InputError(e.code(), where, e.message());
}

std::shared_ptr<const OrbitPropagator> check_orbit(const OrbitSpec& orbit) {
  if (orbit.kind != OrbitSpec::Kind::tle) return make_orbit(orbit);
  try {
    Tle tle = parse_tle(orbit.tle_lines);
    return make_orbit_from_tle(tle);  // SGP4 initialisation rejects impossible elements
  } catch (const InputError& e) {
    rethrow_at(e, "/orbit/tle");
  } catch (const ComputeError& e) {
    throw InputError(ErrorCode::invalid_tle, "/orbit/tle", std::string("SGP4 cannot initialise these elements: ") + e.what());
  }
}

Site check_observer(const ObserverSpec& obs, const std::string& assets_dir) {
  if (!obs.site) return make_site(obs, assets_dir);  // custom coordinates name their own fields
  try {
    return make_site(obs, assets_dir);
  } catch (const InputError& e) {
    throw InputError(e.code(), "/observer/site", e.message());
  }
}

std::vector<render::Band> check_render(const RenderSpec& render, const std::string& assets_dir) {
  auto all = render::load_bands(assets_dir);
  std::vector<render::Band> bands;
  for (std::size_t i = 0; i < render.bands.size(); ++i)
    bands.push_back(render::find_band(all, render.bands[i], "/render/bands/" + std::to_string(i)));
  try {
    render::validate_engine_settings(render.engine, render);
  } catch (const InputError& e) {
    // The renderer names the settings by their scenario keys ("render.engine" for the engine).
    const std::string key = e.where() == "render.engine" ? "engine" : e.where();
    throw InputError(e.code(), "/render/" + key, e.message());
  }
  return bands;
}

}  // namespace

ObjectReferences check_object_references(const Scenario& scenario, const std::string& assets_dir) {
  ObjectReferences r;
  r.bands = check_render(scenario.render, assets_dir);
  r.model = load_configured_model(scenario.object, assets_dir);                   // model, joints, parts
  r.materials = load_materials_for(r.model, scenario.object, assets_dir);         // every material exists
  return r;
}

CurveReferences check_curve_references(const Scenario& scenario, const std::string& assets_dir) {
  CurveReferences r{check_orbit(scenario.orbit), check_observer(scenario.observer, assets_dir)};
  parse_attitude_config(scenario.attitude.settings, "/attitude");  // its own strict reader
  return r;
}

ScenarioReferences check_scenario_references(const Scenario& scenario, const std::string& assets_dir) {
  // The historical order of the checks (first error reported): orbit, observer, render, object, attitude.
  std::shared_ptr<const OrbitPropagator> orbit = check_orbit(scenario.orbit);
  Site site = check_observer(scenario.observer, assets_dir);
  ObjectReferences object = check_object_references(scenario, assets_dir);
  parse_attitude_config(scenario.attitude.settings, "/attitude");
  return {std::move(object), {std::move(orbit), std::move(site)}};
}

}  // namespace glint::server
