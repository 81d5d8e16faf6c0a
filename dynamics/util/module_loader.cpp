#include "dynamics/util/module_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <mutex>

namespace glint {

std::string executable_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string exe(buf, static_cast<std::size_t>(n));
  const auto slash = exe.rfind('/');
  return slash == std::string::npos ? "" : exe.substr(0, slash);
}

void* load_module_entry(const std::string& file_name, const char* entry_symbol, ErrorCode code,
                        const std::string& what) {
  // dlopen and dlerror are thread-safe in glibc, but dlerror's message belongs to the calling
  // thread only until the next dl* call: one loader at a time keeps the message right.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string dir = executable_dir();
  if (dir.empty())
    throw ComputeError(code, "cannot locate the glint executable (/proc/self/exe) to load " + what + " (" + file_name + ")");
  const std::string path = dir + "/" + file_name;
  // RTLD_NOW: an unresolved symbol is an error here, not a crash at first call. RTLD_LOCAL:
  // nothing of the module's own dependencies leaks into later symbol lookups.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = dlerror();
    throw ComputeError(code, what + " is not available: cannot load " + path + " (" + (e ? e : "unknown error") +
                                 "); it is built beside the glint binary (cmake --build build)");
  }
  dlerror();
  void* entry = dlsym(handle, entry_symbol);
  if (!entry) {
    const char* e = dlerror();
    throw ComputeError(code, path + " is not a glint module for " + what + ": no entry point " + entry_symbol + " (" +
                                 (e ? e : "null") + ")");
  }
  return entry;  // the handle stays open for the process's lifetime (its code is in use)
}

}  // namespace glint
