// Entry point of the raster module (glint_raster.so): the factory table raster_module() uses.
#include "dynamics/core/error.hpp"
#include "renderer/raster/raster_module.hpp"

namespace glint::render {
namespace {

std::unique_ptr<RenderEngine> make_engine(const Model& model, const MaterialLibrary& materials,
                                          const RenderSettings& settings) {
  return make_raster_engine(model, materials, settings);
}

RgbImage draw_view(const RenderEngine& engine, DebugView kind, const Pose& pose, const ViewGeometry& view,
                   const OverlayInfo& overlay) {
  const auto* raster = dynamic_cast<const RasterEngine*>(&engine);
  GLINT_CHECK(raster != nullptr, "debug views need an engine made by the raster module");
  return raster->draw_view(kind, pose, view, overlay);
}

}  // namespace
}  // namespace glint::render

extern "C" const glint::render::RasterModule* glint_raster_module_v1() {
  static const glint::render::RasterModule table{glint::render::make_engine, glint::render::draw_view};
  return &table;
}
