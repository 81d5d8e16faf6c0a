// Light-curve jobs: POST /v1/lightcurves (a glint.scenario/1 document), GET/DELETE
// /v1/jobs/{id}, and the results GET /v1/lightcurves/{id}[/plot.png|/frames/{frame}].
#include <cstdio>
#include <optional>
#include <regex>

#include "server/pipeline/object_assets.hpp"
#include "server/scenario/scenario_check.hpp"
#include "server/service/api_error.hpp"
#include "server/service/request_checks.hpp"
#include "server/service/service_context.hpp"
#include "server/service/work_budget.hpp"

namespace glint::service {

namespace {

std::string checked_id(const PathParams& p) {
  const std::string& id = p.at("id");
  if (!is_job_id(id)) throw ApiError(400, "invalid_id", "expected a job id of 32 hexadecimal digits", "id");
  return id;
}

/// The job, finished successfully, or 404 / 409 saying why its results are not there.
void require_done(ServiceContext& ctx, const std::string& id) {
  auto rec = ctx.store.get(id);
  if (!rec || rec->kind != "lightcurve") throw ApiError(404, "unknown_job", "no light-curve job with id '" + id + "'", "id");
  if (rec->state != JobState::done)
    throw ApiError(409, "job_not_done", std::string("the job is ") + to_string(rec->state) + "; results exist once it is done", "id");
}

bool wants_csv(const http::HttpRequest& req) {
  const std::string f = req.query_value("format");
  if (!f.empty() && f != "csv" && f != "json")
    throw ApiError(400, "invalid_value", "expected csv or json, got '" + f.substr(0, 40) + "'", "format");
  if (f == "csv") return true;
  if (f == "json") return false;
  const std::string accept = req.header("accept");
  return accept.find("text/csv") != std::string::npos && accept.find("application/json") == std::string::npos;
}

bool flag_true(const http::HttpRequest& req, const std::string& name) {
  const std::string v = req.query_value(name);
  if (v.empty() || v == "false" || v == "0") return false;
  if (v == "true" || v == "1") return true;
  throw ApiError(400, "invalid_value", "expected true or false, got '" + v.substr(0, 40) + "'", name);
}

}  // namespace

void add_job_routes(Router& r, ServiceContext& ctx) {
  r.add("POST", "/v1/lightcurves", [&ctx](const http::HttpRequest& req, const PathParams&) {
    const bool wait = flag_true(req, "wait");
    const nlohmann::json doc = parse_body(req.body);
    refuse_file_references(doc);
    const server::Scenario sc = server::parse_scenario(doc);
    // The reference checks build the object (model, materials, BVHs): kept for the run, and for
    // the next submission of the same /object and /render.
    std::shared_ptr<const server::ObjectAssets> assets = ctx.assets.find(sc);
    std::optional<server::ScenarioReferences> refs;
    if (assets) server::check_curve_references(sc, ctx.config.assets_dir);
    else refs = server::check_scenario_references(sc, ctx.config.assets_dir);
    check_work_budget(server::estimate_work(sc), ctx.config.max_work_samples, "this scenario", "--max-work-samples");
    if (!assets) {
      assets = server::build_object_assets(sc, std::move(refs->object), 1);  // 1 thread, as run_simulation
      ctx.assets.put(assets);
    }
    const std::string id = ctx.jobs.submit(doc, sc.time.offsets_s.size(), "lightcurve", assets);
    // Waiting holds a handler thread, so only as many requests as the render queue may wait.
    if (wait && ctx.waiters.fetch_add(1) < std::max(1, ctx.config.render_queue)) {
      ctx.jobs.wait_final(id, ctx.config.wait_s);
    }
    if (wait) ctx.waiters.fetch_sub(1);
    nlohmann::json job = ctx.jobs.view(id);
    if (wait && job["state"] == "done") {
      nlohmann::json out = {{"job", job},
                            {"lightcurve", nlohmann::json::parse(read_whole_file(ctx.jobs.result_dir(id) + "/lightcurve.json",
                                                                                 "the light curve"))}};
      return json_response(200, out);
    }
    http::HttpResponse res = json_response(202, job);
    res.headers.emplace_back("Location", "/v1/jobs/" + id);
    return res;
  });

  r.add("GET", "/v1/jobs/{id}", [&ctx](const http::HttpRequest&, const PathParams& p) {
    return json_response(200, ctx.jobs.view(checked_id(p)));
  });

  r.add("DELETE", "/v1/jobs/{id}", [&ctx](const http::HttpRequest&, const PathParams& p) {
    const std::string id = checked_id(p);
    ctx.jobs.cancel(id);
    nlohmann::json v = ctx.jobs.view(id);
    return json_response(v["state"] == "cancelled" ? 200 : 202, v);
  });

  r.add("GET", "/v1/lightcurves/{id}", [&ctx](const http::HttpRequest& req, const PathParams& p) {
    const std::string id = checked_id(p);
    require_done(ctx, id);
    const std::string dir = ctx.jobs.result_dir(id);
    if (wants_csv(req)) return file_response(dir + "/lightcurve.csv", "text/csv", "the light-curve table");
    return file_response(dir + "/lightcurve.json", "application/json", "the light curve");
  });

  r.add("GET", "/v1/lightcurves/{id}/plot.png", [&ctx](const http::HttpRequest&, const PathParams& p) {
    const std::string id = checked_id(p);
    require_done(ctx, id);
    return file_response(ctx.jobs.result_dir(id) + "/lightcurve.png", "image/png",
                         "the plot (the scenario set outputs.plot to false)");
  });

  r.add("GET", "/v1/lightcurves/{id}/frames/{frame}", [&ctx](const http::HttpRequest&, const PathParams& p) {
    const std::string id = checked_id(p);
    static const std::regex frame_name("([0-9]{1,9})\\.(png|exr)");
    std::smatch m;
    const std::string& frame = p.at("frame");
    if (!std::regex_match(frame, m, frame_name))
      throw ApiError(400, "invalid_frame", "expected an epoch index and an extension, e.g. 12.png or 12.exr", "frame");
    require_done(ctx, id);
    char name[64];
    std::snprintf(name, sizeof name, "/frames/frame_%06llu.%s", std::stoull(m[1].str()), m[2].str().c_str());
    return file_response(ctx.jobs.result_dir(id) + name, m[2] == "png" ? "image/png" : "image/x-exr",
                         "frame " + frame + " (frames are written every outputs.frames_every epochs)");
  });
}

}  // namespace glint::service
