// Finds the service module (executable side; the module itself is serve_module_entry.cpp).
#include "server/service/serve_module.hpp"

#include "dynamics/util/module_loader.hpp"

namespace glint::service {

const ServeModule& serve_module() {
  // Never linked in: the service tests call the service's code directly.
  static const ServeModule* const table = module_table<ServeModule>(nullptr, "glint_service.so", "glint_service_module_v1",
                                                                    ErrorCode::io_error, "the HTTP service (glint serve)");
  return *table;
}

}  // namespace glint::service
