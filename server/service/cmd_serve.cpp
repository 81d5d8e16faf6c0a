// `glint serve`: the HTTP API (docs/http.md). Every flag has an environment variable
// (GLINT_PORT, ...); the bearer token only comes from GLINT_API_TOKEN. SIGTERM/SIGINT stop
// accepting, let running jobs finish within --grace-s, re-queue the rest and exit 0.
// This file is the command line only: the service itself is the module glint_service.so
// (serve_module_entry.cpp), loaded here, so no other command loads cpprestsdk, OpenSSL or SQLite.
#include <memory>

#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"
#include "server/service/serve_module.hpp"
#include "server/service/service_config.hpp"

namespace glint::cli {

Command add_serve_command(CLI::App& app, const GlobalOptions& global) {
  auto cfg = std::make_shared<service::ServiceConfig>();
  CLI::App* cmd = app.add_subcommand(
      "serve", "HTTP API: light-curve jobs, renders, tables, catalogue (docs/http.md); token from GLINT_API_TOKEN");
  auto& c = *cfg;
  cmd->add_option("--host", c.host, "Bind address (0.0.0.0: every interface)")->envname("GLINT_HOST")->capture_default_str();
  cmd->add_option("--port", c.port, "TCP port")->envname("GLINT_PORT")->capture_default_str();
  cmd->add_option("--data-dir", c.data_dir, "Job database and results")->envname("GLINT_DATA_DIR")->capture_default_str();
  cmd->add_option("--workers", c.workers, "Light-curve jobs run at once")->envname("GLINT_WORKERS")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--job-threads", c.job_threads, "Epoch threads per job (0: cores / workers)")->envname("GLINT_JOB_THREADS")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--queue", c.queue, "Queued jobs before POST answers 429")->envname("GLINT_QUEUE")->check(CLI::Range(0, 100000))->capture_default_str();
  cmd->add_option("--render-slots", c.render_slots, "Synchronous renders and tables at once")->envname("GLINT_RENDER_SLOTS")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--render-queue", c.render_queue, "Synchronous requests waiting before 429")->envname("GLINT_RENDER_QUEUE")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--asset-cache", c.asset_cache, "Object assets (model + BVHs) of recent jobs kept for the next (0: none)")->envname("GLINT_ASSET_CACHE")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--max-body-bytes", c.max_body_bytes, "Largest request body (413 beyond)")->envname("GLINT_MAX_BODY_BYTES")->check(CLI::Range(1024.0, 1e9))->capture_default_str();
  cmd->add_option("--max-work-samples", c.max_work_samples, "Per light-curve budget: epochs x pixels x spp x sub-samples (422 beyond)")->envname("GLINT_MAX_WORK_SAMPLES")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--max-render-samples", c.max_render_samples, "Per render budget: pixels x spp (422 beyond)")->envname("GLINT_MAX_RENDER_SAMPLES")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--max-table-rows", c.max_table_rows, "Rows of one geometry/attitude table (422 beyond)")->envname("GLINT_MAX_TABLE_ROWS")->check(CLI::Range(1.0, 1e9))->capture_default_str();
  cmd->add_option("--wait-s", c.wait_s, "Longest ?wait=true wait [s]")->envname("GLINT_WAIT_S")->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  cmd->add_option("--job-timeout-s", c.job_timeout_s, "A running job past this fails (code timeout) [s]")->envname("GLINT_JOB_TIMEOUT_S")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--request-timeout-s", c.request_timeout_s, "Socket and table-command timeout [s]")->envname("GLINT_REQUEST_TIMEOUT_S")->check(CLI::Range(1.0, 3600.0))->capture_default_str();
  cmd->add_option("--grace-s", c.grace_s, "On SIGTERM: time running jobs get to finish before re-queueing [s]")->envname("GLINT_GRACE_S")->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  cmd->add_option("--retention-hours", c.retention_hours, "Finished jobs older than this are deleted [h]")->envname("GLINT_RETENTION_HOURS")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--retention-bytes", c.retention_bytes, "Oldest finished results deleted past this total [bytes]")->envname("GLINT_RETENTION_BYTES")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--cors-origin", c.cors_origin, "Access-Control-Allow-Origin value (default: CORS off)")->envname("GLINT_CORS_ORIGIN");
  return {cmd, [&global, cfg] { service::serve_module().run_serve(global, *cfg); }};
}

}  // namespace glint::cli
