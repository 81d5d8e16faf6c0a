#pragma once
// Reference checks of a parsed scenario against the assets and the domain layers: the TLE
// parses, the site and model exist, the bands are known, the attitude settings are complete.
// Run before any work starts, so a bad scenario fails in milliseconds. The checks build what
// they check, and return it, so the pipeline does not load anything a second time.
// The curve checks also cover everything simulate meets before its first epoch: the orbit
// propagates over the whole span (a warning when the element set is far from it), joint and
// attitude tables cover the span; the full check adds the perturbed dense-history budget.
// `glint validate` runs the full check, so it says ok only for scenarios simulate runs.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/orbit/orbit_propagator.hpp"
#include "dynamics/site/site.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/model.hpp"
#include "renderer/photometry/band.hpp"
#include "server/scenario/scenario.hpp"

namespace glint::server {

/// The object side of a scenario (/object, /render): what a render engine is built from.
struct ObjectReferences {
  std::vector<render::Band> bands;    ///< the scenario's bands, in its order
  render::Model model;                ///< with the scenario's articulation and material overrides
  render::MaterialLibrary materials;  ///< the materials the model uses
};

/// The per-curve side (/orbit, /observer, /attitude).
struct CurveReferences {
  std::shared_ptr<const OrbitPropagator> orbit;
  Site site;
  /// The first epoch the orbit cannot reach because it decays (SGP4); it and every later epoch
  /// become rows flagged `decayed`. Empty: every epoch is computable.
  std::optional<std::size_t> decay_index;
};

struct ScenarioReferences {
  ObjectReferences object;
  CurveReferences curve;
};

ObjectReferences check_object_references(const Scenario& scenario, const std::string& assets_dir);
CurveReferences check_curve_references(const Scenario& scenario, const std::string& assets_dir);
/// Both; InputError naming the field of the first bad reference.
ScenarioReferences check_scenario_references(const Scenario& scenario, const std::string& assets_dir);

}  // namespace glint::server
