// GET /healthz (the process answers), /readyz (it takes work), /metrics (Prometheus text),
// /v1/openapi.json (the committed document, compiled in).
#include "glint/openapi_json.hpp"
#include "server/service/api_error.hpp"
#include "server/service/service_context.hpp"

namespace glint::service {

void add_health_routes(Router& r, ServiceContext& ctx) {
  r.add("GET", "/healthz", [](const http::HttpRequest&, const PathParams&) {
    return json_response(200, {{"status", "ok"}});
  });
  r.add("GET", "/readyz", [&ctx](const http::HttpRequest&, const PathParams&) {
    if (!ctx.jobs.accepting()) return error_response(503, "shutting_down", "the server is shutting down");
    return json_response(200, {{"status", "ready"},
                               {"queue_length", ctx.jobs.queue_length()},
                               {"queue_capacity", ctx.config.queue},
                               {"running_jobs", ctx.jobs.running()}});
  });
  r.add("GET", "/metrics", [&ctx](const http::HttpRequest&, const PathParams&) {
    std::string t = ctx.metrics.text();
    t += "# HELP glint_jobs Light-curve jobs in the store, by state.\n# TYPE glint_jobs gauge\n";
    for (const auto& [state, n] : ctx.store.counts())
      t += "glint_jobs{state=\"" + std::string(to_string(state)) + "\"} " + std::to_string(n) + "\n";
    t += "# HELP glint_queue_length Jobs waiting for a worker.\n# TYPE glint_queue_length gauge\n";
    t += "glint_queue_length " + std::to_string(ctx.jobs.queue_length()) + "\n";
    t += "# HELP glint_sync_in_flight Synchronous renders and tables running and waiting.\n# TYPE glint_sync_in_flight gauge\n";
    t += "glint_sync_in_flight{phase=\"running\"} " + std::to_string(ctx.gate.running()) + "\n";
    t += "glint_sync_in_flight{phase=\"waiting\"} " + std::to_string(ctx.gate.waiting()) + "\n";
    http::HttpResponse res;
    res.content_type = "text/plain; version=0.0.4";
    res.body = std::move(t);
    return res;
  });
  r.add("GET", "/v1/openapi.json", [](const http::HttpRequest&, const PathParams&) {
    http::HttpResponse res;
    res.body = kOpenApiJson;
    return res;
  });
}

}  // namespace glint::service
