#include "renderer/integrator/make_render_engine.hpp"

#include "dynamics/core/error.hpp"
#include "renderer/raster/raster_module.hpp"

namespace glint::render {

namespace {

void check_name(const std::string& name) {
  for (const auto& n : render_engine_names())
    if (n == name) return;
  std::string known;
  for (const auto& n : render_engine_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(ErrorCode::invalid_value, "render.engine", "unknown engine '" + name + "' (available: " + known + ")");
}

}  // namespace

void validate_engine_settings(const std::string& engine, const RenderSettings& settings) {
  check_name(engine);
  validate_common_settings(settings);
  if (engine == "pathtrace") validate_path_trace_settings(settings);
  if (engine == "raster" && settings.earthshine)
    throw InputError(ErrorCode::invalid_value, "earthshine", "the raster engine has no Earthshine (direct sunlight only); "
                                                    "use engine pathtrace");
}

std::unique_ptr<RenderEngine> make_render_engine(const std::string& name, const Model& model,
                                                 const MaterialLibrary& materials, const RenderSettings& settings) {
  validate_engine_settings(name, settings);
  if (name == "raster") return raster_module().make_engine(model, materials, settings);  // loads glint_raster.so
  return make_path_tracer(model, materials, settings);
}

}  // namespace glint::render
