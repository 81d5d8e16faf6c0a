#pragma once
// Scenario v1 ("glint.scenario/1"): what to simulate — object, orbit, observer, time grid,
// attitude, rendering, observing limits and outputs. The format is documented in
// docs/scenario.md and assets/schema/scenario-1.schema.json. parse_scenario() checks types,
// ranges and cross-field rules and rejects unknown keys; every error names a JSON pointer.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "dynamics/util/json_parse.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/time/epoch.hpp"
#include "renderer/model/model.hpp"
#include "renderer/integrator/render_settings.hpp"
#include "dynamics/util/json_parse.hpp"

namespace glint::server {

inline constexpr const char* kScenarioSchema = "glint.scenario/1";

struct ArticulationSpec {
  using Law = render::ArticulationLaw;  // parsed once, with the model files' names
  Law law = Law::fixed;
  double angle_rad = 0.0;                    ///< [rad] for fixed
  std::vector<double> table_t_s;             ///< [s] since start, increasing, for table
  std::vector<double> table_angle_rad;       ///< [rad] for table
};

struct ObjectSpec {
  std::string model;                                        ///< model or preset name (glint models)
  std::map<std::string, ArticulationSpec> articulation;     ///< by joint name; others keep defaults
  std::map<std::string, std::string> material_overrides;    ///< part name -> material name
  std::optional<Eigen::Matrix3d> inertia_kgm2;              ///< [kg m^2] body frame, about com
};

struct OrbitSpec {
  enum class Kind { tle, state };
  Kind kind = Kind::tle;
  std::vector<std::string> tle_lines;   ///< 2 or 3 lines (name line optional)
  Epoch state_epoch;                    ///< for a state vector
  Eigen::Vector3d r_gcrs_m = Eigen::Vector3d::Zero();    ///< [m] GCRS
  Eigen::Vector3d v_gcrs_mps = Eigen::Vector3d::Zero();  ///< [m/s] GCRS
};

struct ObserverSpec {
  std::optional<std::string> site;      ///< named site from assets/sites.json
  double lat_deg = 0.0, lon_deg = 0.0;  ///< [deg] WGS-84 geodetic, when no site
  double alt_m = 0.0;                   ///< [m] above the ellipsoid
};

struct TimeSpec {
  Epoch start;                     ///< first epoch (UTC in the file)
  std::vector<double> offsets_s;   ///< [s] each epoch since start, increasing
  double exposure_s = 0.0;         ///< [s] 0: instantaneous
  int exposure_samples = 0;        ///< sub-samples per exposure (0: automatic)
};

struct AttitudeSpec {
  AttitudeModel model = AttitudeModel::torque_free;  ///< to_string() for output
  nlohmann::json settings;    ///< the whole attitude object, parsed by the attitude layer
};

/// The scenario's "render" object: the engine name and its settings (names, defaults and
/// ranges from renderer/integrator/render_settings.hpp, shared with `glint render`).
struct RenderSpec : render::RenderSettings {
  std::string engine = render::setting::engine_default;  ///< render_engine_names()
};

struct ObservingSpec {
  double min_elevation_deg = 10.0;      ///< [deg] below: flagged below_min_elevation
  double max_sun_elevation_deg = -12.0; ///< [deg] Sun above at the site: flagged daylight
  bool extinction = false;              ///< apply k_band × airmass
};

struct OutputSpec {
  int frames_every = 0;            ///< write frame images every k epochs (0: none)
  std::string frame_format = "png";///< png | exr | both
  int overlay_every = 0;           ///< write the raster engine's overlay view every k epochs (0: none)
  int overlay_resolution = 512;    ///< [px] side of the (square) overlay images
  bool plot = true;                ///< lightcurve.png
};

struct Scenario {
  std::string name;
  std::string description;
  ObjectSpec object;
  OrbitSpec orbit;
  ObserverSpec observer;
  TimeSpec time;
  AttitudeSpec attitude;
  RenderSpec render;
  ObservingSpec observing;
  OutputSpec outputs;
  nlohmann::json source;   ///< the document as given (echoed into outputs)
  std::string base_dir;    ///< folder relative paths resolve against (the scenario file's; "" = current)
};

/// Parses and validates a scenario document (schema-level: types, ranges, cross-field rules).
/// Relative file paths in it (attitude tables) resolve against `base_dir` (the scenario file's
/// folder; empty: the current folder).
Scenario parse_scenario(const nlohmann::json& document, const std::string& base_dir = "");
/// Reads a file (JSON syntax errors name line and column) and parses it.
Scenario load_scenario_file(const std::string& path);
/// Strict JSON text parsing (depth limit, duplicate keys): dynamics/util/json_parse.hpp.
using glint::parse_json_text;

/// Upper bound on epochs in one scenario (memory and time guard; surveys split larger work).
inline constexpr std::size_t kMaxEpochs = 10'000'000;

}  // namespace glint::server
