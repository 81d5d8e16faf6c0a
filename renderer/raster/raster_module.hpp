#pragma once
// The raster engine as a module: its OpenGL side (OSMesa, and through it LLVM) is the shared
// module glint_raster.so beside the glint binary, loaded on the first raster render or debug
// view, so no other command pays its ~10 ms of library loading (docs/architecture.md,
// "Modules"). Code outside renderer/raster/ reaches the engine only through raster_module().
#include <memory>

#include "renderer/raster/raster_engine.hpp"

namespace glint::render {

/// The module's entry points (version 1 of the table; a new field means a new entry symbol).
struct RasterModule {
  /// make_raster_engine: the engine with settings validated (InputError naming the key).
  std::unique_ptr<RenderEngine> (*make_engine)(const Model& model, const MaterialLibrary& materials,
                                               const RenderSettings& settings);
  /// RasterEngine::draw_view on an engine this module made.
  RgbImage (*draw_view)(const RenderEngine& engine, DebugView kind, const Pose& pose, const ViewGeometry& view,
                        const OverlayInfo& overlay);
};

/// The raster module: linked in (unit tests and benchmarks link the raster objects) or loaded
/// from the executable's folder once. ComputeError(opengl) when it is missing or unloadable.
const RasterModule& raster_module();

}  // namespace glint::render

/// The module's one C-linkage symbol (renderer/raster/raster_module_entry.cpp).
extern "C" const glint::render::RasterModule* glint_raster_module_v1();
