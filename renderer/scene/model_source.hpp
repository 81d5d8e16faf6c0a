#pragma once
// Where a render's model comes from: "builtin:NAME" (renderer/scene/primitives.hpp) or a model
// descriptor assets/models/NAME (or a preset name) loaded by the models module.
#include <string>

#include "renderer/model/model.hpp"

namespace glint::render {

/// InputError (where "--model" / "model") for an unknown name.
Model resolve_model(const std::string& assets_dir, const std::string& name, const std::string& where = "--model");

}  // namespace glint::render
