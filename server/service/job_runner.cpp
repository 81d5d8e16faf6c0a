#include "server/service/job_runner.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>

#include "dynamics/core/log.hpp"
#include "server/pipeline/run_simulation.hpp"
#include "server/survey/run_survey.hpp"

namespace glint::service {

namespace {
using Clock = std::chrono::steady_clock;

// The progress observer that also enforces the time limit (cancels the run past it).
void observe(server::RunControl& rc, const JobRunOptions& o, Clock::time_point t0, std::atomic<bool>& timed_out) {
  rc.on_progress([&o, &rc, &timed_out, t0](std::uint64_t done, std::uint64_t total) {
    if (o.progress) o.progress(done, total);
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.timeout_s) {
      timed_out = true;
      rc.cancel();
    }
  });
}
}  // namespace

void run_lightcurve_job(const server::Scenario& scenario, const JobRunOptions& o) {
  const auto t0 = Clock::now();
  std::atomic<bool> timed_out{false};
  server::RunControl& rc = *o.control;
  observe(rc, o, t0, timed_out);
  std::filesystem::create_directories(o.out_dir);
  server::RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.threads = std::max(1, o.threads);
  ro.progress = Progress::Mode::quiet;
  ro.control = &rc;
  try {
    if (o.assets && o.assets->fits(scenario)) {
      // Epochs run in parallel, each rendering single-threaded, as run_simulation does.
      const server::Simulation sim(scenario, o.assets, server::SimulationOptions{o.assets_dir, 1});
      server::run_simulation(sim, ro);
    } else {
      server::run_simulation(scenario, o.assets_dir, ro);
    }
  } catch (const server::RunCancelled&) {
    if (timed_out) throw JobTimedOut(o.timeout_s);
    throw;
  }
}

void run_survey_job(const server::SurveySpec& spec, bool resume, const JobRunOptions& o) {
  const auto t0 = Clock::now();
  std::atomic<bool> timed_out{false};
  server::RunControl& rc = *o.control;
  observe(rc, o, t0, timed_out);
  server::SurveyRunOptions so;
  so.out_dir = o.out_dir;
  so.assets_dir = o.assets_dir;
  so.threads = std::max(1, o.threads);
  so.resume = resume;
  so.progress = Progress::Mode::quiet;
  so.control = &rc;
  const server::SurveyRunReport rep = server::run_survey(spec, so);
  if (resume)
    log::info("serve: survey resumed: " + std::to_string(rep.resumed) + " of " + std::to_string(rep.curves) +
              " curves were finished before the restart, " + std::to_string(rep.computed) + " computed now");
  if (rep.cancelled || !rep.summary_written) {
    if (timed_out) throw JobTimedOut(o.timeout_s);
    throw server::RunCancelled();
  }
}

}  // namespace glint::service
