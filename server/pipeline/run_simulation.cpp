#include "server/pipeline/run_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include <tbb/task_arena.h>

#include "glint/version.hpp"
#include "renderer/film/image_io.hpp"
#include "server/output/lightcurve_writer.hpp"
#include "server/plots/plots_module.hpp"
#include "server/pipeline/executor.hpp"
#include "server/pipeline/ordered_workers.hpp"
#include "server/pipeline/overlay_frames.hpp"

namespace glint::server {
namespace {
// frames/frame_<index>.png|exr: the rendered view of that epoch (for eyes and for numbers).
void write_frames(const Simulation& sim, std::uint64_t index, const std::string& out_dir, const std::string& format) {
  render::FrameImages images;
  sim.render_frame(index, &images);
  char name[64];
  std::snprintf(name, sizeof name, "/frames/frame_%06llu", static_cast<unsigned long long>(index));
  const std::string base = out_dir + name;
  if (format == "png" || format == "both") render::write_frame(base + ".png", images, {});
  if (format == "exr" || format == "both") render::write_frame(base + ".exr", images, {});
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Workers a run gets: the caller plus at most the shared pool's threads (reported honestly).
int worker_count(int requested) {
  const int available = Executor::shared().size() + 1;
  return requested > 0 ? std::min(requested, available) : std::max(1, available - 1);
}
}  // namespace

RunReport run_curve(const Simulation& sim, RowSink& sink, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario& scenario = sim.scenario();
  RunReport report;
  report.threads = worker_count(options.threads);
  report.setup_s = sim.setup_s();
  report.exposure_samples = sim.exposure_samples();
  const int every = options.out_dir.empty() ? 0 : scenario.outputs.frames_every;
  if (every > 0) std::filesystem::create_directories(options.out_dir + "/frames");
  const OverlayFrames overlays(sim, options.out_dir);  // outputs.overlay_every (none without a folder)
  auto compute = [&](std::uint64_t i) {
    // One render per worker thread at a time: the workers already fill the cores, and nested
    // TBB tiles would only oversubscribe them. (Results do not depend on it.)
    thread_local tbb::task_arena single(1);
    LightCurveRow row;
    single.execute([&] {
      if (every > 0 && i % static_cast<std::uint64_t>(every) == 0 && i < sim.computable_epochs()) write_frames(sim, i, options.out_dir, scenario.outputs.frame_format);
      row = sim.compute_row(i);
      if (overlays.due(i)) overlays.write(row);  // the row's magnitude goes into its text block
    });
    return row;
  };
  compute_rows_ordered(sim.epoch_count(), report.threads, sink, compute, options.control);

  report.epochs = sim.epoch_count();
  report.stages = sim.stage_times();
  report.wall_s = report.setup_s + seconds_since(t0);
  RunMetadata meta;
  meta.scenario = scenario.source;
  meta.glint_version = kVersion;
  meta.seed = scenario.render.seed;
  meta.threads = report.threads;
  meta.stage_timings_s = {{"setup", report.setup_s},
                          {"geometry", report.stages.geometry_s},
                          {"attitude", report.stages.attitude_s},
                          {"render", report.stages.render_s},
                          {"photometry", report.stages.photometry_s},
                          {"wall", report.wall_s}};
  meta.bands = bands_metadata(sim.bands(), scenario.observing.extinction);
  meta.extra = {{"model", sim.model().name}, {"exposure_samples", report.exposure_samples}, {"epochs", report.epochs}};
  if (sim.curve_index() != 0) meta.extra["curve_index"] = sim.curve_index();
  sink.finish(make_run_metadata(meta));
  return report;
}

RunReport run_curve(const Simulation& sim, RowSink& sink, RunControl* control, const RunOptions& options) {
  RunOptions opt = options;
  opt.control = control;
  return run_curve(sim, sink, opt);
}

RunReport run_simulation(const Scenario& scenario, const std::string& assets_dir, const RunOptions& options) {
  // Epochs run in parallel on the workers, each rendering single-threaded (see run_curve).
  const Simulation sim(scenario, SimulationOptions{assets_dir, 1});
  return run_simulation(sim, options);
}

RunReport run_simulation(const Simulation& sim, const RunOptions& options) {
  const Scenario& scenario = sim.scenario();

  LightCurveWriterOptions wopt;
  wopt.out_dir = options.out_dir;
  wopt.expected_rows = sim.epoch_count();
  LightCurveWriter writer(sim.layout(), wopt);

  // The terminal progress bar is one observer of the run control.
  RunControl local;
  RunOptions opt = options;
  if (!opt.control) opt.control = &local;
  Progress::Options popt;
  popt.mode = options.progress;
  popt.unit = "epochs";
  auto progress = std::make_shared<Progress>("simulate", sim.epoch_count(), popt);
  opt.control->on_progress([progress, last = std::uint64_t{0}](std::uint64_t done, std::uint64_t) mutable {
    progress->tick(done - last);  // calls are serialised, done non-decreasing
    last = done;
  });
  RunReport report = run_curve(sim, writer, opt);
  progress->finish();

  if (scenario.outputs.plot) {
    PlotSeries& series = writer.plot_series();
    series.title = (scenario.name.empty() ? sim.model().name : scenario.name) + " (" + format_iso8601_utc(scenario.time.start, 0) + ")";
    plots().write_lightcurve_png(series, options.out_dir + "/lightcurve.png", {});
  }
  return report;
}

}  // namespace glint::server
