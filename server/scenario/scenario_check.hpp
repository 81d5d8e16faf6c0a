#pragma once
// Reference checks of a parsed scenario against the assets and the domain layers: the TLE
// parses, the site and model exist, the bands are known, the attitude settings are complete;
// and everything simulate meets before its first epoch: the orbit propagates over the whole
// span (warning when the element set is far from it), joint and attitude tables cover the
// span, the perturbed dense history fits its budget. `glint validate` and simulate both run it.
#include <string>

#include "server/scenario/scenario.hpp"

namespace glint::server {

void check_scenario_references(const Scenario& scenario, const std::string& assets_dir);

}  // namespace glint::server
