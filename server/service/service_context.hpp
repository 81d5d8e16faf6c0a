#pragma once
// What route handlers share: the configuration, the job store and manager, the metrics and
// the gate for synchronous work. Owned by GlintService.
#include <string>

#include "server/service/admission_gate.hpp"
#include "server/service/assets_cache.hpp"
#include "server/service/job_manager.hpp"
#include "server/service/job_store.hpp"
#include "server/service/metrics.hpp"
#include "server/service/render_cache.hpp"
#include "server/service/router.hpp"
#include "server/service/service_config.hpp"

namespace glint::service {

struct ServiceContext {
  ServiceConfig config;
  JobStore& store;
  JobManager& jobs;
  Metrics& metrics;
  AdmissionGate& gate;
  std::atomic<int>& waiters;  ///< requests blocked in ?wait=true
  RenderCache& renders;       ///< prepared model views of POST /v1/render
  ObjectAssetsCache& assets;  ///< object assets of recent POST /v1/lightcurves
};

/// A slot of the synchronous-work gate, or ApiError 429 (the caller adds Retry-After).
AdmissionGate::Ticket enter_gate(ServiceContext& ctx);
/// Reads a whole file (ApiError 404 naming `what` when absent).
std::string read_whole_file(const std::string& path, const std::string& what);
/// A response with a file's bytes.
http::HttpResponse file_response(const std::string& path, const std::string& content_type, const std::string& what);

void add_health_routes(Router& r, ServiceContext& ctx);
void add_job_routes(Router& r, ServiceContext& ctx);
void add_render_routes(Router& r, ServiceContext& ctx);
void add_catalog_routes(Router& r, ServiceContext& ctx);
void add_table_routes(Router& r, ServiceContext& ctx);
void add_survey_routes(Router& r, ServiceContext& ctx);

}  // namespace glint::service
