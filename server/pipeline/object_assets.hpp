#pragma once
// What every curve of one object shares: the configured model, its materials, the bands and the
// render engine with its BVHs. Built once and shared read-only (shared_ptr<const ObjectAssets>)
// by every Simulation over it — a 400-curve survey of one object builds one BVH, not 400.
// The assets are built from a scenario's /object and /render sections; a curve may vary
// anything else (orbit, observer, time, attitude) and its curve index (the sampling key).
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/model.hpp"
#include "renderer/photometry/band.hpp"
#include "server/scenario/scenario.hpp"
#include "server/scenario/scenario_check.hpp"

namespace glint::server {

struct ObjectAssets {
  std::vector<render::Band> bands;        ///< the scenario's bands, in its order
  render::Model model;                    ///< with the scenario's articulation and material overrides
  render::MaterialLibrary materials;      ///< the materials the model uses
  render::JointAngles base_angles;        ///< the model's default joint angles [rad]
  std::unique_ptr<const render::RenderEngine> engine;  ///< BVHs built; const and thread-safe
  nlohmann::json source;                  ///< {"object": ..., "render": ...} of the scenario it was built from
  double build_s = 0.0;                   ///< [s] wall time of loading and building

  /// True if a scenario's /object and /render sections are the ones these assets were built from.
  bool fits(const Scenario& scenario) const;
};

/// Checks the scenario's object references and builds the assets (InputError naming the field).
std::shared_ptr<const ObjectAssets> build_object_assets(const Scenario& scenario, const std::string& assets_dir,
                                                        int threads = 0);
/// From references already checked (check_scenario_references): nothing is loaded again.
std::shared_ptr<const ObjectAssets> build_object_assets(const Scenario& scenario, ObjectReferences references,
                                                        int threads = 0);

}  // namespace glint::server
