// `glint geometry`: one row of observation geometry per epoch (CSV or JSON), or, with --teme,
// raw SGP4 TEME states in the format of the verification output (tcppver.out).
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cmath>
#include <functional>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/core/constants.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "dynamics/core/log.hpp"
#include "dynamics/geometry/geometry.hpp"
#include "dynamics/orbit/orbit_propagator.hpp"
#include "dynamics/orbit/tle.hpp"
#include "dynamics/site/site.hpp"
#include "server/cli/commands.hpp"
#include "glint/version.hpp"
#include "server/cli/global_options.hpp"
#include "server/output/table_writer.hpp"
#include "server/cli/output_file.hpp"
#include "server/pipeline/scenario_objects.hpp"
#include "server/scenario/scenario_check.hpp"

namespace glint::cli {
namespace {
constexpr double kDeg = 180.0 / kPi;

struct GeometryArgs {
  std::vector<std::string> tle_lines;
  std::string tle_file;
  int norad = -1;
  std::string site;
  double lat_deg = std::nan(""), lon_deg = std::nan(""), alt_m = std::nan("");
  std::string start;
  double duration_s = 0.0;
  double cadence_s = 60.0;
  std::string eop_file;
  std::string spk_file;
  std::string mode = "i";
  bool no_light_time = false;
  bool teme = false;
  std::string minutes;
  std::string scenario;
  OutputOptions out;
  int threads = 0;
};

std::string read_file(const std::string& path, const std::string& flag) {
  return read_input_file(path, flag, "file");
}

Tle select_tle(const GeometryArgs& a) {
  if (!a.tle_lines.empty() && !a.tle_file.empty())
    throw InputError(ErrorCode::conflicting_fields, "--tle", "give either --tle L1 L2 or --tle-file F, not both");
  if (!a.tle_lines.empty()) return parse_tle(a.tle_lines, {true, "--tle", 1});
  if (a.tle_file.empty()) throw InputError(ErrorCode::missing_field, "--tle", "an element set is required: --tle L1 L2 or --tle-file F");
  auto sets = parse_tle_catalog(read_file(a.tle_file, "--tle-file"), {true, a.tle_file, 1});
  if (sets.empty()) throw InputError(ErrorCode::invalid_tle, a.tle_file, "no element set in the file");
  if (a.norad >= 0) {
    for (const auto& s : sets)
      if (s.catalog_number == a.norad) return s;
    throw InputError(ErrorCode::unknown_norad, "--norad", "no element set for catalogue number " + std::to_string(a.norad) + " in " + a.tle_file);
  }
  if (sets.size() > 1)
    throw InputError(ErrorCode::ambiguous, "--tle-file", std::to_string(sets.size()) + " element sets in " + a.tle_file + "; choose one with --norad N");
  return sets.front();
}

Site select_site(const GeometryArgs& a, const GlobalOptions& g) {
  bool explicit_coords = !std::isnan(a.lat_deg) || !std::isnan(a.lon_deg) || !std::isnan(a.alt_m);
  if (!a.site.empty() && explicit_coords)
    throw InputError(ErrorCode::conflicting_fields, "--site", "give either --site NAME or --lat-deg/--lon-deg/--alt-m, not both");
  if (!a.site.empty()) return find_site(assets_dir(g), a.site);
  if (!explicit_coords) throw InputError(ErrorCode::missing_field, "--site", "an observer is required: --site NAME or --lat-deg --lon-deg --alt-m");
  if (std::isnan(a.lat_deg) || std::isnan(a.lon_deg) || std::isnan(a.alt_m))
    throw InputError(ErrorCode::missing_field, "--lat-deg", "explicit coordinates need all of --lat-deg, --lon-deg and --alt-m");
  return Site::from_degrees("custom", a.lat_deg, a.lon_deg, a.alt_m, "--lat-deg/--lon-deg/--alt-m");
}

// Rows are computed and written this many at a time, so memory stays bounded for long spans.
constexpr std::size_t kGeometryChunk = 1 << 16;

// The geometry table (server/output/table_writer.hpp): one row per epoch; epoch_of(i) and t_s(i)
// give row i's epoch and grid offset.
void write_geometry(std::ostream& os, const GeometryCalculator& calc, const std::function<Epoch(std::size_t)>& epoch_of,
                    const std::function<double(std::size_t)>& t_s, std::size_t n, const std::string& format,
                    const nlohmann::json& metadata) {
  static const std::vector<std::string> cols = {
      "epoch_utc", "t_s", "r_sat_gcrs_x_m", "r_sat_gcrs_y_m", "r_sat_gcrs_z_m", "v_sat_gcrs_x_mps",
      "v_sat_gcrs_y_mps", "v_sat_gcrs_z_mps", "r_sun_gcrs_x_m", "r_sun_gcrs_y_m", "r_sun_gcrs_z_m",
      "r_obs_gcrs_x_m", "r_obs_gcrs_y_m", "r_obs_gcrs_z_m", "az_deg", "el_deg", "range_m", "airmass",
      "phase_angle_deg", "sunlit_fraction", "sun_el_deg", "light_time_s", "sat_to_sun_gcrs_x",
      "sat_to_sun_gcrs_y", "sat_to_sun_gcrs_z", "sat_to_obs_gcrs_x", "sat_to_obs_gcrs_y",
      "sat_to_obs_gcrs_z", "sun_range_m"};
  const server::TableText table(format == "json" ? server::TableFormat::json : server::TableFormat::csv,
                                "glint-geometry/1", cols);
  os << table.head();
  std::string line;
  std::vector<Epoch> epochs;
  for (std::size_t i0 = 0; i0 < n && os; i0 += kGeometryChunk) {  // a failed stream: commit() reports it
    epochs.clear();
    for (std::size_t i = i0; i < std::min(n, i0 + kGeometryChunk); ++i) epochs.push_back(epoch_of(i));
    const std::vector<EpochGeometry> rows = calc.at_many(epochs);
    for (size_t k = 0; k < rows.size(); ++k) {
      const EpochGeometry& g = rows[k];
      line.clear();
      auto row = table.row(line, i0 + k);
      row.text(format_iso8601_utc(g.t_obs, 6));
      row.number(t_s(i0 + k));
      for (int c = 0; c < 3; ++c) row.number(g.r_sat_gcrs_m[c]);
      for (int c = 0; c < 3; ++c) row.number(g.v_sat_gcrs_mps[c]);
      for (int c = 0; c < 3; ++c) row.number(g.r_sun_gcrs_m[c]);
      for (int c = 0; c < 3; ++c) row.number(g.r_obs_gcrs_m[c]);
      row.number(g.az_rad * kDeg);
      row.number(g.el_rad * kDeg);
      row.number(g.range_m);
      row.number(g.airmass);  // NaN below the horizon: no value
      row.number(g.phase_angle_rad * kDeg);
      row.number(g.sunlit_fraction);
      row.number(g.sun_el_rad * kDeg);
      row.number(g.light_time_s);
      for (int c = 0; c < 3; ++c) row.number(g.sat_to_sun_gcrs[c]);
      for (int c = 0; c < 3; ++c) row.number(g.sat_to_obs_gcrs[c]);
      row.number(g.sun_distance_m);
      row.end();
      os << line;
    }
  }
  os << table.tail(metadata);
}

// Most rows one --teme element set may print, as the normal path (docs/limits.md).
constexpr double kMaxGeometryRows = 1e8;

// A START:STOP:STEP range must end and must advance: a step below ulp(t) never does (issue #11, item 11).
void check_time_range(double start, double stop, double step, const std::string& where) {
  if (!std::isfinite(start) || !std::isfinite(stop) || !std::isfinite(step))
    throw InputError(ErrorCode::invalid_value, where, "start, stop and step must be finite numbers");
  const double n = std::floor((stop - start) / step) + 1.0;
  if (!(n <= kMaxGeometryRows))
    throw InputError(ErrorCode::invalid_value, where, "more than 1e8 rows requested (" + std::to_string(n) + "); lengthen the step");
  const double biggest = std::max(std::abs(start), std::abs(stop));
  if (biggest + step == biggest || start + step == start)
    throw InputError(ErrorCode::invalid_value, where, "the step is too small to advance the time (below the resolution of a double at " +
                                                 std::to_string(biggest) + " min)");
}

// Verification-driver time list (testcpp.cpp): 0 first, then start..stop by step, and stop itself.
std::vector<double> verification_times(double start, double stop, double step) {
  std::vector<double> t{0.0};
  double ts = start;
  while (ts <= stop) {
    if (!(ts == start && ts == 0.0)) t.push_back(ts);
    ts += step;
  }
  if (ts - stop < step - 1e-6) t.push_back(stop);
  return t;
}

void parse_minutes(const std::string& s, double& a, double& b, double& c) {
  char x = 0, y = 0;
  std::istringstream is(s);
  if (!(is >> a >> x >> b >> y >> c) || x != ':' || y != ':' || !(c > 0) || b < a)
    throw InputError(ErrorCode::invalid_value, "--minutes", "expected START:STOP:STEP in minutes with STEP > 0 and STOP ≥ START, got '" + printable(s) + "'");
  check_time_range(a, b, c, "--minutes");
}

void run_teme(const GeometryArgs& a, OutputFile& output) {
  if (a.tle_file.empty()) throw InputError(ErrorCode::missing_field, "--tle-file", "--teme reads element sets from --tle-file F");
  Sgp4Mode mode = a.mode == "a" ? Sgp4Mode::afspc : Sgp4Mode::improved;
  std::istringstream is(read_file(a.tle_file, "--tle-file"));
  std::string line, l1;
  int n = 0, l1_no = 0;
  bool override_times = !a.minutes.empty();
  double m0 = 0, m1 = 0, mstep = 1;
  if (override_times) parse_minutes(a.minutes, m0, m1, mstep);
  std::ostream& os = output.open();  // only once the arguments are good
  char buf[256];
  while (std::getline(is, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("1 ", 0) == 0) {
      l1 = line;
      l1_no = n;
      continue;
    }
    if (line.rfind("2 ", 0) != 0) continue;
    if (l1.empty()) throw InputError(ErrorCode::invalid_tle, a.tle_file + ": line " + std::to_string(n), "line 2 without a line 1 before it");
    std::string l2 = line.substr(0, std::min<size_t>(69, line.size()));
    std::string extra = line.size() > 69 ? line.substr(69) : "";
    TleParseOptions opt{false, a.tle_file, l1_no};
    Tle tle = parse_tle({l1, l2}, opt);
    if (tle_checksum(tle.line1) != tle.line1[68] - '0' || tle_checksum(tle.line2) != tle.line2[68] - '0')
      log::warn(a.tle_file, ": element set ", tle.catalog_number, " has a checksum mismatch (accepted in --teme verification mode)");
    std::vector<double> times;
    if (override_times) {
      const std::size_t n = static_cast<std::size_t>(std::floor((m1 + 1e-9 - m0) / mstep)) + 1;
      times.reserve(n);
      for (std::size_t i = 0; i < n; ++i) times.push_back(m0 + static_cast<double>(i) * mstep);
    } else {
      std::istringstream ex(extra);
      double s0, s1, st;
      if (!(ex >> s0 >> s1 >> st) || !(st > 0))
        throw InputError(ErrorCode::invalid_value, a.tle_file + ": line " + std::to_string(n) + ", columns 70-",
                         "expected start, stop and step minutes after column 69 (or give --minutes START:STOP:STEP)");
      check_time_range(s0, s1, st, a.tle_file + ": line " + std::to_string(n) + ", columns 70-");
      times = verification_times(s0, s1, st);
    }
    Sgp4 sat(tle.sgp4_elements(), Sgp4Gravity::wgs72, mode);
    os << tle.catalog_number << " xx\n";
    for (double t : times) {
      TemeStateKm s;
      Sgp4Status st = sat.propagate(t, s);
      if (st != Sgp4Status::ok) {
        std::snprintf(buf, sizeof buf, " %16.8f error %d %s\n", t, static_cast<int>(st), sgp4_status_name(st));
        os << buf;
        break;  // as the reference driver: a failed propagation ends the element set
      }
      std::snprintf(buf, sizeof buf, " %16.8f %16.8f %16.8f %16.8f %12.9f %12.9f %12.9f\n", t, s.r_km[0], s.r_km[1],
                    s.r_km[2], s.v_kmps[0], s.v_kmps[1], s.v_kmps[2]);
      os << buf;
    }
    l1.clear();
  }
}

void run(const GeometryArgs& a, const GlobalOptions& g) {
  // Written to a temporary file and renamed at the end: a bad argument or a failure never
  // truncates an earlier FILE (issue #11, item 6).
  OutputFile output(a.out.out, "--out");
  if (a.teme) {
    run_teme(a, output);
    output.commit();
    return;
  }
  int threads = a.threads > 0 ? a.threads : static_cast<int>(tbb::info::default_concurrency());
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  if (!a.scenario.empty()) {
    // The scenario's orbit, observer and epochs: the geometry `glint simulate` uses.
    server::Scenario sc = server::load_scenario_file(a.scenario);
    server::ScenarioReferences refs = server::check_scenario_references(sc, assets_dir(g));
    GeometryCalculator calc(refs.curve.orbit, refs.curve.site);
    const std::vector<double>& t = sc.time.offsets_s;
    write_geometry(output.open(), calc, [&](std::size_t i) { return sc.time.start + t[i]; }, [&](std::size_t i) { return t[i]; },
                   t.size(), a.out.format, {{"glint_version", kVersion}, {"scenario", sc.source}});
    output.commit();
    return;
  }
  Tle tle = select_tle(a);
  Site site = select_site(a, g);
  std::shared_ptr<const EopTable> eop;
  if (!a.eop_file.empty()) eop = std::make_shared<EopTable>(EopTable::from_file(a.eop_file));
  Epoch start = a.start.empty() ? tle.epoch : parse_iso8601_utc(a.start, "--start");
  if (!(a.duration_s >= 0.0) || !std::isfinite(a.duration_s))
    throw InputError(ErrorCode::invalid_value, "--duration-s", "expected a duration ≥ 0 s");
  if (!(a.cadence_s > 0.0) || !std::isfinite(a.cadence_s))
    throw InputError(ErrorCode::invalid_value, "--cadence-s", "expected a cadence > 0 s");
  const double nrows_d = std::floor(a.duration_s / a.cadence_s + 1e-9) + 1.0;
  if (nrows_d > 1e8) throw InputError(ErrorCode::invalid_value, "--cadence-s", "more than 1e8 rows requested; lengthen the cadence");
  const size_t nrows = static_cast<size_t>(nrows_d);

  GeometryOptions opt;
  opt.light_time = !a.no_light_time;
  opt.eop = eop;
  if (!a.spk_file.empty()) opt.spk = std::make_shared<SpkKernel>(a.spk_file);
  auto orbit = make_orbit_from_tle(tle, a.mode == "a" ? Sgp4Mode::afspc : Sgp4Mode::improved, eop);
  GeometryCalculator calc(orbit, site, opt);
  log::info("geometry: ", tle.name.empty() ? std::to_string(tle.catalog_number) : tle.name, " from ", site.name, ", ",
            nrows, " rows");

  nlohmann::json site_json = {{"name", site.name}, {"lat_deg", site.lat_rad * kDeg}, {"lon_deg", site.lon_rad * kDeg}, {"alt_m", site.alt_m}};
  const auto t_of = [&](std::size_t i) { return static_cast<double>(i) * a.cadence_s; };
  write_geometry(output.open(), calc, [&](std::size_t i) { return start + t_of(i); }, t_of, nrows, a.out.format,
                 {{"glint_version", kVersion}, {"tle", {tle.line1, tle.line2}}, {"site", site_json}, {"light_time", opt.light_time}});
  output.commit();
}
}  // namespace

Command add_geometry_command(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<GeometryArgs>();
  CLI::App* sub = app.add_subcommand("geometry", "Observation geometry per epoch (satellite, Sun, observer), or raw SGP4 with --teme");
  auto* scen = sub->add_option("--scenario", args->scenario, "Scenario file: its orbit, observer and epochs (instead of the flags)")
                   ->check(CLI::ExistingFile);
  sub->add_option("--tle", args->tle_lines, "Element set: line 1 and line 2 (two arguments)")->expected(2);
  sub->add_option("--tle-file", args->tle_file, "File with element sets (2- or 3-line)");
  sub->add_option("--norad", args->norad, "Catalogue number to pick from --tle-file");
  sub->add_option("--site", args->site, "Observer site by name (assets/sites.json)");
  sub->add_option("--lat-deg", args->lat_deg, "Observer WGS-84 latitude [deg]")->check(finite_number());
  sub->add_option("--lon-deg", args->lon_deg, "Observer east longitude [deg]")->check(finite_number());
  sub->add_option("--alt-m", args->alt_m, "Observer height above the WGS-84 ellipsoid [m]")->check(finite_number());
  sub->add_option("--start", args->start, "First epoch, ISO-8601 UTC (default: the element-set epoch)");
  sub->add_option("--duration-s", args->duration_s, "Time span [s]")->capture_default_str();
  sub->add_option("--cadence-s", args->cadence_s, "Step between rows [s]")->capture_default_str();
  sub->add_option("--eop", args->eop_file, "EOP table: `mjd ut1_minus_utc_s [xp_arcsec yp_arcsec]` per line");
  sub->add_option("--spk", args->spk_file, "JPL SPK kernel (DAF type 2, e.g. de440.bsp) for the Sun and Earth instead of ERFA");
  sub->add_option("--sgp4-mode", args->mode, "SGP4 operation mode: i (improved) or a (AFSPC)")
      ->check(CLI::IsMember({"i", "a"}))->capture_default_str();
  sub->add_flag("--no-light-time", args->no_light_time, "Geometric topocentric values (no light-time correction)");
  sub->add_flag("--teme", args->teme, "Raw SGP4 verification mode: TEME km, km/s per element set of --tle-file");
  sub->add_option("--minutes", args->minutes, "With --teme: START:STOP:STEP minutes from epoch (overrides line-2 fields)");
  for (const char* other : {"--tle", "--tle-file", "--norad", "--site", "--lat-deg", "--lon-deg", "--alt-m", "--start",
                            "--duration-s", "--cadence-s", "--teme"})
    scen->excludes(sub->get_option(other));
  add_output_options(*sub, args->out);
  sub->add_option("--threads", args->threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 1024))->capture_default_str();
  return {sub, [args, &global] { run(*args, global); }};
}

}  // namespace glint::cli
