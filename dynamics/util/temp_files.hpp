#pragma once
// Temporary output files to remove when the process is stopped by a signal (SIGINT, SIGTERM,
// SIGHUP): the handler unlinks every registered path and exits 128 + signal (130, 143, 129),
// so an interrupted command leaves no partial file behind. Registration is thread-safe; the
// handler only calls async-signal-safe functions (unlink, write, _exit).
#include <string>

namespace glint {

/// Installs the handlers (once, from the CLI's main; the library only registers files).
void install_signal_cleanup();
/// Adds / removes a path to delete on a signal.
void register_temp_file(const std::string& path);
void unregister_temp_file(const std::string& path);

}  // namespace glint
