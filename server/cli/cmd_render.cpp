// `glint render`: renders one view of a model and prints the per-band intensity as JSON.
//
//   glint render --model NAME --sun-dir x,y,z --obs-dir x,y,z [--bands V,R] [--spp N |
//                --target-noise 0.01 [--max-spp N]] [--max-depth D] [--resolution R]
//                [--articulation joint=deg,...] [--seed S] [--threads T] [--out f.exr|f.png]
//
// Directions are in the body frame (normalised here). Output contract (docs/renderer.md):
//   {"bands": {"V": {"intensity_m2", "intensity_sigma_m2", "samples"}, ...}, "render_s", ...}
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "dynamics/core/constants.hpp"
#include "dynamics/core/error.hpp"
#include "renderer/film/image_io.hpp"
#include "renderer/integrator/make_render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/scene/primitives.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/debug_view.hpp"
#include "server/cli/global_options.hpp"
#include "server/cli/output_file.hpp"
#include "server/pipeline/scenario_objects.hpp"
#include "server/scenario/scenario_variant.hpp"
#include "server/pipeline/simulation.hpp"
#include "server/cli/render_model.hpp"

namespace glint::cli {

namespace {

using nlohmann::json;
using namespace glint::render;


struct RenderOptions {
  std::string scenario, epoch;
  std::string engine;  ///< "" = the scenario's, else setting::engine_default
  std::string model;
  std::string sun_dir, obs_dir;
  std::string articulation;
  std::string bands = "V";
  RenderSettings settings;  ///< the flags bind straight to the renderer's settings (defaults: its table)
  int threads = 0;
  OutputOptions out;
  double exposure = 0.0;
  bool false_colour = false;
  bool variance = false;
  std::string view;  ///< debug view (raster engine): shaded | normals | parts | wire | overlay
  std::string earth_dir;
  double earth_distance_m = 0.0;
};

Eigen::Vector3d parse_vector(const std::string& text, const std::string& flag) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw InputError(ErrorCode::invalid_value, flag, "trailing characters");
    } catch (const std::exception&) {
      throw InputError(ErrorCode::invalid_value, flag, "expected three numbers x,y,z, got '" + text + "'");
    }
  }
  if (v.size() != 3) throw InputError(ErrorCode::invalid_value, flag, "expected three numbers x,y,z, got '" + text + "'");
  const Eigen::Vector3d d(v[0], v[1], v[2]);
  if (!std::isfinite(d.norm()) || d.norm() == 0.0)
    throw InputError(ErrorCode::invalid_value, flag, "expected a non-zero finite direction, got '" + text + "'");
  return d.normalized();
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Settings errors name the CLI flag instead of the table key ("render.engine": --engine).
[[noreturn]] void rethrow_as_flag(const InputError& e) {
  throw InputError(e.code(), e.where() == "render.engine" ? "--engine" : flag_of_setting(e.where()), e.message());
}

json summary(const std::string& engine, const std::string& model, const RenderSettings& s, const RenderResult& r,
             const Eigen::Vector3d& sun, const Eigen::Vector3d& obs, std::uint64_t seed) {
  json out;
  out["engine"] = engine;
  out["model"] = model;
  out["phase_angle_deg"] = std::acos(std::clamp(sun.dot(obs), -1.0, 1.0)) * 180.0 / kPi;
  out["sun_dir_body"] = {sun.x(), sun.y(), sun.z()};
  out["obs_dir_body"] = {obs.x(), obs.y(), obs.z()};
  json bands = json::object();
  for (size_t b = 0; b < s.bands.size(); ++b)
    bands[s.bands[b]] = {{"intensity_m2", r.bands[b].intensity_m2},
                         {"intensity_sigma_m2", r.bands[b].sigma_m2},
                         {"samples", r.bands[b].samples}};
  out["bands"] = bands;
  out["render_s"] = r.render_s;
  out["spp"] = r.spp;
  out["width"] = r.width;
  out["height"] = r.height;
  out["frame_area_m2"] = r.frame_area_m2;
  out["rays"] = r.rays;
  out["seed"] = seed;
  // adaptive mode that ended above its target in some band: the σ is honest, the target unmet
  out["noise_target_missed"] = r.noise_target_missed;
  if (r.noise_target_missed)
    std::cerr << "glint render: warning: noise_target_missed: the adaptive render stopped (max_spp " << s.max_spp
              << ") above the target relative noise " << s.target_rel_noise << "; the reported sigma is the achieved one\n";
  return out;
}

ImageOptions image_options(const RenderOptions& o) {
  ImageOptions io;
  io.exposure = o.exposure;
  io.false_colour = o.false_colour;
  io.variance = o.variance;
  return io;
}

// --view: one debug image from the raster engine, written as PNG; the JSON names it.
void draw_debug_view(const RenderOptions& o, const Model& model, const MaterialLibrary& materials,
                     const RenderSettings& s, const Pose& pose, const ViewGeometry& view, const OverlayText& text, json& out) {
  check_debug_view(o.view, "--view");
  if (o.out.out.empty()) throw InputError(ErrorCode::missing_field, "--out", "--view needs --out FILE.png");
  if (std::filesystem::path(o.out.out).extension() != ".png")
    throw InputError(ErrorCode::invalid_value, "--out", "a view is written as PNG: expected FILE.png, got '" + o.out.out + "'");
  const DebugImage img = draw_debug_image(o.view, "--view", model, materials, s, pose, view, text);
  write_png_rgb(o.out.out, img.width, img.height, img.rgb);
  out["view"] = o.view;
  out["images"] = {o.out.out};
  out["view_s"] = img.view_s;
}

// --scenario F [--epoch T]: the view the light-curve pipeline renders at that epoch (geometry,
// light time, attitude, articulation), with the scenario's render settings.
void run_scenario(const GlobalOptions& g, const RenderOptions& o) {
  server::Scenario sc = server::load_scenario_file(o.scenario);
  if (!o.engine.empty()) {
    try {
      validate_engine_settings(o.engine, sc.render);
    } catch (const InputError& e) {
      rethrow_as_flag(e);
    }
    sc.render.engine = o.engine;
  }
  if (!o.epoch.empty()) {
    server::restrict_to_epoch(sc, parse_iso8601_utc(o.epoch, "--epoch"), "--epoch");
  }
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(o.threads));
  server::Simulation sim(sc, server::SimulationOptions{assets_dir(g), o.threads});
  FrameImages images;
  const bool want_images = !o.out.out.empty() && o.view.empty();
  server::Simulation::Frame f = sim.render_frame(0, want_images ? &images : nullptr);
  json out = summary(sc.render.engine, sc.object.model, sc.render, f.result, f.sun_dir_body, f.obs_dir_body,
                     sc.render.seed);
  out["epoch_utc"] = format_iso8601_utc(f.epoch);
  if (!o.view.empty()) {
    const OverlayText t = frame_overlay_text(sc, f);
    draw_debug_view(o, sim.model(), sim.assets()->materials, sc.render, f.pose, {f.sun_dir_body, f.obs_dir_body, std::nullopt},
                    t, out);
  } else if (!o.out.out.empty()) {
    out["images"] = write_images_via_temp(o.out.out, "--out", [&](const std::string& t) { return write_frame(t, images, image_options(o)); });
  }
  std::cout << out.dump(2) << "\n";
}

void run(const GlobalOptions& g, const RenderOptions& o) {
  if (!o.out.out.empty()) check_output_path(o.out.out, "--out");  // before any rendering: exit 2, as every command
  if (!o.scenario.empty()) return run_scenario(g, o);
  if (!o.epoch.empty()) throw InputError(ErrorCode::missing_field, "--epoch", "needs --scenario");
  for (auto [value, flag] : {std::pair{&o.model, "--model"}, {&o.sun_dir, "--sun-dir"}, {&o.obs_dir, "--obs-dir"}})
    if (value->empty()) throw InputError(ErrorCode::missing_field, flag, "required (or give --scenario F [--epoch T])");
  // (Anti)parallel Sun and observer directions are legitimate (zero phase): the camera then
  // picks a deterministic image "up" (OrthoCamera).
  const Eigen::Vector3d sun = parse_vector(o.sun_dir, "--sun-dir");
  const Eigen::Vector3d obs = parse_vector(o.obs_dir, "--obs-dir");
  const std::string engine_name = !o.engine.empty() ? o.engine : !o.view.empty() ? "raster" : setting::engine_default;
  if (!o.view.empty() && engine_name != "raster")
    throw InputError(ErrorCode::invalid_value, "--view", "debug views come from the raster engine (--engine raster)");
  RenderSettings s = o.settings;
  s.bands = split(o.bands);
  try {
    validate_engine_settings(engine_name, s);
  } catch (const InputError& e) {
    rethrow_as_flag(e);
  }
  ViewGeometry view{sun, obs, std::nullopt};
  if (s.earthshine) {
    if (o.earth_dir.empty() || !(o.earth_distance_m > 0.0))
      throw InputError(ErrorCode::missing_field, "--earthshine", "needs --earth-dir and --earth-distance-m");
    view.earth = EarthshineGeometry{parse_vector(o.earth_dir, "--earth-dir"), o.earth_distance_m, kEarthEquatorialRadius_m};
    if (!(o.earth_distance_m > view.earth->earth_radius_m))
      throw InputError(ErrorCode::invalid_value, "--earth-distance-m", "must exceed the Earth radius (6378137 m)");
  }

  const MaterialLibrary materials = MaterialLibrary::load_directory(assets_dir(g) + "/materials");
  const RenderModel rm = load_render_model(g, o.model, o.articulation, sun);
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<size_t>(o.threads));
  if (!o.view.empty()) {
    json out = summary(engine_name, o.model, s, RenderResult{std::vector<BandIntensity>(s.bands.size()), 0, 0, 0, 0, 0, 0},
                       sun, obs, s.seed);
    const OverlayText t = model_overlay_text(o.model, out["phase_angle_deg"].get<double>(), rm.angles);
    draw_debug_view(o, rm.model, materials, s, rm.pose, view, t, out);
    out.erase("bands"), out.erase("render_s"), out.erase("spp"), out.erase("rays");
    std::cout << out.dump(2) << "\n";
    return;
  }
  const auto engine = make_render_engine(engine_name, rm.model, materials, s);
  FrameImages images;
  const RenderResult r = engine->render(rm.pose, view, 0, o.out.out.empty() ? nullptr : &images);

  json out = summary(engine_name, o.model, s, r, sun, obs, s.seed);
  if (!o.out.out.empty()) out["images"] = write_images_via_temp(o.out.out, "--out", [&](const std::string& t) { return write_frame(t, images, image_options(o)); });
  std::cout << out.dump(2) << "\n";
}

}  // namespace

Command add_render_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render one view of a model; print per-band intensity (JSON)");
  std::string engines;
  for (const auto& n : render_engine_names()) engines += (engines.empty() ? "" : ", ") + n;
  cmd->add_option("--engine", o->engine, "Rendering engine (" + engines + "; default pathtrace, or the scenario's)");
  auto* scen = cmd->add_option("--scenario", o->scenario, "Render the view a scenario sees (instead of --model/--sun-dir/--obs-dir)")
                   ->check(CLI::ExistingFile);
  cmd->add_option("--epoch", o->epoch, "With --scenario: ISO-8601 UTC instant within the scenario's timeline (default: its first epoch)");
  auto* model = cmd->add_option("--model", o->model, "Model name (assets/models/NAME) or builtin:sphere|plate|cube|vgroove|mirror_sphere");
  auto* sun = cmd->add_option("--sun-dir", o->sun_dir, "Direction to the Sun, body frame, x,y,z");
  auto* obs = cmd->add_option("--obs-dir", o->obs_dir, "Direction to the observer, body frame, x,y,z");
  scen->excludes(model)->excludes(sun)->excludes(obs);
  cmd->add_option("--articulation", o->articulation, "Joint angles joint=deg,... (default: the model's)");
  cmd->add_option("--bands", o->bands, "Bands, comma-separated (U B V R I g r i z clear)")->capture_default_str();
  // Names, defaults and ranges: the renderer's table (render_settings.hpp), shared with scenarios;
  // the ranges are checked by validate_engine_settings so the message matches a scenario's.
  cmd->add_option(setting::spp.flag, o->settings.spp, setting::spp.help)->capture_default_str();
  cmd->add_option(setting::target_noise.flag, o->settings.target_rel_noise, setting::target_noise.help)->capture_default_str();
  cmd->add_option(setting::max_spp.flag, o->settings.max_spp, setting::max_spp.help)->capture_default_str();
  cmd->add_option(setting::max_depth.flag, o->settings.max_depth, setting::max_depth.help)->capture_default_str();
  cmd->add_option(setting::resolution.flag, o->settings.resolution, setting::resolution.help)->capture_default_str();
  add_compute_options(*cmd, o->threads, o->settings.seed);
  add_output_options(*cmd, o->out, false);
  std::string views;
  for (const auto& n : debug_view_list()) views += (views.empty() ? "" : "|") + n;
  cmd->add_option("--view", o->view, "Debug view from the raster engine (" + views + "), written to --out FILE.png");
  cmd->add_option("--exposure", o->exposure, "PNG: radiance [1/sr] mapped to white (0 = automatic)");
  cmd->add_flag("--false-colour", o->false_colour, "PNG: inferno colour map of log radiance");
  cmd->add_flag("--variance", o->variance, "EXR: also write variance and sample-count images");
  cmd->add_flag("--earthshine", o->settings.earthshine, "Add light from the sunlit Earth (Lambertian sphere)");
  cmd->add_option("--earth-dir", o->earth_dir, "Direction to the Earth centre, body frame, x,y,z");
  cmd->add_option("--earth-distance-m", o->earth_distance_m, "Distance to the Earth centre [m]");
  cmd->add_option(setting::earth_albedo.flag, o->settings.earth_albedo, setting::earth_albedo.help)->capture_default_str();
  return {cmd, [&global, o] { run(global, *o); }};
}

}  // namespace glint::cli
