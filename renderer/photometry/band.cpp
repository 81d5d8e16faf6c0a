#include "renderer/photometry/band.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>

#include "dynamics/core/error.hpp"
#include "dynamics/util/json_reader.hpp"
#include "dynamics/util/json_parse.hpp"

namespace glint::render {

namespace {
constexpr double kMicrometre_m = 1e-6;

Band read_band(JsonReader& r) {
  Band b;
  b.name = r.get_string("name");
  if (b.name.empty()) r.fail("name", ErrorCode::invalid_value, "expected a non-empty band name");
  b.description = r.get_string("description");
  b.system = r.get_enum("system", {"vega", "ab"}) == "ab" ? MagnitudeSystem::ab : MagnitudeSystem::vega;
  b.sun_mag_1au = r.get_number("sun_mag_1au", Range::closed(-40.0, 0.0));
  b.lambda_eff_m = r.get_number("lambda_eff_um", Range::closed(0.1, 30.0)) * kMicrometre_m;
  b.lambda_pivot_m = r.get_number("lambda_pivot_um", Range::closed(0.1, 30.0)) * kMicrometre_m;
  b.extinction_per_airmass = r.get_number("extinction_per_airmass", Range::closed(0.0, 5.0));
  r.finish();
  return b;
}

ExtinctionCurve read_curve(JsonReader& r) {
  ExtinctionCurve c;
  c.source = r.get_string("source");
  const auto& lam = r.raw("lambda_um");
  const auto& k = r.raw("k_mag_per_airmass");
  if (!lam.is_array() || !k.is_array() || lam.size() != k.size() || lam.size() < 2)
    r.fail("lambda_um", ErrorCode::invalid_value, "expected two arrays of equal length >= 2 (lambda_um, k_mag_per_airmass)");
  for (std::size_t i = 0; i < lam.size(); ++i) {
    double l = checked_number(lam[i], r.at("lambda_um") + "/" + std::to_string(i), Range::positive());
    if (!c.lambda_m.empty() && !(l * kMicrometre_m > c.lambda_m.back()))
      r.fail("lambda_um", ErrorCode::invalid_value, "wavelengths must be strictly ascending");
    c.lambda_m.push_back(l * kMicrometre_m);
    c.k_mag_per_airmass.push_back(
        checked_number(k[i], r.at("k_mag_per_airmass") + "/" + std::to_string(i), Range::non_negative()));
  }
  r.finish();
  return c;
}
}  // namespace

double metres_to_display_um(double metres) { return std::round(metres / kMicrometre_m * 1e9) / 1e9; }

const char* to_string(MagnitudeSystem system) { return system == MagnitudeSystem::ab ? "AB" : "Vega"; }

double ExtinctionCurve::at(double lambda) const {
  if (lambda_m.empty() || lambda < lambda_m.front() || lambda > lambda_m.back())
    throw InputError(ErrorCode::out_of_range, "extinction curve",
                     "wavelength " + std::to_string(lambda) + " m outside the tabulated range");
  std::size_t j = 0;
  while (j + 2 < lambda_m.size() && lambda > lambda_m[j + 1]) ++j;
  double t = (lambda - lambda_m[j]) / (lambda_m[j + 1] - lambda_m[j]);
  return k_mag_per_airmass[j] + t * (k_mag_per_airmass[j + 1] - k_mag_per_airmass[j]);
}

BandTable load_band_table(const std::string& assets_dir) {
  const std::string path = assets_dir + "/bands/bands.json";
  const nlohmann::json j = parse_json_file(path, "band table");
  try {
    JsonReader root(j, "");
    root.raw("_comment");  // documentation only
    BandTable table;
    JsonReader curve = root.object("extinction_curve");
    table.extinction = read_curve(curve);
    const auto& arr = root.raw("bands");
    if (!arr.is_array() || arr.empty()) root.fail("bands", ErrorCode::invalid_value, "expected a non-empty array of bands");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < arr.size(); ++i) {
      JsonReader r(arr[i], root.at("bands") + "/" + std::to_string(i));
      Band b = read_band(r);
      if (!seen.insert(b.name).second) r.fail("name", ErrorCode::duplicate, "band '" + b.name + "' defined twice");
      table.bands.push_back(std::move(b));
    }
    root.finish();
    return table;
  } catch (const InputError& e) {
    throw InputError(e.code(), path + " " + e.where(), e.message());
  }
}

std::vector<Band> load_bands(const std::string& assets_dir) { return load_band_table(assets_dir).bands; }

const Band& find_band(const std::vector<Band>& bands, const std::string& name, const std::string& where) {
  for (const auto& b : bands)
    if (b.name == name) return b;
  std::string known;
  for (const auto& b : bands) known += (known.empty() ? "" : ", ") + b.name;
  throw InputError(ErrorCode::unknown_band, where, "unknown band '" + name + "'; known bands: " + known);
}

}  // namespace glint::render
