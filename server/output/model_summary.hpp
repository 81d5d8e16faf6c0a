#pragma once
// A model's descriptor as JSON: parts, joints, materials, facets and mass properties at the
// given joint angles. `glint models show --format json` and GET /v1/models/{name} print it.
#include <nlohmann/json.hpp>

#include "renderer/model/model.hpp"

namespace glint::server {

nlohmann::json model_summary_json(const render::Model& model, const render::JointAngles& angles);

}  // namespace glint::server
