#include "server/service/job_runner.hpp"

#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "glint/version.hpp"
#include "renderer/film/image_io.hpp"
#include "server/output/lightcurve_writer.hpp"
#include "server/output/ordered_workers.hpp"
#include "server/output/plot_lightcurve.hpp"
#include "server/pipeline/simulation.hpp"

namespace glint::service {

void run_lightcurve_job(const server::Scenario& scenario, const JobRunOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto check = [&] {
    if (o.cancel && o.cancel->load(std::memory_order_relaxed)) throw JobCancelled();
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.timeout_s) throw JobTimedOut(o.timeout_s);
  };
  server::Simulation sim(scenario, server::SimulationOptions{o.assets_dir, 1});
  const double setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
  check();
  std::filesystem::create_directories(o.out_dir);
  server::LightCurveWriterOptions wopt;
  wopt.out_dir = o.out_dir;
  wopt.expected_rows = sim.epoch_count();
  server::LightCurveWriter writer(sim.layout(), wopt);
  const int every = scenario.outputs.frames_every;
  if (every > 0) std::filesystem::create_directories(o.out_dir + "/frames");
  const std::uint64_t total = sim.epoch_count();
  std::atomic<std::uint64_t> done{0};
  auto compute = [&](std::uint64_t i) {
    check();
    thread_local tbb::task_arena single(1);  // as run_simulation: workers fill the cores already
    server::LightCurveRow row;
    single.execute([&] {
      if (every > 0 && i % static_cast<std::uint64_t>(every) == 0) {
        render::FrameImages images;
        sim.render_frame(i, &images);
        char name[64];
        std::snprintf(name, sizeof name, "/frames/frame_%06llu", static_cast<unsigned long long>(i));
        const std::string base = o.out_dir + name;
        const std::string& f = scenario.outputs.frame_format;
        if (f == "png" || f == "both") render::write_frame(base + ".png", images, {});
        if (f == "exr" || f == "both") render::write_frame(base + ".exr", images, {});
      }
      row = sim.compute_row(i);
    });
    if (o.progress) o.progress(done.fetch_add(1) + 1, total);
    return row;
  };
  server::compute_rows_ordered(total, std::max(1, o.threads), writer, compute, nullptr);

  const server::StageTimes st = sim.stage_times();
  server::RunMetadata meta;
  meta.scenario = scenario.source;
  meta.glint_version = kVersion;
  meta.seed = scenario.render.seed;
  meta.threads = std::max(1, o.threads);
  meta.stage_timings_s = {{"setup", setup_s},          {"geometry", st.geometry_s}, {"attitude", st.attitude_s},
                          {"render", st.render_s},     {"photometry", st.photometry_s},
                          {"wall", std::chrono::duration<double>(Clock::now() - t0).count()}};
  meta.bands = server::bands_metadata(sim.bands(), scenario.observing.extinction);
  meta.extra = {{"model", sim.model().name}, {"exposure_samples", sim.exposure_samples()}, {"epochs", total}};
  writer.finish(server::make_run_metadata(meta));
  if (scenario.outputs.plot) {
    server::PlotSeries& series = writer.plot_series();
    series.title = (scenario.name.empty() ? sim.model().name : scenario.name) + " (" +
                   format_iso8601_utc(scenario.time.start, 0) + ")";
    server::write_lightcurve_png(series, o.out_dir + "/lightcurve.png");
  }
}

}  // namespace glint::service
