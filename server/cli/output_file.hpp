#pragma once
// One output of a CLI command (--out FILE, or standard output when empty), written so that a
// failure never leaves a truncated or half-written file looking finished:
//  - a regular file is written to a unique temporary file in the same folder and renamed
//    over FILE by commit(); an earlier FILE survives until then (issue #11, item 6);
//  - devices and pipes (e.g. /dev/stdout, /dev/full) are written directly;
//  - every write is checked after flushing: a full disk is a ComputeError(ErrorCode::io_error), exit 3
//    (issue #11, item 5); a path that cannot be created is InputError(ErrorCode::io_error, flag), exit 2.
// Temporary files are registered with the signal cleanup (dynamics/util/temp_files.hpp).
#include <fstream>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace glint::cli {

class OutputFile {
 public:
  /// `flag` names the option in errors ("--out"). Nothing is created before the first open().
  OutputFile(std::string path, std::string flag);
  ~OutputFile();  ///< without commit(): removes the temporary file
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Opens the destination (idempotent) and returns its stream. Call it only once the
  /// arguments are checked, so a bad argument never touches FILE.
  std::ostream& open();
  /// Flushes, checks, and moves the result into place. Throws on any write error.
  void commit();
  bool to_stdout() const { return path_.empty(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_, flag_, temp_;
  std::ofstream file_;
  bool opened_ = false, committed_ = false;
};

/// Creates a unique temporary file beside `path` (same folder, so rename is atomic) and returns
/// its name, registered for removal on a signal. InputError(ErrorCode::io_error, flag) if impossible.
std::string make_temp_beside(const std::string& path, const std::string& flag);
/// Renames `temp` to `path` (and unregisters it); ComputeError(ErrorCode::io_error) on failure.
void commit_temp(const std::string& temp, const std::string& path);
/// Image outputs (one or more files named after `path`, e.g. x.png or x.V.exr + x.R.exr):
/// `write(temp_path)` writes under a temporary name with the same extension and returns the
/// files it wrote; each is then renamed to the name it would have had for `path`. Checks first
/// that `path`'s folder exists and is writable (InputError "cannot_write" naming `flag`).
std::vector<std::string> write_images_via_temp(const std::string& path, const std::string& flag,
                                               const std::function<std::vector<std::string>(const std::string&)>& write);
/// InputError(ErrorCode::io_error, flag) unless `path` could be created: its folder exists and is
/// writable, and `path` is not a folder.
void check_output_path(const std::string& path, const std::string& flag);
/// Throws ComputeError(ErrorCode::io_error) if `os` has failed; `what` names the output.
void check_stream(std::ostream& os, const std::string& what);

}  // namespace glint::cli
