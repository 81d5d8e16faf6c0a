// POST /v1/render: one frame, as `glint render` — either {"scenario": {...}, "epoch_utc"?} (the
// view the light-curve pipeline renders at that epoch) or {"model", "sun_dir_body",
// "obs_dir_body", ...} (body-frame directions). Answers JSON (per-band intensity, 1σ, and the
// magnitude when "range_m" is given or the scenario fixes it), or the image with
// Accept: image/png | image/x-exr. ?engine=pathtrace|raster picks the engine through the one
// factory (make_render_engine); ?view=shaded|normals|parts|wire|overlay answers the raster
// engine's debug view as PNG (as `glint render --view`, the same code: server/cli/debug_view).
#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "dynamics/util/json_reader.hpp"
#include "renderer/film/image_io.hpp"
#include "renderer/integrator/make_render_engine.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/photometry/magnitude.hpp"
#include "server/cli/debug_view.hpp"
#include "server/cli/render_model.hpp"
#include "server/pipeline/scenario_objects.hpp"
#include "server/scenario/scenario_variant.hpp"
#include "server/output/lightcurve_row.hpp"
#include "server/pipeline/simulation.hpp"
#include "server/scenario/scenario_check.hpp"
#include "server/service/api_error.hpp"
#include "server/service/render_cache.hpp"
#include "server/service/request_checks.hpp"
#include "server/service/service_context.hpp"
#include "server/service/work_budget.hpp"

namespace glint::service {

namespace {

using nlohmann::json;

enum class Answer { json, png, exr };

Answer answer_of(const http::HttpRequest& req) {
  const std::string a = req.header("accept");
  if (a.find("image/png") != std::string::npos) return Answer::png;
  if (a.find("image/x-exr") != std::string::npos) return Answer::exr;
  return Answer::json;
}

Eigen::Vector3d direction(JsonReader& r, const std::string& key) {
  const auto v = r.get_numbers(key, 3);
  const Eigen::Vector3d d(v[0], v[1], v[2]);
  if (!std::isfinite(d.norm()) || d.norm() == 0.0) r.fail(key, ErrorCode::invalid_value, "expected a non-zero finite direction");
  return d.normalized();
}

// ?engine= and ?view=, checked before any work (400 naming the parameter).
struct EngineChoice {
  std::string engine;  ///< "" = the scenario's (scenario mode) or the default
  std::string view;    ///< "" = no debug view
};

EngineChoice engine_choice(const http::HttpRequest& req, Answer a) {
  EngineChoice c;
  c.engine = req.query_value("engine");
  c.view = req.query_value("view");
  if (!c.engine.empty()) {
    const auto& names = render::render_engine_names();
    if (std::find(names.begin(), names.end(), c.engine) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw ApiError(400, "invalid_value", "unknown engine '" + c.engine.substr(0, 40) + "'; expected one of: " + list, "engine");
    }
  }
  if (!c.view.empty()) {
    if (!c.engine.empty() && c.engine != "raster")
      throw ApiError(400, "invalid_value", "debug views come from the raster engine (engine=raster)", "view");
    cli::check_debug_view(c.view, "view");
    if (a == Answer::exr) throw ApiError(400, "invalid_value", "a debug view is a PNG image (Accept: image/png)", "view");
    c.engine = "raster";
  }
  return c;
}

// The engine's settings check, its errors named as the request names them: the ?engine=
// parameter, or the settings key under `prefix` ("/" for a model body, "/scenario/render/").
void validate_engine(const std::string& engine, const render::RenderSettings& s, const std::string& prefix) {
  try {
    render::validate_engine_settings(engine, s);
  } catch (const InputError& e) {
    throw InputError(e.code(), e.where() == "render.engine" ? "engine" : prefix + e.where(), e.message());
  }
}

struct Rendered {
  render::RenderSettings settings;
  render::RenderResult result;
  render::FrameImages images;
  std::string model;
  Eigen::Vector3d sun, obs;
  std::optional<double> range_m;
  std::optional<server::LightCurveRow> row;  ///< scenario mode, JSON answer
  json extra = json::object();
  std::string engine = render::setting::engine_default;
  std::optional<cli::DebugImage> debug;  ///< ?view=
};

Rendered render_model_view(ServiceContext& ctx, const json& body, bool with_images, const EngineChoice& choice) {
  JsonReader r(body, "");
  Rendered out;
  if (!choice.engine.empty()) out.engine = choice.engine;
  out.model = r.get_string("model");
  check_name(out.model, "/model");
  out.sun = direction(r, "sun_dir_body");
  out.obs = direction(r, "obs_dir_body");
  if (out.sun.cross(out.obs).norm() < 1e-9)
    r.fail("obs_dir_body", ErrorCode::invalid_value,
           "is parallel to sun_dir_body (phase angle 0° or 180°): the phase plane is undefined; tilt one direction slightly");
  render::RenderSettings s;
  s.spp = 16;
  s.bands = r.has("bands") ? r.get_strings("bands", 1) : std::vector<std::string>{"V"};
  if (auto v = r.opt_int("spp", 1, 1 << 20)) s.spp = static_cast<int>(*v);
  if (auto v = r.opt_number("target_noise", Range::non_negative())) s.target_rel_noise = *v;
  if (auto v = r.opt_int("max_spp", 1, 1 << 20)) s.max_spp = static_cast<int>(*v);
  if (auto v = r.opt_int("max_depth", 1, 64)) s.max_depth = static_cast<int>(*v);
  if (auto v = r.opt_int("resolution", 1, 1 << 14)) s.resolution = static_cast<int>(*v);
  if (auto v = r.opt_int("seed", 0, std::numeric_limits<std::int64_t>::max())) s.seed = static_cast<std::uint64_t>(*v);
  out.range_m = r.opt_number("range_m", Range::positive());
  std::string articulation;
  if (auto a = r.opt_object("articulation")) {
    for (const auto& [joint, deg] : body.at("articulation").items()) {
      check_name(joint, "/articulation");
      const double v = a->get_number(joint);
      articulation += (articulation.empty() ? "" : ",") + joint + "=" + std::to_string(v);
    }
    a->finish();
  }
  r.finish();
  validate_engine(out.engine, s, "/");
  check_work_budget(frame_work(s.resolution, s.target_rel_noise > 0 ? std::max(s.spp, s.max_spp) : s.spp),
                    ctx.config.max_render_samples, "this render", "--max-render-samples");
  const std::string key = nlohmann::json{{"engine", out.engine},
                                         {"model", out.model},
                                         {"articulation", articulation},
                                         {"sun", {out.sun.x(), out.sun.y(), out.sun.z()}},  // Sun-tracking joints
                                         {"bands", s.bands},
                                         {"spp", s.spp},
                                         {"target_noise", s.target_rel_noise},
                                         {"max_spp", s.max_spp},
                                         {"max_depth", s.max_depth},
                                         {"resolution", s.resolution},
                                         {"seed", s.seed}}
                              .dump();
  const auto view_of = ctx.renders.get(key, [&] {
    auto pv = std::make_shared<PreparedView>();
    cli::GlobalOptions g;
    g.assets_dir = ctx.config.assets_dir;
    try {
      cli::RenderModel rm = cli::load_render_model(g, out.model, articulation, out.sun);
      pv->model = std::move(rm.model);
      pv->pose = std::move(rm.pose);
      pv->angles = std::move(rm.angles);
    } catch (const InputError& e) {  // the CLI names its flags; over HTTP the fields
      throw InputError(e.code(), e.where() == "--model" ? "/model" : e.where() == "--articulation" ? "/articulation" : e.where(),
                       e.message());
    }
    pv->materials = render::MaterialLibrary::load_directory(ctx.config.assets_dir + "/materials");
    pv->engine = render::make_render_engine(out.engine, pv->model, pv->materials, s);
    return std::shared_ptr<const PreparedView>(std::move(pv));
  });
  out.settings = s;
  render::ViewGeometry view{out.sun, out.obs, std::nullopt};
  if (!choice.view.empty()) {
    const double phase_deg = std::acos(std::clamp(out.sun.dot(out.obs), -1.0, 1.0)) * 180.0 / M_PI;
    out.debug = cli::draw_debug_image(choice.view, "view", view_of->model, view_of->materials, s, view_of->pose, view,
                                      cli::model_overlay_text(out.model, phase_deg, view_of->angles));
    return out;
  }
  out.result = view_of->engine->render(view_of->pose, view, {}, with_images ? &out.images : nullptr);
  return out;
}

Rendered render_scenario_view(ServiceContext& ctx, const json& body, bool with_images, const EngineChoice& choice) {
  JsonReader r(body, "");
  const json& doc = r.raw("scenario");
  refuse_file_references(doc, "/scenario");
  server::Scenario sc = [&] {
    try {
      return server::parse_scenario(doc);
    } catch (const InputError& e) {
      throw InputError(e.code(), "/scenario" + e.where(), e.message());
    }
  }();
  if (auto epoch = r.opt_string("epoch_utc")) {
    restrict_to_epoch(sc, parse_iso8601_utc(*epoch, "/epoch_utc"), "/epoch_utc");
  } else {
    sc.time.offsets_s.resize(1);
  }
  r.finish();
  if (!choice.engine.empty()) {
    validate_engine(choice.engine, sc.render, "/scenario/render/");
    sc.render.engine = choice.engine;
  }
  server::check_scenario_references(sc, ctx.config.assets_dir);
  check_work_budget(server::estimate_work(sc), ctx.config.max_render_samples, "this render", "--max-render-samples");
  server::Simulation sim(sc, server::SimulationOptions{ctx.config.assets_dir, 0});
  Rendered out;
  out.engine = sc.render.engine;
  out.settings = server::render_settings(sc.render);
  out.model = sc.object.model;
  out.extra["epoch_utc"] = format_iso8601_utc(sc.time.start + sc.time.offsets_s.front());
  if (!choice.view.empty()) {
    const server::Simulation::Frame f = sim.render_frame(0, nullptr);
    out.debug = cli::draw_debug_image(choice.view, "view", sim.model(), sim.materials(), sc.render, f.pose,
                                      {f.sun_dir_body, f.obs_dir_body, std::nullopt}, cli::frame_overlay_text(sc, f));
    return out;
  }
  if (with_images) {
    server::Simulation::Frame f = sim.render_frame(0, &out.images);
    out.result = f.result;
    out.sun = f.sun_dir_body;
    out.obs = f.obs_dir_body;
    return out;
  }
  // JSON: the row the light curve computes at this epoch (geometry, shadow, magnitudes).
  out.row = sim.compute_row(0);
  out.sun = Eigen::Vector3d(out.row->sun_dir_body[0], out.row->sun_dir_body[1], out.row->sun_dir_body[2]);
  out.obs = Eigen::Vector3d(out.row->obs_dir_body[0], out.row->obs_dir_body[1], out.row->obs_dir_body[2]);
  out.extra["range_m"] = out.row->range_m;
  out.extra["flags"] = server::format_flags(out.row->flags);
  return out;
}

json summary(ServiceContext& ctx, const Rendered& x) {
  json out = x.extra;
  out["engine"] = x.engine;
  out["model"] = x.model;
  out["phase_angle_deg"] = std::acos(std::clamp(x.sun.dot(x.obs), -1.0, 1.0)) * 180.0 / M_PI;
  out["sun_dir_body"] = {x.sun.x(), x.sun.y(), x.sun.z()};
  out["obs_dir_body"] = {x.obs.x(), x.obs.y(), x.obs.z()};
  const auto bands = render::load_bands(ctx.config.assets_dir);
  json bj = json::object();
  for (std::size_t b = 0; b < x.settings.bands.size(); ++b) {
    json e;
    if (x.row) {  // the light-curve row: magnitudes as `glint simulate` writes them
      const server::BandSample& bs = x.row->bands[b];
      auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(); };
      e = {{"intensity_m2", opt(bs.intensity_m2)}, {"intensity_sigma_m2", opt(bs.intensity_sigma_m2)},
           {"mag", opt(bs.mag)}, {"mag_sigma", opt(bs.mag_sigma)}};
    } else {
      e = {{"intensity_m2", x.result.bands[b].intensity_m2},
           {"intensity_sigma_m2", x.result.bands[b].sigma_m2},
           {"samples", x.result.bands[b].samples}};
    }
    if (x.range_m && !x.row) {
      render::PhotometryInput in;
      in.intensity_m2 = x.result.bands[b].intensity_m2;
      in.intensity_sigma_m2 = x.result.bands[b].sigma_m2;
      in.range_m = *x.range_m;
      const auto m = render::apparent_magnitude(render::find_band(bands, x.settings.bands[b]), in);
      e["mag"] = m ? json(m->mag) : json();
      e["mag_sigma"] = m ? json(m->sigma_mag) : json();
    }
    bj[x.settings.bands[b]] = e;
  }
  out["bands"] = bj;
  if (!x.row) {
    out["render_s"] = x.result.render_s;
    out["spp"] = x.result.spp;
    out["width"] = x.result.width;
    out["height"] = x.result.height;
    out["frame_area_m2"] = x.result.frame_area_m2;
    out["rays"] = x.result.rays;
  }
  out["seed"] = x.settings.seed;
  return out;
}

// The image codecs write files: encode into the data directory's tmp/ and read it back.
http::HttpResponse image_response(ServiceContext& ctx, const Rendered& x, Answer a) {
  const std::string base = ctx.config.data_dir + "/tmp/render-" + new_job_id();
  const std::string path = base + (a == Answer::png ? ".png" : ".exr");
  std::vector<std::string> written;
  http::HttpResponse res;
  try {
    written = render::write_frame(path, x.images, {});
    res.content_type = a == Answer::png ? "image/png" : "image/x-exr";
    res.body = read_whole_file(written.at(0), "the encoded image");
    if (written.size() > 1) res.headers.emplace_back("X-Glint-Band", x.settings.bands.front());
  } catch (...) {
    for (const auto& f : written) std::filesystem::remove(f);
    throw;
  }
  for (const auto& f : written) std::filesystem::remove(f);
  return res;
}

// A debug view as PNG (the codec writes a file: encode in tmp/ and read it back).
http::HttpResponse view_response(ServiceContext& ctx, const cli::DebugImage& img, const std::string& view) {
  const std::string path = ctx.config.data_dir + "/tmp/view-" + new_job_id() + ".png";
  http::HttpResponse res;
  try {
    render::write_png_rgb(path, img.width, img.height, img.rgb);
    res.body = read_whole_file(path, "the encoded view");
  } catch (...) {
    std::filesystem::remove(path);
    throw;
  }
  std::filesystem::remove(path);
  res.content_type = "image/png";
  res.headers.emplace_back("X-Glint-View", view);
  return res;
}

}  // namespace

void add_render_routes(Router& r, ServiceContext& ctx) {
  r.add("POST", "/v1/render", [&ctx](const http::HttpRequest& req, const PathParams&) {
    const json body = parse_body(req.body);
    if (!body.is_object()) throw ApiError(400, "wrong_type", "expected a JSON object", "");
    const Answer a = answer_of(req);
    const EngineChoice choice = engine_choice(req, a);
    AdmissionGate::Ticket ticket = enter_gate(ctx);
    const auto t0 = std::chrono::steady_clock::now();
    const bool images = a != Answer::json && choice.view.empty();
    const Rendered x = body.contains("scenario") ? render_scenario_view(ctx, body, images, choice)
                                                 : render_model_view(ctx, body, images, choice);
    ctx.metrics.observe_compute("render", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (x.debug) return view_response(ctx, *x.debug, choice.view);
    if (a == Answer::json) return json_response(200, summary(ctx, x));
    return image_response(ctx, x, a);
  });
}

}  // namespace glint::service
