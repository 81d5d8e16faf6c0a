#include "server/service/job_runner.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>

#include "server/pipeline/run_simulation.hpp"

namespace glint::service {

void run_lightcurve_job(const server::Scenario& scenario, const JobRunOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::atomic<bool> timed_out{false};
  server::RunControl& rc = *o.control;
  rc.on_progress([&, t0](std::uint64_t done, std::uint64_t total) {
    if (o.progress) o.progress(done, total);
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.timeout_s) {
      timed_out = true;
      rc.cancel();
    }
  });
  std::filesystem::create_directories(o.out_dir);
  server::RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.threads = std::max(1, o.threads);
  ro.progress = Progress::Mode::quiet;
  ro.control = &rc;
  try {
    server::run_simulation(scenario, o.assets_dir, ro);
  } catch (const server::RunCancelled&) {
    if (timed_out) throw JobTimedOut(o.timeout_s);
    throw;
  }
}

}  // namespace glint::service
