#pragma once
// Runs light curves. run_curve: one curve of a Simulation through any RowSink, cancellable,
// on the shared executor — what every front end calls (the CLI's files, a survey's in-memory
// series, a service job). run_simulation: a whole scenario into a folder (lightcurve.csv,
// lightcurve.json, lightcurve.png, frames and overlay frames), the CLI's `glint simulate`.
#include <string>

#include "dynamics/core/progress.hpp"
#include "server/pipeline/row_sink.hpp"
#include "server/pipeline/run_control.hpp"
#include "server/pipeline/simulation.hpp"

namespace glint::server {

struct RunOptions {
  std::string out_dir;             ///< run_simulation: the folder; run_curve: frames go here if the scenario asks (empty: none)
  int threads = 0;                 ///< epoch workers (0 = all cores; at most the shared executor size + 1)
  Progress::Mode progress = Progress::Mode::automatic;  ///< run_simulation's terminal observer
  RunControl* control = nullptr;   ///< cancellation and progress observers (optional)
};

struct RunReport {
  std::uint64_t epochs = 0;
  double wall_s = 0.0;
  double setup_s = 0.0;           ///< building model, BVHs, orbit, attitude history
  StageTimes stages;              ///< summed over workers
  int threads = 0;
  int exposure_samples = 1;
};

/// Every epoch of `sim` into `sink`, then sink.finish(metadata of the run). A failure aborts
/// the sink and rethrows; a cancellation (options.control) aborts it and throws RunCancelled.
RunReport run_curve(const Simulation& sim, RowSink& sink, const RunOptions& options);
/// The same with the control given apart (the form planned in the seams note): `control`
/// replaces options.control.
RunReport run_curve(const Simulation& sim, RowSink& sink, RunControl* control, const RunOptions& options);

/// The scenario into options.out_dir; throws RunCancelled if options.control was cancelled
/// (no final file is written then).
RunReport run_simulation(const Scenario& scenario, const std::string& assets_dir, const RunOptions& options);
/// The same over a Simulation already built (e.g. on ObjectAssets a front end built while it
/// checked the scenario's references: the service keeps them from submission to run).
RunReport run_simulation(const Simulation& simulation, const RunOptions& options);

}  // namespace glint::server
