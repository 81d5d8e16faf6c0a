#pragma once
// Optional parts of glint that pull heavy shared libraries (the raster engine: OSMesa + LLVM;
// the HTTP service: cpprestsdk + OpenSSL + SQLite) are built as dlopen'ed modules placed
// beside the executable, so `glint --version` and every other command start without them
// (docs/architecture.md, "Modules"). Each module exports one C-linkage entry point that
// returns a table of factory functions; Glint's own symbols are resolved from the executable.
#include <string>

#include "dynamics/core/error.hpp"

namespace glint {

/// The folder of the running executable (from /proc/self/exe; never the current folder).
std::string executable_dir();

/// Loads `file_name` from the executable's folder (once per process; never unloaded) and
/// returns the address of `entry_symbol`. A missing or unloadable module, or one without the
/// entry point, is ComputeError(code, ...) naming the file, what it is for and dlerror().
void* load_module_entry(const std::string& file_name, const char* entry_symbol, ErrorCode code,
                        const std::string& what);

}  // namespace glint
