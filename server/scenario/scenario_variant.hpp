#pragma once
// Scenario variants: a scenario derived from a base by a JSON merge patch (RFC 7386) applied to
// its source document, then parsed and checked like any scenario, so the echoed `source` always
// says exactly what was run. The survey varies poles, periods, joints, sites, epochs and seeds
// this way; `glint simulate --seed` too.
#include <nlohmann/json.hpp>

#include "server/scenario/scenario.hpp"

namespace glint::server {

/// The base's source with `merge_patch` applied (objects merge key by key, null deletes a key,
/// anything else replaces), parsed again: InputError naming the field if the variant is invalid.
Scenario derive_scenario(const Scenario& base, const nlohmann::json& merge_patch);

/// The scenario at one instant (`glint render --scenario --epoch`, POST /v1/render): start_utc
/// stays, because the attitude's initial state is given there, and the one epoch is `epoch`.
/// InputError naming `field` unless `epoch` lies within the scenario's timeline.
void restrict_to_epoch(Scenario& sc, const Epoch& epoch, const std::string& field);

}  // namespace glint::server
