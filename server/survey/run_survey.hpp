#pragma once
// Runs the curves of a survey (or of one shard of it) into an output folder, resumable, and
// merges shard folders. Curves run in parallel, one worker per core, each curve's epochs in
// order inside its worker; every result is a pure function of (survey, curve index), so the
// worker count, interruptions and sharding never change a byte of the outputs.
#include <atomic>
#include <string>
#include <vector>

#include "dynamics/core/progress.hpp"
#include "server/pipeline/run_control.hpp"
#include "server/survey/survey_spec.hpp"

namespace glint::server {

struct SurveyRunOptions {
  std::string out_dir;
  std::string assets_dir;
  int threads = 0;                  ///< curve workers (0 = all cores)
  std::string keep = "spectra";     ///< "curves" (light curve + spectrum) | "spectra"
  bool resume = false;
  std::size_t shard_index = 0, shard_count = 1;
  Progress::Mode progress = Progress::Mode::automatic;
  const std::atomic<bool>* cancel = nullptr;  ///< set (e.g. by a signal handler) to stop soon
  /// Optional (a service job): its cancel() stops the survey as `cancel` does, and its progress
  /// observers get (curves finished in this shard, resumed ones included, curves in the shard).
  RunControl* control = nullptr;
};

struct SurveyRunReport {
  std::size_t curves = 0;            ///< in this shard
  std::size_t resumed = 0;           ///< already finished before this run
  std::size_t computed = 0;          ///< finished by this run
  bool cancelled = false;
  bool summary_written = false;      ///< unsharded and complete
  double wall_s = 0, setup_s = 0, render_s = 0, analysis_s = 0, io_s = 0;  ///< stage sums over workers
  std::uint64_t epochs = 0;
};

SurveyRunReport run_survey(const SurveySpec& spec, const SurveyRunOptions& options);

/// Curves of shard i of n: indices c with c % n == i.
std::vector<std::size_t> shard_curves(std::size_t curve_count, std::size_t shard_index, std::size_t shard_count);

/// Merges complete shard folders into out_dir (which may be one of them): checks they are
/// shards of one survey and cover every curve once, copies the per-curve files and writes
/// the summary. InputError on a mismatch or a missing curve.
void merge_survey(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace glint::server
