// Finds the service module (executable side; the module itself is serve_module_entry.cpp).
#include "server/service/serve_module.hpp"

#include "dynamics/util/module_loader.hpp"

namespace glint::service {

const ServeModule& serve_module() {
  static const ServeModule* const table = [] {
    using Entry = const ServeModule* (*)();
    const auto entry = reinterpret_cast<Entry>(load_module_entry("glint_service.so", "glint_service_module_v1",
                                                                 ErrorCode::io_error, "the HTTP service (glint serve)"));
    return entry();
  }();
  return *table;
}

}  // namespace glint::service
