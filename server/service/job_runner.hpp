#pragma once
// Runs one light-curve job: the same Simulation, ordered workers and LightCurveWriter as
// `glint simulate`, with a cancellation flag and a progress callback checked between epochs.
// (When the pipeline's RunControl lands, this becomes a call to run_curve with a RunControl.)
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "server/scenario/scenario.hpp"

namespace glint::service {

/// Thrown out of run_lightcurve_job when `cancel` was set; the output folder is left partial.
struct JobCancelled : std::runtime_error {
  JobCancelled() : std::runtime_error("cancelled") {}
};
/// Thrown when the job ran past its time limit.
struct JobTimedOut : std::runtime_error {
  explicit JobTimedOut(double limit_s)
      : std::runtime_error("the job ran longer than the server's limit of " + std::to_string(limit_s) + " s (--job-timeout)") {}
};

struct JobRunOptions {
  std::string assets_dir;
  std::string out_dir;       ///< created; lightcurve.csv, .json, .png and frames/ written there
  int threads = 1;
  double timeout_s = 3600;
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;  ///< from worker threads
};

void run_lightcurve_job(const server::Scenario& scenario, const JobRunOptions& options);

}  // namespace glint::service
