#pragma once
// Opening user-named input files safely: only regular files (not /dev/zero, FIFOs or folders)
// and no larger than a documented limit (docs/limits.md), so a bad path is a clear InputError
// instead of an unbounded read.
#include <cstdint>
#include <string>

namespace glint {

/// Text inputs: scenarios, model.json, materials, bands, sites, TLE, EOP, attitude and light-curve tables.
inline constexpr std::uintmax_t kMaxTextFileBytes = 64ull << 20;
/// Binary inputs: meshes, SPK kernels.
inline constexpr std::uintmax_t kMaxBinaryFileBytes = 4ull << 30;

/// Throws InputError at `where` ("file_not_found", "not_a_regular_file", "file_too_large")
/// naming `what` (e.g. "attitude table") and the path. Returns the size in bytes.
std::uintmax_t check_input_file(const std::string& path, const std::string& where, const std::string& what,
                                std::uintmax_t max_bytes = kMaxTextFileBytes);
/// check_input_file, then the whole file.
std::string read_input_file(const std::string& path, const std::string& where, const std::string& what,
                            std::uintmax_t max_bytes = kMaxTextFileBytes);

/// Text for error messages and terminals: control bytes and bytes that are not well-formed
/// UTF-8 become \xNN, so raw input bytes are never echoed (issue #11, item 22).
std::string printable(const std::string& text);

}  // namespace glint
