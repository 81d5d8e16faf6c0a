#include "server/survey/survey_spec.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "dynamics/util/json_parse.hpp"
#include "dynamics/util/json_reader.hpp"
#include "server/output/number_format.hpp"
#include "server/scenario/scenario.hpp"

namespace glint::server {
namespace {

using nlohmann::json;
constexpr std::size_t kMaxCurves = 10'000'000;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string num(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

// Numeric values of an axis: exactly one of values / grid / random.
std::vector<double> numbers(JsonReader& r, std::uint64_t seed, std::size_t axis, Range range) {
  const std::string how = r.one_of({"values", "grid", "random"});
  std::vector<double> out;
  if (how == "values") {
    const json& v = r.raw("values");
    const std::string p = r.at("values");
    if (!v.is_array() || v.empty()) throw InputError(ErrorCode::wrong_type, p, "expected a non-empty array of numbers");
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(checked_number(v[i], p + "/" + std::to_string(i), range));
    return out;
  }
  JsonReader g = r.object(how);
  const std::int64_t count = g.get_int("count", 1, static_cast<std::int64_t>(kMaxCurves));
  const double lo = g.get_number("min", range), hi = g.get_number("max", range);
  if (hi < lo) g.fail("max", ErrorCode::out_of_range, "max must not be below min");
  g.finish();
  for (std::int64_t i = 0; i < count; ++i) {
    if (how == "grid")
      out.push_back(count == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(count - 1));
    else
      out.push_back(lo + (hi - lo) * survey_uniform(seed, axis, static_cast<std::uint64_t>(i)));
  }
  return out;
}

std::vector<std::string> strings(JsonReader& r) {
  const json& v = r.raw("values");
  const std::string p = r.at("values");
  if (!v.is_array() || v.empty()) throw InputError(ErrorCode::wrong_type, p, "expected a non-empty array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) throw InputError(ErrorCode::wrong_type, p + "/" + std::to_string(i), "expected a string, found " + json_excerpt(v[i]));
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

json elements_patch(json elements) { return json{{"attitude", {{"elements", std::move(elements)}}}}; }

void require_elements(const json& base, const std::string& pointer, const std::string& parameter) {
  if (!base.contains("attitude") || !base["attitude"].is_object() || !base["attitude"].contains("elements"))
    throw InputError(ErrorCode::invalid_value, pointer + "/parameter",
                     "\"" + parameter + "\" varies tumbling elements, but the base scenario has no /attitude/elements");
}

SurveyAxis parse_axis(JsonReader r, const json& base, std::uint64_t seed, std::size_t axis_index) {
  SurveyAxis a;
  a.pointer = r.pointer();
  static const std::vector<std::string> kParams = {"pole", "polhode_phase", "phi0_deg", "id_kgm2", "period_ratio",
                                                   "p_phi_s", "omega_e_radps", "joint_angle_deg", "material",
                                                   "site", "start_utc", "patch"};
  a.parameter = r.get_enum("parameter", kParams);
  const std::string& p = a.parameter;
  auto add = [&](json patch, std::vector<std::string> cells) {
    a.patches.push_back(std::move(patch));
    a.cells.push_back(std::move(cells));
  };
  if (p == "pole") {
    require_elements(base, a.pointer, p);
    const std::string frame = r.opt_enum("frame", {"gcrs", "O"}).value_or("gcrs");
    const bool gcrs = frame == "gcrs";
    a.columns = gcrs ? std::vector<std::string>{"pole_ra_deg", "pole_dec_deg"} : std::vector<std::string>{"pole_alpha_deg", "pole_beta_deg"};
    std::vector<std::pair<double, double>> dirs;
    const std::string how = r.one_of({"fibonacci", "random", "values"});
    if (how == "values") {
      const json& v = r.raw("values");
      const std::string vp = r.at("values");
      if (!v.is_array() || v.empty()) throw InputError(ErrorCode::wrong_type, vp, "expected a non-empty array of [lon_deg, lat_deg] pairs");
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string ip = vp + "/" + std::to_string(i);
        if (!v[i].is_array() || v[i].size() != 2) throw InputError(ErrorCode::wrong_type, ip, "expected [lon_deg, lat_deg]");
        dirs.emplace_back(checked_number(v[i][0], ip + "/0", Range::closed(-360, 360)),
                          checked_number(v[i][1], ip + "/1", Range::closed(-90, 90)));
      }
    } else {
      JsonReader g = r.object(how);
      const auto n = static_cast<std::size_t>(g.get_int("count", 1, static_cast<std::int64_t>(kMaxCurves)));
      g.finish();
      for (std::size_t i = 0; i < n; ++i) {
        if (how == "fibonacci") {
          dirs.push_back(fibonacci_direction(i, n));
        } else {
          const double z = 2.0 * survey_uniform(seed, axis_index, 2 * i) - 1.0;
          const double lon = 360.0 * survey_uniform(seed, axis_index, 2 * i + 1);
          dirs.emplace_back(lon, std::asin(z) * 180.0 / M_PI);
        }
      }
    }
    for (const auto& [lon, lat] : dirs) {
      // Frame O uses (alpha, beta) with beta the colatitude-like angle of docs/attitude.md.
      json pole = gcrs ? json{{"ra_deg", lon}, {"dec_deg", lat}, {"alpha_deg", nullptr}, {"beta_deg", nullptr}}
                       : json{{"alpha_deg", lon}, {"beta_deg", 90.0 - lat}, {"ra_deg", nullptr}, {"dec_deg", nullptr}};
      add(elements_patch({{"pole", pole}}), {num(lon), num(gcrs ? lat : 90.0 - lat)});
    }
  } else if (p == "polhode_phase" || p == "phi0_deg" || p == "id_kgm2" || p == "period_ratio" || p == "p_phi_s" ||
             p == "omega_e_radps") {
    require_elements(base, a.pointer, p);
    const Range range = p == "polhode_phase" ? Range{0.0, 1.0, false, true}
                        : p == "phi0_deg"    ? Range::closed(-360.0, 360.0)
                                             : Range::positive();
    a.columns = {p};
    for (double v : numbers(r, seed, axis_index, range)) {
      json e = {{p, v}};
      // Alternatives of the same element must be removed, or the scenario would be ambiguous.
      if (p == "id_kgm2" || p == "period_ratio")
        for (const char* k : {"id_kgm2", "id_over_is", "period_ratio"})
          if (k != p) e[k] = nullptr;
      if (p == "p_phi_s" || p == "omega_e_radps")
        for (const char* k : {"p_phi_s", "omega_e_radps", "p_e_s", "p_psi_s"})
          if (k != p) e[k] = nullptr;
      add(elements_patch(e), {num(v)});
    }
  } else if (p == "joint_angle_deg") {
    const std::string joint = r.get_string("joint");
    a.columns = {"joint_" + joint + "_deg"};
    for (double v : numbers(r, seed, axis_index, Range::closed(-360.0, 360.0)))
      add(json{{"object", {{"articulation", {{joint, {{"law", "fixed"}, {"angle_deg", v}, {"t_s", nullptr}}}}}}}}, {num(v)});
  } else if (p == "material") {
    const std::string part = r.get_string("part");
    a.columns = {"material_" + part};
    for (const auto& v : strings(r)) add(json{{"object", {{"materials", {{part, v}}}}}}, {v});
  } else if (p == "site") {
    a.columns = {"site"};
    for (const auto& v : strings(r))
      add(json{{"observer", {{"site", v}, {"lat_deg", nullptr}, {"lon_deg", nullptr}, {"alt_m", nullptr}}}}, {v});
  } else if (p == "start_utc") {
    a.columns = {"start_utc"};
    for (const auto& v : strings(r)) add(json{{"time", {{"start_utc", v}}}}, {v});
  } else {  // patch
    a.columns = {"patch"};
    const json& v = r.raw("values");
    if (!v.is_array() || v.empty()) throw InputError(ErrorCode::wrong_type, r.at("values"), "expected a non-empty array of merge patches (objects)");
    for (std::size_t i = 0; i < v.size(); ++i) {
      require_object(v[i], r.at("values") + "/" + std::to_string(i));
      add(v[i], {std::to_string(i)});
    }
  }
  r.finish();
  return a;
}

SurveyAnalysisSpec parse_analysis(std::optional<JsonReader> r) {
  SurveyAnalysisSpec s;
  if (!r) return s;
  if (auto b = r->opt_string("band")) s.band = *b;
  s.quantity = r->opt_enum("quantity", {"mag", "flux"}).value_or("mag");
  s.detrend_order = static_cast<int>(r->opt_int("detrend_order", -1, 5).value_or(2));
  s.max_peaks = static_cast<int>(r->opt_int("max_peaks", 1, 20).value_or(5));
  s.estimator = r->opt_enum("estimator", {"lomb-scargle", "fft"}).value_or("lomb-scargle");
  s.fap_threshold = r->get_number_or("fap_threshold", 0.01, Range{0.0, 1.0, true, false});
  s.samples_per_peak = r->get_number_or("samples_per_peak", 5.0, Range::closed(1.0, 100.0));
  r->finish();
  return s;
}

// Re-throws an error of the base scenario under /base (inline) or naming the file.
Scenario parse_base(const json& base, const std::string& where) {
  try {
    return parse_scenario(base);
  } catch (const InputError& e) {
    throw InputError(e.code(), where + (e.where().rfind('/', 0) == 0 ? e.where() : (e.where().empty() ? "" : ": " + e.where())), e.message());
  }
}

}  // namespace

double survey_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t draw) {
  const std::uint64_t x = splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ draw);
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

std::pair<double, double> fibonacci_direction(std::size_t i, std::size_t n) {
  const double golden_deg = 180.0 * (3.0 - std::sqrt(5.0));  // 137.50776...°
  const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
  const double lon = std::fmod(golden_deg * static_cast<double>(i), 360.0);
  return {lon, std::asin(z) * 180.0 / M_PI};
}

std::size_t SurveySpec::curve_count() const {
  if (axes.empty()) return 1;
  if (combine == "zip") return axes.front().patches.size();
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.patches.size();
  return n;
}

bool is_survey_document(const nlohmann::json& d) {
  return d.is_object() && d.contains("schema") && d["schema"].is_string() && d["schema"] == "glint.survey/1";
}

SurveySpec parse_survey(const nlohmann::json& doc, const std::string& base_dir) {
  require_object(doc, "");
  JsonReader r(doc, "");
  SurveySpec s;
  s.source = doc;
  const std::string schema = r.get_string("schema");
  if (schema != "glint.survey/1") r.fail("schema", ErrorCode::unsupported_format, "expected \"glint.survey/1\", found \"" + schema + "\"");
  s.name = r.opt_string("name").value_or("");
  s.description = r.opt_string("description").value_or("");
  const json& base = r.raw("base");
  if (base.is_string()) {
    std::filesystem::path bp(base.get<std::string>());
    if (bp.is_relative()) bp = std::filesystem::path(base_dir) / bp;
    s.base = parse_json_text(read_input_file(bp.string(), "/base", "base scenario"), bp.string());
    parse_base(s.base, bp.string());
  } else if (base.is_object()) {
    s.base = base;
    parse_base(s.base, "/base");
  } else {
    throw InputError(ErrorCode::wrong_type, "/base", "expected a scenario object or a path to one, found " + json_excerpt(base));
  }
  s.seed = static_cast<std::uint64_t>(r.opt_int("seed", 0, (std::int64_t{1} << 53)).value_or(1));
  s.combine = r.opt_enum("combine", {"product", "zip"}).value_or("product");
  if (r.has("variations")) {
    const json& v = r.raw("variations");
    if (!v.is_array()) throw InputError(ErrorCode::wrong_type, "/variations", "expected an array of variations");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = "/variations/" + std::to_string(i);
      require_object(v[i], p);
      s.axes.push_back(parse_axis(JsonReader(v[i], p), s.base, s.seed, i));
    }
  }
  s.analysis = parse_analysis(r.opt_object("analysis"));
  r.finish();
  if (s.combine == "zip")
    for (const auto& a : s.axes)
      if (a.patches.size() != s.axes.front().patches.size())
        throw InputError(ErrorCode::inconsistent, a.pointer, "\"zip\" needs equally long variations: " + std::to_string(a.patches.size()) +
                                                               " values here, " + std::to_string(s.axes.front().patches.size()) + " in the first");
  double n = 1.0;
  for (const auto& a : s.axes) n *= static_cast<double>(a.patches.size());
  if (s.combine == "product" && n > static_cast<double>(kMaxCurves))
    throw InputError(ErrorCode::out_of_range, "/variations", "the product has more than 10,000,000 curves");
  // The analysed band must be one the scenario renders.
  const Scenario base_sc = parse_scenario(s.base);
  if (s.analysis.band.empty()) s.analysis.band = base_sc.render.bands.front();
  bool band_ok = false;
  for (const auto& b : base_sc.render.bands) band_ok = band_ok || b == s.analysis.band;
  if (!band_ok) throw InputError(ErrorCode::invalid_value, "/analysis/band", "band \"" + s.analysis.band + "\" is not rendered by the base scenario");
  return s;
}

SurveySpec load_survey_file(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_survey(parse_json_file(path, "survey file"), dir.empty() ? "." : dir);
}

SurveyCurve survey_curve(const SurveySpec& s, std::size_t index) {
  SurveyCurve c;
  c.index = index;
  c.seed = s.seed;
  c.scenario = s.base;
  // Product: the last variation varies fastest.
  std::size_t rest = index;
  std::vector<std::size_t> pick(s.axes.size());
  for (std::size_t k = s.axes.size(); k-- > 0;) {
    const std::size_t n = s.axes[k].patches.size();
    pick[k] = s.combine == "zip" ? index : rest % n;
    if (s.combine != "zip") rest /= n;
  }
  for (std::size_t k = 0; k < s.axes.size(); ++k) {
    c.scenario.merge_patch(s.axes[k].patches[pick[k]]);
    c.columns.insert(c.columns.end(), s.axes[k].columns.begin(), s.axes[k].columns.end());
    c.cells.insert(c.cells.end(), s.axes[k].cells[pick[k]].begin(), s.axes[k].cells[pick[k]].end());
  }
  c.scenario.merge_patch(nlohmann::json{{"render", {{"seed", c.seed}}}});
  return c;
}

std::string survey_fingerprint(const SurveySpec& s) {
  nlohmann::json canon = s.source;
  canon["base"] = s.base;
  // Only what changes a curve or its analysis: rewording the prose of a running survey must
  // not forbid --resume or merge.
  for (nlohmann::json* j : {&canon, &canon["base"]})
    if (j->is_object()) {
      j->erase("name");
      j->erase("description");
    }
  const std::string text = canon.dump();
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace glint::server
