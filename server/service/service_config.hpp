#pragma once
// Settings of `glint serve`: flags, each with an environment variable (GLINT_<NAME>), printed
// at start. docs/http.md lists them with their defaults.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace glint::service {

struct ServiceConfig {
  std::string host = "127.0.0.1";     ///< bind address; 0.0.0.0 to listen on every interface
  int port = 8080;
  std::string data_dir = "glint-data";///< SQLite job store and result files
  std::string assets_dir;             ///< models, materials, bands, sites
  int workers = 1;                    ///< light-curve jobs run at once
  int job_threads = 0;                ///< epoch threads per job (0: cores / workers)
  int queue = 16;                     ///< queued jobs beyond which POST answers 429
  int render_slots = 2;               ///< synchronous renders/tables computed at once
  int render_queue = 16;              ///< synchronous requests waiting for a slot beyond which 429
  int asset_cache = 4;                ///< object assets (model + BVHs) of recent submissions kept for reuse
  std::size_t max_body_bytes = 4u << 20;
  double max_work_samples = 2e10;     ///< per-request budget: epochs × pixels × samples per pixel × sub-samples
  double max_render_samples = 1e8;    ///< per-request budget of POST /v1/render: pixels × samples
  std::size_t max_table_rows = 1000000; ///< POST /v1/geometry|attitude: epochs per table
  double wait_s = 30;                 ///< ?wait=true waits at most this long
  double job_timeout_s = 3600;        ///< a running job past this fails with code "timeout"
  double request_timeout_s = 30;      ///< socket timeout
  double grace_s = 20;                ///< on SIGTERM: running jobs get this long to finish, then re-queue
  double retention_hours = 168;       ///< finished jobs older than this are deleted
  double retention_bytes = 10e9;      ///< oldest finished results deleted past this total
  std::string cors_origin;            ///< Access-Control-Allow-Origin; empty = no CORS headers
  std::string glint_executable;       ///< this program (the table routes run its CLI)
  std::string token;                  ///< from GLINT_API_TOKEN only (never a flag: it would show in ps)

  /// For the start-up line (the token shown only as set / not set).
  nlohmann::json describe() const;
};

}  // namespace glint::service
