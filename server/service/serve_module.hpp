#pragma once
// `glint serve` as a module: the HTTP service (cpprestsdk, OpenSSL, SQLite: ~4 ms of library
// loading) is the shared module glint_service.so beside the glint binary, loaded only by
// `glint serve` (docs/architecture.md, "Modules").
#include "server/service/service_config.hpp"

namespace glint::cli {
struct GlobalOptions;
}

namespace glint::service {

/// The module's entry points (version 1 of the table; a new field means a new entry symbol).
struct ServeModule {
  /// Runs the service until SIGTERM/SIGINT (server/service/serve_module_entry.cpp).
  void (*run_serve)(const cli::GlobalOptions& global, ServiceConfig config);
};

/// The service module, loaded from the executable's folder once; ComputeError(io_error) when it
/// is missing or unloadable.
const ServeModule& serve_module();

}  // namespace glint::service

/// The module's one C-linkage symbol.
extern "C" const glint::service::ServeModule* glint_service_module_v1();
