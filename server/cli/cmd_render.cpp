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
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "dynamics/core/error.hpp"
#include "renderer/film/image_io.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/scene/primitives.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"
#include "server/cli/output_file.hpp"
#include "server/pipeline/scenario_objects.hpp"
#include "server/pipeline/simulation.hpp"
#include "server/cli/render_model.hpp"

namespace glint::cli {

namespace {

using nlohmann::json;
using namespace glint::render;

struct RenderOptions {
  std::string scenario, epoch;
  std::string engine = "pathtrace";
  std::string model;
  std::string sun_dir, obs_dir;
  std::string articulation;
  std::string bands = "V";
  RenderSettings settings = flag_defaults();  ///< the flags bind straight to the renderer's settings
  int threads = 0;
  OutputOptions out;
  double exposure = 0.0;
  bool false_colour = false;
  bool variance = false;
  std::string earth_dir;
  double earth_distance_m = 0.0;

  static RenderSettings flag_defaults() {
    RenderSettings d;
    d.spp = 16;
    return d;
  }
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

// Settings errors name the CLI flag instead of the struct field.
std::string flag_of(const std::string& field) {
  if (field == "target_rel_noise") return "--target-noise";
  if (field == "max_spp") return "--max-spp";
  if (field == "max_depth") return "--max-depth";
  if (field == "earth_albedo") return "--earth-albedo";
  return "--" + field;
}

json summary(const std::string& engine, const std::string& model, const RenderSettings& s, const RenderResult& r,
             const Eigen::Vector3d& sun, const Eigen::Vector3d& obs, std::uint64_t seed) {
  json out;
  out["engine"] = engine;
  out["model"] = model;
  out["phase_angle_deg"] = std::acos(std::clamp(sun.dot(obs), -1.0, 1.0)) * 180.0 / M_PI;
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
  return out;
}

ImageOptions image_options(const RenderOptions& o) {
  ImageOptions io;
  io.exposure = o.exposure;
  io.false_colour = o.false_colour;
  io.variance = o.variance;
  return io;
}

// --scenario F [--epoch T]: the view the light-curve pipeline renders at that epoch (geometry,
// light time, attitude, articulation), with the scenario's render settings.
void run_scenario(const GlobalOptions& g, const RenderOptions& o) {
  server::Scenario sc = server::load_scenario_file(o.scenario);
  if (!o.epoch.empty()) {
    sc.time.start = parse_iso8601_utc(o.epoch, "--epoch");
    sc.time.offsets_s = {0.0};
  }
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(o.threads));
  server::Simulation sim(sc, server::SimulationOptions{assets_dir(g), o.threads});
  FrameImages images;
  server::Simulation::Frame f = sim.render_frame(0, o.out.out.empty() ? nullptr : &images);
  json out = summary("pathtrace", sc.object.model, server::render_settings(sc.render), f.result, f.sun_dir_body,
                     f.obs_dir_body, sc.render.seed);
  out["epoch_utc"] = format_iso8601_utc(sc.time.start);
  if (!o.out.out.empty())  // temporary names, renamed once every image is written
    out["images"] = write_images_via_temp(o.out.out, "--out", [&](const std::string& t) { return write_frame(t, images, image_options(o)); });
  std::cout << out.dump(2) << "\n";
}

void run(const GlobalOptions& g, const RenderOptions& o) {
  if (!o.out.out.empty()) check_output_path(o.out.out, "--out");  // before any rendering: exit 2, as every command
  if (!o.scenario.empty()) return run_scenario(g, o);
  if (!o.epoch.empty()) throw InputError(ErrorCode::missing_field, "--epoch", "needs --scenario");
  for (auto [value, flag] : {std::pair{&o.model, "--model"}, {&o.sun_dir, "--sun-dir"}, {&o.obs_dir, "--obs-dir"}})
    if (value->empty()) throw InputError(ErrorCode::missing_field, flag, "required (or give --scenario F [--epoch T])");
  if (o.engine != "pathtrace")
    throw InputError(ErrorCode::invalid_value, "--engine", "unknown engine '" + o.engine + "' (available: pathtrace)");
  const Eigen::Vector3d sun = parse_vector(o.sun_dir, "--sun-dir");
  const Eigen::Vector3d obs = parse_vector(o.obs_dir, "--obs-dir");
  // The image's orientation is set by the phase plane (Sun direction projected on the image),
  // which (anti)parallel directions leave undefined.
  if (sun.cross(obs).norm() < 1e-9)
    throw InputError(ErrorCode::invalid_value, "--obs-dir", "is parallel to --sun-dir (phase angle 0° or 180°): the phase "
                                                   "plane is undefined; tilt one direction slightly");
  RenderSettings s = o.settings;
  s.bands = split(o.bands);
  try {
    validate_render_settings(s);
  } catch (const InputError& e) {
    throw InputError(e.code(), flag_of(e.where()), e.message());
  }
  ViewGeometry view{sun, obs, std::nullopt};
  if (s.earthshine) {
    if (o.earth_dir.empty() || !(o.earth_distance_m > 0.0))
      throw InputError(ErrorCode::missing_field, "--earthshine", "needs --earth-dir and --earth-distance-m");
    view.earth = EarthshineGeometry{parse_vector(o.earth_dir, "--earth-dir"), o.earth_distance_m, 6378137.0};
    if (!(o.earth_distance_m > view.earth->earth_radius_m))
      throw InputError(ErrorCode::invalid_value, "--earth-distance-m", "must exceed the Earth radius (6378137 m)");
  }

  const MaterialLibrary materials = MaterialLibrary::load_directory(assets_dir(g) + "/materials");
  const RenderModel rm = load_render_model(g, o.model, o.articulation, sun);
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<size_t>(o.threads));
  const auto engine = make_path_tracer(rm.model, materials, s);
  FrameImages images;
  const RenderResult r = engine->render(rm.pose, view, 0, o.out.out.empty() ? nullptr : &images);

  json out = summary(o.engine, o.model, s, r, sun, obs, s.seed);
  if (!o.out.out.empty())  // temporary names, renamed once every image is written
    out["images"] = write_images_via_temp(o.out.out, "--out", [&](const std::string& t) { return write_frame(t, images, image_options(o)); });
  std::cout << out.dump(2) << "\n";
}

}  // namespace

Command add_render_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render one view of a model; print per-band intensity (JSON)");
  cmd->add_option("--engine", o->engine, "Rendering engine (pathtrace)")->capture_default_str();
  auto* scen = cmd->add_option("--scenario", o->scenario, "Render the view a scenario sees (instead of --model/--sun-dir/--obs-dir)")
                   ->check(CLI::ExistingFile);
  cmd->add_option("--epoch", o->epoch, "With --scenario: ISO-8601 UTC instant (default: the scenario's first epoch)");
  auto* model = cmd->add_option("--model", o->model, "Model name (assets/models/NAME) or builtin:sphere|plate|cube|vgroove|mirror_sphere");
  auto* sun = cmd->add_option("--sun-dir", o->sun_dir, "Direction to the Sun, body frame, x,y,z");
  auto* obs = cmd->add_option("--obs-dir", o->obs_dir, "Direction to the observer, body frame, x,y,z");
  scen->excludes(model)->excludes(sun)->excludes(obs);
  cmd->add_option("--articulation", o->articulation, "Joint angles joint=deg,... (default: the model's)");
  cmd->add_option("--bands", o->bands, "Bands, comma-separated (U B V R I g r i z clear)")->capture_default_str();
  cmd->add_option("--spp", o->settings.spp, "Samples per pixel (even; first pass with --target-noise)")->capture_default_str();
  cmd->add_option("--target-noise", o->settings.target_rel_noise, "Adaptive: target 1σ relative error per band (0 = off)");
  cmd->add_option("--max-spp", o->settings.max_spp, "Adaptive: samples per pixel budget")->capture_default_str();
  cmd->add_option("--max-depth", o->settings.max_depth, "Surface interactions per path (1 = direct only)")->capture_default_str();
  cmd->add_option("--resolution", o->settings.resolution, "Pixels on the longer image side")->capture_default_str();
  add_compute_options(*cmd, o->threads, o->settings.seed);
  add_output_options(*cmd, o->out, false);
  cmd->add_option("--exposure", o->exposure, "PNG: radiance [1/sr] mapped to white (0 = automatic)");
  cmd->add_flag("--false-colour", o->false_colour, "PNG: inferno colour map of log radiance");
  cmd->add_flag("--variance", o->variance, "EXR: also write variance and sample-count images");
  cmd->add_flag("--earthshine", o->settings.earthshine, "Add light from the sunlit Earth (Lambertian sphere)");
  cmd->add_option("--earth-dir", o->earth_dir, "Direction to the Earth centre, body frame, x,y,z");
  cmd->add_option("--earth-distance-m", o->earth_distance_m, "Distance to the Earth centre [m]");
  cmd->add_option("--earth-albedo", o->settings.earth_albedo, "Lambertian Earth albedo")->capture_default_str();
  return {cmd, [&global, o] { run(global, *o); }};
}

}  // namespace glint::cli
