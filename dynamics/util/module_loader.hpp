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

/// A module's table: from `linked_entry` when the module's objects are linked into this binary
/// (tests and benchmarks; pass the entry point declared weak, null when absent), else from
/// `file_name` via load_module_entry. The caller keeps it in a function-local static.
template <class Table>
const Table* module_table(const Table* (*linked_entry)(), const std::string& file_name, const char* entry_symbol,
                          ErrorCode code, const std::string& what) {
  if (linked_entry != nullptr) return linked_entry();
  using Entry = const Table* (*)();
  return reinterpret_cast<Entry>(load_module_entry(file_name, entry_symbol, code, what))();
}

}  // namespace glint
