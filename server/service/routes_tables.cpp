// POST /v1/geometry and /v1/attitude: the tables of `glint geometry --scenario` and
// `glint attitude`, for a glint.scenario/1 body, as JSON (default) or CSV (?format=csv or
// Accept: text/csv). The scenario is checked here first (precise 400s), then the CLI itself
// computes the table in a child process.
#include <chrono>
#include <filesystem>
#include <fstream>

#include "server/scenario/scenario_check.hpp"
#include "server/service/api_error.hpp"
#include "server/service/cli_subprocess.hpp"
#include "server/service/request_checks.hpp"
#include "server/service/service_context.hpp"

namespace glint::service {

namespace {

std::string table_format(const http::HttpRequest& req) {
  const std::string f = req.query_value("format");
  if (!f.empty() && f != "csv" && f != "json")
    throw ApiError(400, "invalid_value", "expected csv or json, got '" + f.substr(0, 40) + "'", "format");
  if (!f.empty()) return f;
  return req.header("accept").find("text/csv") != std::string::npos ? "csv" : "json";
}

http::HttpResponse run_table(ServiceContext& ctx, const http::HttpRequest& req, const std::string& command) {
  const std::string format = table_format(req);
  const nlohmann::json doc = parse_body(req.body);
  refuse_file_references(doc);
  const server::Scenario sc = server::parse_scenario(doc);
  server::check_scenario_references(sc, ctx.config.assets_dir);
  if (sc.time.offsets_s.size() > ctx.config.max_table_rows)
    throw ApiError(422, "work_budget_exceeded",
                   "this table has " + std::to_string(sc.time.offsets_s.size()) + " rows, over this server's limit of " +
                       std::to_string(ctx.config.max_table_rows) + " (--max-table-rows)",
                   "/time");
  AdmissionGate::Ticket ticket = enter_gate(ctx);
  const std::string dir = ctx.config.data_dir + "/tmp/table-" + new_job_id();
  std::filesystem::create_directories(dir);
  struct Cleanup {
    std::string d;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  } cleanup{dir};
  {
    std::ofstream f(dir + "/scenario.json", std::ios::binary);
    f << doc.dump();
  }
  std::vector<std::string> args = {"--quiet", "--assets", ctx.config.assets_dir, command};
  if (command == "geometry") args.push_back("--scenario");
  args.insert(args.end(), {dir + "/scenario.json", "--format", format});
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult r = run_glint_cli(ctx.config.glint_executable, args, dir, ctx.config.request_timeout_s);
  ctx.metrics.observe_compute("table", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (r.timed_out)
    throw ApiError(503, "timeout", "the table took longer than this server's request timeout (--request-timeout-s)");
  if (r.exit_code == 2) throw ApiError(400, "invalid_input", r.err.substr(0, 2000));
  if (r.exit_code == 3) throw ApiError(500, "computation_failed", r.err.substr(0, 2000));
  if (r.exit_code != 0) throw ApiError(500, "internal", "the table command failed: " + r.err.substr(0, 2000));
  http::HttpResponse res;
  res.content_type = format == "csv" ? "text/csv" : "application/json";
  res.body = r.out;
  return res;
}

}  // namespace

void add_table_routes(Router& r, ServiceContext& ctx) {
  r.add("POST", "/v1/geometry", [&ctx](const http::HttpRequest& req, const PathParams&) {
    return run_table(ctx, req, "geometry");
  });
  r.add("POST", "/v1/attitude", [&ctx](const http::HttpRequest& req, const PathParams&) {
    return run_table(ctx, req, "attitude");
  });
}

}  // namespace glint::service
