// Finds the raster module (executable side; the module itself is raster_module_entry.cpp).
#include "renderer/raster/raster_module.hpp"

#include "dynamics/util/module_loader.hpp"

// Weak: defined when the raster objects are linked into this binary (tests, benchmarks), null
// in the glint executable, which loads glint_raster.so instead.
extern "C" const glint::render::RasterModule* glint_raster_module_v1() __attribute__((weak));

namespace glint::render {

const RasterModule& raster_module() {
  // A throw leaves the static uninitialised, so a later call tries again (and fails the same way).
  static const RasterModule* const table = module_table(glint_raster_module_v1, "glint_raster.so", "glint_raster_module_v1",
                                                        ErrorCode::opengl, "the raster engine (OSMesa)");
  return *table;
}

}  // namespace glint::render
