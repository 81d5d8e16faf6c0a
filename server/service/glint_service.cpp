#include "server/service/glint_service.hpp"

#include <chrono>
#include <filesystem>

#include "server/service/api_error.hpp"
#include "server/service/service_context.hpp"

namespace glint::service {

bool constant_time_equal(const std::string& a, const std::string& b) {
  // Always walks the longer length; the length difference is folded in, not returned early.
  const std::size_t n = std::max(a.size(), b.size());
  unsigned diff = static_cast<unsigned>(a.size() ^ b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned>(x ^ y);
  }
  return diff == 0;
}

struct GlintService::Impl {
  ServiceConfig config;
  JobStore store;
  Metrics metrics;
  JobManager jobs;
  AdmissionGate gate;
  std::atomic<int> waiters{0};
  RenderCache renders{8};
  ObjectAssetsCache assets;
  ServiceContext ctx;
  Router router;

  explicit Impl(const ServiceConfig& c)
      : config(c),
        store(c.data_dir + "/jobs.sqlite"),
        jobs(c, store, metrics),
        gate(std::max(1, c.render_slots), std::max(0, c.render_queue)),
        assets(static_cast<std::size_t>(std::max(0, c.asset_cache))),
        ctx{c, store, jobs, metrics, gate, waiters, renders, assets} {
    add_health_routes(router, ctx);
    add_job_routes(router, ctx);
    add_render_routes(router, ctx);
    add_catalog_routes(router, ctx);
    add_table_routes(router, ctx);
    add_survey_routes(router, ctx);
  }
};

GlintService::GlintService(ServiceConfig config) {
  std::error_code ec;
  std::filesystem::create_directories(config.data_dir, ec);
  if (ec) throw InputError(ErrorCode::io_error, "--data-dir", "cannot create " + config.data_dir + ": " + ec.message());
  impl_ = std::make_unique<Impl>(config);
}

GlintService::~GlintService() = default;

void GlintService::start() { impl_->jobs.start(); }
void GlintService::shutdown(double grace_s) { impl_->jobs.shutdown(grace_s); }

std::vector<std::pair<std::string, std::string>> GlintService::routes() const { return impl_->router.routes(); }

http::HttpResponse GlintService::handle(const http::HttpRequest& req) {
  std::string route;
  http::HttpResponse res;
  const auto& cfg = impl_->config;
  const bool health = req.path == "/healthz" || req.path == "/readyz";
  if (!cfg.cors_origin.empty() && req.method == "OPTIONS") {
    route = "(cors preflight)";
    res.status = 204;
    res.content_type = "text/plain";
    res.headers = {{"Access-Control-Allow-Methods", "GET, POST, DELETE, OPTIONS"},
                   {"Access-Control-Allow-Headers", "Authorization, Content-Type, Accept"},
                   {"Access-Control-Max-Age", "600"}};
  } else if (!cfg.token.empty() && !health &&
             !constant_time_equal(req.header("authorization"), "Bearer " + cfg.token)) {
    route = "(unauthorised)";
    res = error_response(401, "unauthorized", "a valid bearer token is required (Authorization: Bearer <GLINT_API_TOKEN>)");
    res.headers.emplace_back("WWW-Authenticate", "Bearer");
  } else if (req.body_too_large) {
    route = "(body too large)";
    res = error_response(413, "body_too_large",
                         "the request body exceeds this server's limit of " + std::to_string(cfg.max_body_bytes) +
                             " bytes (--max-body-bytes)");
  } else {
    res = guarded([&] { return impl_->router.dispatch(req, &route); });
    if (res.status == 429) {
      bool has = false;
      for (const auto& h : res.headers) has = has || h.first == "Retry-After";
      if (!has) res.headers.emplace_back("Retry-After", std::to_string(impl_->jobs.retry_after_s()));
    }
  }
  if (!cfg.cors_origin.empty()) {
    res.headers.emplace_back("Access-Control-Allow-Origin", cfg.cors_origin);
    res.headers.emplace_back("Vary", "Origin");
  }
  if (req.method == "HEAD") res.body.clear();
  impl_->metrics.count_request(req.method, route, res.status);
  return res;
}

}  // namespace glint::service
