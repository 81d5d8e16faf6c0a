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

void check_orbit(const OrbitSpec& orbit) {
  if (orbit.kind != OrbitSpec::Kind::tle) return;
  try {
    Tle tle = parse_tle(orbit.tle_lines);
    make_orbit_from_tle(tle);  // SGP4 initialisation rejects impossible elements
  } catch (const InputError& e) {
    rethrow_at(e, "/orbit/tle");
  } catch (const ComputeError& e) {
    throw InputError("invalid_tle", "/orbit/tle", std::string("SGP4 cannot initialise these elements: ") + e.what());
  }
}

void check_observer(const ObserverSpec& obs, const std::string& assets_dir) {
  try {
    if (obs.site) find_site(assets_dir, *obs.site);
  } catch (const InputError& e) {
    throw InputError(e.code(), "/observer/site", e.message());
  }
}

void check_render(const RenderSpec& render, const std::string& assets_dir) {
  auto bands = render::load_bands(assets_dir);
  for (std::size_t i = 0; i < render.bands.size(); ++i) render::find_band(bands, render.bands[i], "/render/bands/" + std::to_string(i));
  try {
    render::validate_engine_settings(render.engine, render);
  } catch (const InputError& e) {
    // The renderer names the settings by their scenario keys ("render.engine" for the engine).
    const std::string key = e.where() == "render.engine" ? "engine" : e.where();
    throw InputError(e.code(), "/render/" + key, e.message());
  }
}

void check_object(const ObjectSpec& object, const std::string& assets_dir) {
  render::Model model = load_configured_model(object, assets_dir);  // model, joints, parts
  load_materials_for(model, object, assets_dir);                    // every material exists
}

}  // namespace

void check_scenario_references(const Scenario& scenario, const std::string& assets_dir) {
  check_orbit(scenario.orbit);
  check_observer(scenario.observer, assets_dir);
  check_render(scenario.render, assets_dir);
  check_object(scenario.object, assets_dir);
  parse_attitude_config(scenario.attitude.settings, "/attitude");  // its own strict reader
}

}  // namespace glint::server
