#pragma once
// The one factory every front end uses to build a RenderEngine by name (scenario
// `render.engine`, `glint render --engine`, the service). A new engine is registered here.
#include <memory>
#include <string>
#include <vector>

#include "renderer/integrator/render_engine.hpp"

namespace glint::render {

/// Checks the settings `engine` reads (every engine: the common fields; "pathtrace": also its
/// own). InputError naming the settings key, or "render.engine" for an unknown engine.
void validate_engine_settings(const std::string& engine, const RenderSettings& settings);

/// Builds engine `name` ("pathtrace", "raster"). InputError(invalid_value, "render.engine")
/// listing the available names for any other; errors of the settings name their key.
std::unique_ptr<RenderEngine> make_render_engine(const std::string& name, const Model& model,
                                                 const MaterialLibrary& materials, const RenderSettings& settings);

}  // namespace glint::render
