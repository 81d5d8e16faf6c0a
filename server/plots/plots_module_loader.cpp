// Finds the plots module (executable side; the module itself is plots_module_entry.cpp).
#include "server/plots/plots_module.hpp"

#include "dynamics/util/module_loader.hpp"

// Weak: defined when the plot objects are linked into this binary (tests, benchmarks), null in
// the glint executable, which loads glint_plots.so instead.
extern "C" const glint::server::PlotsModule* glint_plots_module_v1() __attribute__((weak));

namespace glint::server {

const PlotsModule& plots() {
  // A throw leaves the static uninitialised, so a later call tries again (and fails the same way).
  static const PlotsModule* const table = module_table(glint_plots_module_v1, "glint_plots.so", "glint_plots_module_v1",
                                                       ErrorCode::io_error, "plots and charts (OpenCV)");
  return *table;
}

}  // namespace glint::server
