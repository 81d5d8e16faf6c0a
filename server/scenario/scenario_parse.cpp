// Schema-level parsing of glint.scenario/1. Each section has its own small reader; all of them
// consume every key they accept and finish() rejects the rest.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dynamics/core/constants.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/util/json_parse.hpp"
#include "dynamics/util/json_reader.hpp"
#include "renderer/integrator/make_render_engine.hpp"
#include "server/scenario/scenario.hpp"

namespace glint::server {
namespace {

constexpr double kDeg = kPi / 180.0;

ArticulationSpec parse_articulation(JsonReader r) {
  ArticulationSpec a;
  a.law = r.get_enum_as<ArticulationSpec::Law>("law", render::articulation_law_names());
  if (a.law == ArticulationSpec::Law::fixed) {
    a.angle_rad = r.get_number("angle_deg", Range::closed(-360.0, 360.0)) * kDeg;
  } else if (a.law == ArticulationSpec::Law::table) {
    a.table_t_s = r.get_numbers("t_s", 0);  // the light curve's t_s; may start before 0 to cover an exposure
    std::vector<double> deg = r.get_numbers("angle_deg", 0, Range::closed(-360.0, 360.0));
    if (a.table_t_s.size() < 2) r.fail("t_s", ErrorCode::out_of_range, "a table needs at least 2 entries");
    if (deg.size() != a.table_t_s.size())
      r.fail("angle_deg", ErrorCode::inconsistent, "expected " + std::to_string(a.table_t_s.size()) + " angles (one per t_s entry), found " + std::to_string(deg.size()));
    for (size_t i = 1; i < a.table_t_s.size(); ++i)
      if (!(a.table_t_s[i] > a.table_t_s[i - 1]))
        throw InputError(ErrorCode::not_increasing, r.at("t_s") + "/" + std::to_string(i), "times must increase strictly");
    for (double d : deg) a.table_angle_rad.push_back(d * kDeg);
  }
  r.finish();
  return a;
}

Eigen::Matrix3d parse_inertia(JsonReader& r, const std::string& key) {
  const auto& v = r.raw(key);
  std::string p = r.at(key);
  if (!v.is_array() || v.size() != 3) throw InputError(ErrorCode::wrong_type, p, "expected a 3x3 array of numbers [kg m^2], found " + json_excerpt(v));
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_array() || v[i].size() != 3) throw InputError(ErrorCode::wrong_type, p + "/" + std::to_string(i), "expected a row of 3 numbers, found " + json_excerpt(v[i]));
    for (int j = 0; j < 3; ++j) m(i, j) = checked_number(v[i][j], p + "/" + std::to_string(i) + "/" + std::to_string(j), {});
  }
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * m.cwiseAbs().maxCoeff())
    throw InputError(ErrorCode::invalid_inertia, p, "inertia tensor must be symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
  Eigen::Vector3d ev = es.eigenvalues();
  if (!(ev.minCoeff() > 0.0)) throw InputError(ErrorCode::invalid_inertia, p, "inertia tensor must be positive definite (eigenvalues must be > 0)");
  // Triangle inequality of principal moments: any real mass distribution obeys it.
  if (ev(0) + ev(1) < ev(2) * (1.0 - 1e-12))
    throw InputError(ErrorCode::invalid_inertia, p, "principal moments violate I1 + I2 >= I3; no rigid body has this inertia");
  return m;
}

ObjectSpec parse_object(JsonReader r) {
  ObjectSpec o;
  o.model = r.get_string("model");
  if (o.model.empty()) r.fail("model", ErrorCode::invalid_value, "expected a model name (see `glint models`)");
  if (auto art = r.opt_object("articulation")) {
    const auto& raw = r.raw("articulation");
    for (auto it = raw.begin(); it != raw.end(); ++it) o.articulation[it.key()] = parse_articulation(art->object(it.key()));
    art->finish();
  }
  if (r.has("materials")) {
    const auto& m = r.raw("materials");
    require_object(m, r.at("materials"));
    for (auto it = m.begin(); it != m.end(); ++it) {
      if (!it.value().is_string())
        throw InputError(ErrorCode::wrong_type, json_pointer_append(r.at("materials"), it.key()), "expected a material name, found " + json_excerpt(it.value()));
      o.material_overrides[it.key()] = it.value().get<std::string>();
    }
  }
  if (r.has("inertia_kgm2")) o.inertia_kgm2 = parse_inertia(r, "inertia_kgm2");
  r.finish();
  return o;
}

// A state vector must describe a bound two-body orbit that stays above the Earth's surface:
// zero angular momentum (radial velocity) makes the Kepler solution degenerate, and an orbit
// whose perigee is inside the Earth is not one Glint can observe (docs/scenario.md).
void check_state_orbit(JsonReader& s, const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
  constexpr double kMuEarth = 3.986004418e14;      // m^3/s^2 (WGS 84 / EGM96)
  constexpr double kEarthEquatorialR_m = 6378137.0;  // WGS 84
  const double rn = r.norm(), vn = v.norm();
  if (rn < kEarthEquatorialR_m)
    s.fail("r_gcrs_m", ErrorCode::out_of_range, "position is inside the Earth (|r| = " + std::to_string(rn / 1e3) + " km < 6378.137 km); units are metres");
  if (!(vn > 0.0)) s.fail("v_gcrs_mps", ErrorCode::out_of_range, "velocity must be non-zero; units are m/s");
  const double h = r.cross(v).norm();
  if (h < 1e-9 * rn * vn)
    s.fail("v_gcrs_mps", ErrorCode::out_of_range, "velocity is parallel to the position (zero angular momentum): a radial trajectory is not an orbit");
  const double energy = 0.5 * vn * vn - kMuEarth / rn;
  if (energy >= 0.0)
    s.fail("v_gcrs_mps", ErrorCode::out_of_range, "not a bound orbit: specific energy " + std::to_string(energy) +
                                              " J/kg must be < 0 (|v| below escape speed " + std::to_string(std::sqrt(2 * kMuEarth / rn)) + " m/s)");
  const double a = -kMuEarth / (2.0 * energy);
  const double e = std::sqrt(std::max(0.0, 1.0 - h * h / (kMuEarth * a)));
  const double perigee_m = a * (1.0 - e);
  if (perigee_m < kEarthEquatorialR_m)
    s.fail("v_gcrs_mps", ErrorCode::out_of_range, "the orbit's perigee (" + std::to_string(perigee_m / 1e3) +
                                              " km from the centre) is below the Earth's surface (6378.137 km)");
}

OrbitSpec parse_orbit(JsonReader r) {
  OrbitSpec o;
  std::string kind = r.one_of({"tle", "state"});
  if (kind == "tle") {
    o.kind = OrbitSpec::Kind::tle;
    o.tle_lines = r.get_strings("tle", 2);
    if (o.tle_lines.size() > 3) r.fail("tle", ErrorCode::out_of_range, "expected 2 lines (or 3 with a name line), found " + std::to_string(o.tle_lines.size()));
  } else {
    o.kind = OrbitSpec::Kind::state;
    JsonReader s = r.object("state");
    o.state_epoch = parse_iso8601_utc(s.get_string("epoch_utc"), s.at("epoch_utc"));
    auto rv = s.get_numbers("r_gcrs_m", 3);
    auto vv = s.get_numbers("v_gcrs_mps", 3);
    o.r_gcrs_m = {rv[0], rv[1], rv[2]};
    o.v_gcrs_mps = {vv[0], vv[1], vv[2]};
    check_state_orbit(s, o.r_gcrs_m, o.v_gcrs_mps);
    s.finish();
  }
  r.finish();
  return o;
}

ObserverSpec parse_observer(JsonReader r) {
  ObserverSpec o;
  if (r.has("site")) {
    o.site = r.get_string("site");
    for (const char* k : {"lat_deg", "lon_deg", "alt_m"})
      if (r.has(k)) r.fail(k, ErrorCode::conflicting_fields, "give either \"site\" or lat_deg/lon_deg/alt_m, not both");
  } else {
    if (!r.has("lat_deg") && !r.has("lon_deg")) r.fail("", ErrorCode::missing_field, "expected \"site\" or \"lat_deg\", \"lon_deg\" (and optional \"alt_m\")");
    o.lat_deg = r.get_number("lat_deg", Range::closed(-90.0, 90.0));
    o.lon_deg = r.get_number("lon_deg", Range::closed(-180.0, 360.0));
    o.alt_m = r.get_number_or("alt_m", 0.0, Range::closed(-500.0, 10000.0));
  }
  r.finish();
  return o;
}

TimeSpec parse_time(JsonReader r) {
  TimeSpec t;
  if (r.has("epochs_utc")) {
    for (const char* k : {"start_utc", "duration_s", "cadence_s"})
      if (r.has(k)) r.fail(k, ErrorCode::conflicting_fields, "give either \"epochs_utc\" or start_utc/duration_s/cadence_s, not both");
    auto list = r.get_strings("epochs_utc", 1);
    if (list.size() > kMaxEpochs) r.fail("epochs_utc", ErrorCode::out_of_range, "at most " + std::to_string(kMaxEpochs) + " epochs");
    t.start = parse_iso8601_utc(list[0], r.at("epochs_utc") + "/0");
    t.offsets_s.push_back(0.0);
    for (size_t i = 1; i < list.size(); ++i) {
      std::string p = r.at("epochs_utc") + "/" + std::to_string(i);
      double dt = parse_iso8601_utc(list[i], p) - t.start;
      if (!(dt > t.offsets_s.back())) throw InputError(ErrorCode::not_increasing, p, "epochs must increase strictly, found \"" + list[i] + "\"");
      t.offsets_s.push_back(dt);
    }
  } else {
    t.start = parse_iso8601_utc(r.get_string("start_utc"), r.at("start_utc"));
    double duration = r.get_number("duration_s", Range::closed(0.0, 1e9));
    double cadence = r.get_number("cadence_s", Range::positive());
    if (cadence > duration && duration > 0.0)
      r.fail("cadence_s", ErrorCode::inconsistent, "cadence_s (" + json_excerpt(cadence) + ") must not exceed duration_s (" + json_excerpt(duration) + ")");
    double n = std::floor(duration / cadence + 1e-9) + 1.0;
    if (n > static_cast<double>(kMaxEpochs))
      r.fail("cadence_s", ErrorCode::out_of_range, "duration_s / cadence_s gives " + json_excerpt(n) + " epochs; at most " + std::to_string(kMaxEpochs));
    // Offsets as i * cadence (not accumulated) so long grids do not drift.
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) t.offsets_s.push_back(static_cast<double>(i) * cadence);
  }
  t.exposure_s = r.get_number_or("exposure_s", 0.0, Range::closed(0.0, 3600.0));
  t.exposure_samples = static_cast<int>(r.opt_int("exposure_samples", 1, 1000).value_or(0));
  if (t.exposure_samples > 0 && t.exposure_s == 0.0)
    r.fail("exposure_samples", ErrorCode::inconsistent, "exposure_samples needs exposure_s > 0");
  if (t.offsets_s.size() > 1) {
    double min_gap = 1e300;
    for (size_t i = 1; i < t.offsets_s.size(); ++i) min_gap = std::min(min_gap, t.offsets_s[i] - t.offsets_s[i - 1]);
    if (t.exposure_s > min_gap * (1.0 + 1e-12))
      r.fail("exposure_s", ErrorCode::inconsistent, "exposure_s (" + json_excerpt(t.exposure_s) + ") is longer than the spacing of the epochs (" + json_excerpt(min_gap) + " s); exposures would overlap");
  }
  r.finish();
  return t;
}

AttitudeSpec parse_attitude(JsonReader r, const nlohmann::json& raw) {
  AttitudeSpec a;
  a.model = r.get_enum_as<AttitudeModel>("model", attitude_model_names());
  a.settings = raw;  // the attitude layer reads (and strictly checks) the rest
  return a;
}

template <typename T>
T int_setting(JsonReader& r, const render::SettingSpec<T>& spec) {
  return static_cast<T>(r.opt_int(spec.key, spec.min, spec.max).value_or(spec.default_value));
}

double real_setting(JsonReader& r, const render::SettingSpec<double>& spec) {
  return r.get_number_or(spec.key, spec.default_value, Range::closed(spec.min, spec.max));
}

// Names, defaults and ranges come from the renderer's table (render_settings.hpp); the
// engine-specific rules (e.g. max_spp >= spp) are checked by validate_engine_settings
// in scenario_check, which names the same keys.
RenderSpec parse_render(JsonReader r) {
  namespace set = render::setting;
  RenderSpec s;
  s.engine = r.opt_enum("engine", render::render_engine_names()).value_or(set::engine_default);
  if (r.has("bands")) {
    s.bands = r.get_strings("bands", 1);
    for (size_t i = 0; i < s.bands.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (s.bands[i] == s.bands[j]) throw InputError(ErrorCode::duplicate, r.at("bands") + "/" + std::to_string(i), "band \"" + s.bands[i] + "\" is listed twice");
  }
  s.spp = int_setting(r, set::spp);
  s.target_rel_noise = real_setting(r, set::target_noise);
  s.max_spp = int_setting(r, set::max_spp);
  if (s.target_rel_noise > 0.0 && s.max_spp < s.spp)
    r.fail("max_spp", ErrorCode::inconsistent, "max_spp (" + std::to_string(s.max_spp) + ") must be >= spp (" + std::to_string(s.spp) + ")");
  s.max_depth = int_setting(r, set::max_depth);
  s.resolution = int_setting(r, set::resolution);
  s.seed = r.opt_uint64("seed").value_or(set::seed_default);
  s.earthshine = r.get_bool_or("earthshine", false);
  s.earth_albedo = real_setting(r, set::earth_albedo);
  r.finish();
  return s;
}

ObservingSpec parse_observing(JsonReader r) {
  ObservingSpec o;
  o.min_elevation_deg = r.get_number_or("min_elevation_deg", o.min_elevation_deg, Range::closed(-90.0, 90.0));
  o.max_sun_elevation_deg = r.get_number_or("max_sun_elevation_deg", o.max_sun_elevation_deg, Range::closed(-90.0, 90.0));
  o.extinction = r.get_bool_or("extinction", false);
  r.finish();
  return o;
}

OutputSpec parse_outputs(JsonReader r) {
  OutputSpec o;
  o.frames_every = static_cast<int>(r.opt_int("frames_every", 0, INT32_MAX).value_or(0));
  o.frame_format = r.opt_enum("frame_format", {"png", "exr", "both"}).value_or("png");
  o.overlay_every = static_cast<int>(r.opt_int("overlay_every", 0, INT32_MAX).value_or(0));
  o.overlay_resolution = static_cast<int>(r.opt_int("overlay_resolution", 64, 4096).value_or(o.overlay_resolution));
  o.plot = r.get_bool_or("plot", true);
  r.finish();
  return o;
}

}  // namespace

Scenario parse_scenario(const nlohmann::json& doc, const std::string& base_dir) {
  JsonReader r(doc, "");
  Scenario s;
  std::string schema = r.get_string("schema");
  if (schema != kScenarioSchema)
    r.fail("schema", ErrorCode::unsupported_format, std::string("expected \"") + kScenarioSchema + "\", found \"" + schema + "\"");
  s.name = r.opt_string("name").value_or("");
  s.description = r.opt_string("description").value_or("");
  s.object = parse_object(r.object("object"));
  s.orbit = parse_orbit(r.object("orbit"));
  s.observer = parse_observer(r.object("observer"));
  s.time = parse_time(r.object("time"));
  s.attitude = parse_attitude(r.object("attitude"), r.raw("attitude"));
  if (auto rr = r.opt_object("render")) s.render = parse_render(*rr);
  if (auto o = r.opt_object("observing")) s.observing = parse_observing(*o);
  if (auto o = r.opt_object("outputs")) s.outputs = parse_outputs(*o);
  r.finish();
  s.source = doc;
  // Relative file paths in a scenario resolve against the scenario file's folder, not the
  // current one (docs/scenario.md); the echoed source keeps what the user wrote.
  s.base_dir = base_dir;
  auto& a = s.attitude.settings;
  if (!base_dir.empty() && a.is_object() && a.contains("file") && a["file"].is_string()) {
    const std::filesystem::path f(a["file"].get<std::string>());
    if (f.is_relative() && !f.empty()) a["file"] = (std::filesystem::path(base_dir) / f).lexically_normal().string();
  }
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  return parse_scenario(parse_json_file(path, "scenario file"), std::filesystem::path(path).parent_path().string());
}

}  // namespace glint::server
