#pragma once
// Runs one light-curve job through the CLI's own run_simulation (same pipeline, same files:
// lightcurve.csv, .json, .png, frames/), steered by a RunControl: cancellation between epochs,
// progress after each row, and the server's time limit (an observer that cancels past it).
// Survey jobs run the CLI's run_survey (same files as `glint survey`), resumable.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "server/pipeline/object_assets.hpp"
#include "server/pipeline/run_control.hpp"
#include "server/scenario/scenario.hpp"
#include "server/survey/survey_spec.hpp"

namespace glint::service {

/// The job ran past the server's time limit (it was cancelled for that reason).
struct JobTimedOut : std::runtime_error {
  explicit JobTimedOut(double limit_s)
      : std::runtime_error("the job ran longer than this server's limit of " + std::to_string(limit_s) +
                           " s (--job-timeout-s)") {}
};

struct JobRunOptions {
  std::string assets_dir;
  std::string out_dir;       ///< created; the result files are written there
  int threads = 1;
  double timeout_s = 3600;
  server::RunControl* control = nullptr;  ///< required: the job manager cancels through it
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
  /// Built at submission over the references it checked (nothing is loaded twice); null after
  /// a restart, when the run loads them itself.
  std::shared_ptr<const server::ObjectAssets> assets;
};

/// Throws server::RunCancelled when cancelled, JobTimedOut past the limit, InputError /
/// ComputeError as the CLI would.
void run_lightcurve_job(const server::Scenario& scenario, const JobRunOptions& options);

/// The survey into options.out_dir, continuing the curves already there when `resume`
/// (a restarted job); progress counts curves. Throws as run_lightcurve_job.
void run_survey_job(const server::SurveySpec& spec, bool resume, const JobRunOptions& options);

}  // namespace glint::service
