#pragma once
// The output folder of one `glint simulate` run (issue #11, items 4 and 7):
//  - a lock (flock on DIR/.glint.lock) held for the whole run: a second run into the same
//    folder fails at once with InputError(ErrorCode::output_busy, "--out") instead of mixing bytes;
//  - supersede(): before the run, the files a previous run left (those its manifest.json lists,
//    and the known names lightcurve.csv/.json/.png, frames/frame_* and frames/overlay_*) are removed, so nothing
//    in the folder looks current that this run did not write;
//  - write_manifest(): after a successful run, manifest.json names the files of this run.
#include <string>
#include <vector>

namespace glint::cli {

class OutputFolder {
 public:
  /// Creates `dir` if needed and takes the lock; InputError naming `flag` if it cannot.
  OutputFolder(const std::string& dir, const std::string& flag);
  ~OutputFolder();  ///< releases the lock
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  void supersede() const;
  /// Lists the outputs present now (this run's: the folder was superseded first) in manifest.json.
  void write_manifest(const std::string& glint_version) const;

 private:
  std::string dir_;
  int fd_ = -1;
};

}  // namespace glint::cli
