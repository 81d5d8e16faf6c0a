// Survey jobs: POST /v1/surveys (a glint.survey/1 document with its base scenario inline),
// progress and cancellation through /v1/jobs/{id}, and the summary `glint survey` writes:
// GET /v1/surveys/{id} (survey.json, or survey.csv with ?format=csv / Accept: text/csv) and
// GET /v1/surveys/{id}/{file} (survey.csv, survey.json, histogram_{dominant,second}.{csv,png}).
#include <map>
#include <set>

#include "server/scenario/scenario_check.hpp"
#include "server/scenario/work_budget.hpp"
#include "server/service/api_error.hpp"
#include "server/service/request_checks.hpp"
#include "server/service/service_context.hpp"
#include "server/service/work_budget.hpp"
#include "server/survey/survey_spec.hpp"

namespace glint::service {

namespace {

using nlohmann::json;

// What the service checks before queueing a survey: no file reference (a base given as a path,
// or a key naming a file anywhere), the survey itself, every curve's scenario, the references
// of every distinct object (and of every curve's orbit and site), and the summed work budget.
server::SurveySpec checked_survey(ServiceContext& ctx, const json& doc) {
  if (!doc.is_object()) throw ApiError(400, "wrong_type", "expected a glint.survey/1 object", "");
  if (doc.contains("base") && doc["base"].is_string())
    throw ApiError(400, "file_reference_refused",
                   "names a file on the server; over HTTP a survey must carry its base scenario inline (use the "
                   "command line for files)",
                   "/base");
  refuse_file_references(doc);
  const server::SurveySpec spec = server::parse_survey(doc, "");
  server::WorkEstimate total;
  std::set<std::string> objects_checked;
  for (std::size_t i = 0; i < spec.curve_count(); ++i) {
    try {
      const server::Scenario sc = server::parse_scenario(server::survey_curve(spec, i).scenario);
      const std::string object = sc.source.value("object", json()).dump() + sc.source.value("render", json()).dump();
      if (objects_checked.insert(object).second) server::check_object_references(sc, ctx.config.assets_dir);
      server::check_curve_references(sc, ctx.config.assets_dir);
      const server::WorkEstimate w = server::estimate_work(sc);
      total.epochs += w.epochs;
      total.exposure_samples = std::max(total.exposure_samples, w.exposure_samples);
      total.pixels = std::max(total.pixels, w.pixels);
      total.samples_per_pixel = std::max(total.samples_per_pixel, w.samples_per_pixel);
      total.path_samples += w.path_samples;
    } catch (const InputError& e) {
      throw InputError(e.code(), "curve " + std::to_string(i) + " " + e.where(), e.message() + " (after applying the variations)");
    }
  }
  check_work_budget(total, ctx.config.max_work_samples,
                    "this survey (" + std::to_string(spec.curve_count()) + " curves, summed; factors are the largest)",
                    "--max-work-samples");
  return spec;
}

std::string checked_id(const PathParams& p) {
  const std::string& id = p.at("id");
  if (!is_job_id(id)) throw ApiError(400, "invalid_id", "expected a job id of 32 hexadecimal digits", "id");
  return id;
}

void require_done_survey(ServiceContext& ctx, const std::string& id) {
  auto rec = ctx.store.get(id);
  if (!rec || rec->kind != "survey") throw ApiError(404, "unknown_job", "no survey job with id '" + id + "'", "id");
  if (rec->state != JobState::done)
    throw ApiError(409, "job_not_done", std::string("the survey is ") + to_string(rec->state) + "; results exist once it is done", "id");
}

bool flag_true(const http::HttpRequest& req, const std::string& name) {
  const std::string v = req.query_value(name);
  if (v.empty() || v == "false" || v == "0") return false;
  if (v == "true" || v == "1") return true;
  throw ApiError(400, "invalid_value", "expected true or false, got '" + v.substr(0, 40) + "'", name);
}

const std::map<std::string, std::string>& summary_files() {
  static const std::map<std::string, std::string> files = {
      {"survey.csv", "text/csv"},
      {"survey.json", "application/json"},
      {"histogram_dominant.csv", "text/csv"},
      {"histogram_dominant.png", "image/png"},
      {"histogram_second.csv", "text/csv"},
      {"histogram_second.png", "image/png"}};
  return files;
}

}  // namespace

void add_survey_routes(Router& r, ServiceContext& ctx) {
  r.add("POST", "/v1/surveys", [&ctx](const http::HttpRequest& req, const PathParams&) {
    const bool wait = flag_true(req, "wait");
    const json doc = parse_body(req.body);
    const server::SurveySpec spec = checked_survey(ctx, doc);
    const std::string id = ctx.jobs.submit(doc, spec.curve_count(), "survey");
    if (wait && ctx.waiters.fetch_add(1) < std::max(1, ctx.config.render_queue)) ctx.jobs.wait_final(id, ctx.config.wait_s);
    if (wait) ctx.waiters.fetch_sub(1);
    json job = ctx.jobs.view(id);
    if (wait && job["state"] == "done") {
      const json summary = json::parse(read_whole_file(ctx.jobs.result_dir(id) + "/survey.json", "the survey summary"));
      return json_response(200, json{{"job", job}, {"survey", summary}});
    }
    http::HttpResponse res = json_response(202, job);
    res.headers.emplace_back("Location", "/v1/jobs/" + id);
    return res;
  });

  r.add("GET", "/v1/surveys/{id}", [&ctx](const http::HttpRequest& req, const PathParams& p) {
    const std::string id = checked_id(p);
    const std::string f = req.query_value("format");
    if (!f.empty() && f != "csv" && f != "json")
      throw ApiError(400, "invalid_value", "expected csv or json, got '" + f.substr(0, 40) + "'", "format");
    const std::string accept = req.header("accept");
    const bool csv = f == "csv" || (f.empty() && accept.find("text/csv") != std::string::npos &&
                                    accept.find("application/json") == std::string::npos);
    require_done_survey(ctx, id);
    const std::string dir = ctx.jobs.result_dir(id);
    if (csv) return file_response(dir + "/survey.csv", "text/csv", "the survey table");
    return file_response(dir + "/survey.json", "application/json", "the survey summary");
  });

  r.add("GET", "/v1/surveys/{id}/{file}", [&ctx](const http::HttpRequest&, const PathParams& p) {
    const std::string id = checked_id(p);
    const auto& files = summary_files();
    const auto it = files.find(p.at("file"));
    if (it == files.end()) {
      std::string list;
      for (const auto& [name, type] : files) list += (list.empty() ? "" : ", ") + name;
      throw ApiError(400, "invalid_name", "expected one of " + list, "file");
    }
    require_done_survey(ctx, id);
    return file_response(ctx.jobs.result_dir(id) + "/" + it->first, it->second, it->first);
  });
}

}  // namespace glint::service
