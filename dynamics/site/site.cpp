#include "dynamics/site/site.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "dynamics/core/constants.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/frames/frames.hpp"
#include "dynamics/util/json_reader.hpp"
#include "dynamics/util/json_parse.hpp"

namespace glint {
namespace {
constexpr double kDeg = kPi / 180.0;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

struct NamedSite {
  Site site;
  std::vector<std::string> aliases;
};

std::vector<NamedSite> read_sites(const std::string& assets_dir) {
  const std::string path = assets_dir + "/sites.json";
  const nlohmann::json j = parse_json_file(path, "site list");
  JsonReader root(j, "");
  root.get_string("about");
  const auto& arr = root.raw("sites");
  root.finish();
  if (!arr.is_array()) throw InputError(ErrorCode::invalid_value, path + "#/sites", "expected an array of sites");
  std::vector<NamedSite> out;
  for (size_t i = 0; i < arr.size(); ++i) {
    const std::string ptr = "/sites/" + std::to_string(i);
    require_object(arr[i], ptr);
    JsonReader r(arr[i], ptr);
    NamedSite ns;
    std::string name = r.get_string("name");
    ns.aliases = r.has("aliases") ? r.get_strings("aliases") : std::vector<std::string>{};
    double lat = r.get_number("lat_deg", Range::closed(-90, 90));
    double lon = r.get_number("lon_deg", Range{-180, 360, false, true});
    double alt = r.get_number("alt_m", Range::closed(-500, 10000));
    r.opt_string("note");
    r.finish();
    ns.site = Site::from_degrees(name, lat, lon, alt, path + "#" + ptr);
    out.push_back(std::move(ns));
  }
  return out;
}
}  // namespace

Site Site::from_degrees(const std::string& name, double lat_deg, double lon_deg, double alt_m, const std::string& where) {
  auto bad = [&](const std::string& what, double v) {
    throw InputError(ErrorCode::out_of_range, where, what + ", got " + std::to_string(v));
  };
  if (!std::isfinite(lat_deg) || lat_deg < -90.0 || lat_deg > 90.0) bad("latitude must be in [-90, 90] deg", lat_deg);
  // 360 is accepted as 0 (as the schema and the scenario parser say: [-180, 360]).
  if (!std::isfinite(lon_deg) || lon_deg < -180.0 || lon_deg > 360.0) bad("longitude must be in [-180, 360] deg", lon_deg);
  if (!std::isfinite(alt_m) || alt_m < -500.0 || alt_m > 10000.0) bad("height must be in [-500, 10000] m", alt_m);
  Site s;
  s.name = name;
  s.lat_rad = lat_deg * kDeg;
  double lon = lon_deg > 180.0 ? lon_deg - 360.0 : lon_deg;
  s.lon_rad = lon * kDeg;
  s.alt_m = alt_m;
  return s;
}

double Site::lat_deg() const { return lat_rad / kDeg; }
double Site::lon_deg() const { return lon_rad / kDeg; }

Eigen::Vector3d Site::r_itrs_m() const { return itrs_from_geodetic_m({lat_rad, lon_rad, alt_m}); }

std::vector<Site> load_sites(const std::string& assets_dir) {
  std::vector<Site> out;
  for (auto& ns : read_sites(assets_dir)) out.push_back(ns.site);
  return out;
}

Site find_site(const std::string& assets_dir, const std::string& name) {
  auto all = read_sites(assets_dir);
  const std::string key = lower(name);
  std::string known;
  for (const auto& ns : all) {
    if (lower(ns.site.name) == key) return ns.site;
    for (const auto& a : ns.aliases)
      if (lower(a) == key) return ns.site;
    known += (known.empty() ? "" : ", ") + ns.site.name;
  }
  throw InputError(ErrorCode::unknown_site, "site", "no site named '" + name + "'; known sites: " + known +
                                               " (or give --lat-deg, --lon-deg, --alt-m)");
}

double airmass_kasten_young(double el_rad) {
  if (!(el_rad >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  double el_deg = el_rad / kDeg;
  return 1.0 / (std::sin(el_rad) + 0.50572 * std::pow(el_deg + 6.07995, -1.6364));
}

}  // namespace glint
