#include "renderer/material/material.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "dynamics/core/error.hpp"
#include "dynamics/util/json_parse.hpp"
#include "dynamics/util/json_reader.hpp"
#include "renderer/material/ashikhmin_shirley.hpp"
#include "renderer/material/lambert.hpp"

namespace glint::render {

namespace {
Spectrum select(const Spectrum& all, const std::vector<int>& bands) {
  Spectrum s;
  for (size_t i = 0; i < bands.size(); ++i) s[static_cast<int>(i)] = all[bands[i]];
  return s;
}

Spectrum read_band_value(JsonReader& r, const std::string& key) {
  const nlohmann::json& v = r.raw(key);
  const std::string ptr = r.at(key);
  if (v.is_number()) return Spectrum(static_cast<float>(checked_number(v, ptr, Range::closed(0, 1))));
  if (!v.is_object())
    throw InputError(ErrorCode::wrong_type, ptr, "expected a number in [0, 1] or an object with one value per band, got " +
                                              json_excerpt(v));
  JsonReader bands(v, ptr);
  Spectrum s;
  for (const auto& name : known_band_names())
    s[band_index(name)] = static_cast<float>(bands.get_number(name, Range::closed(0, 1)));
  bands.finish();
  return s;
}
}  // namespace

std::unique_ptr<BxDF> Material::make_bxdf(const std::vector<int>& bands) const {
  if (kind == Kind::lambert) return std::make_unique<Lambert>(select(albedo, bands));
  return std::make_unique<AshikhminShirley>(select(rd, bands), select(rs, bands), nu, nv);
}

Material Material::lambert(std::string name, double a) {
  Material m;
  m.name = std::move(name);
  m.kind = Kind::lambert;
  m.albedo = Spectrum(static_cast<float>(a));
  return m;
}

Material Material::ashikhmin_shirley(std::string name, double rd, double rs, double nu, double nv) {
  Material m;
  m.name = std::move(name);
  m.kind = Kind::ashikhmin_shirley;
  m.rd = Spectrum(static_cast<float>(rd));
  m.rs = Spectrum(static_cast<float>(rs));
  m.nu = nu;
  m.nv = nv;
  return m;
}

Material MaterialLibrary::load_file(const std::string& path) {
  const nlohmann::json j = parse_json_file(path, "material file");
  require_object(j, path + "#");
  JsonReader r(j, path + "#");
  Material m;
  m.name = r.get_string("name");
  const std::string stem = std::filesystem::path(path).stem().string();
  if (m.name != stem) r.fail("name", ErrorCode::invalid_value, "must equal the file name '" + stem + "', got '" + m.name + "'");
  const std::string model = r.get_enum("model", {"lambert", "ashikhmin_shirley"});
  if (model == "lambert") {
    m.kind = Material::Kind::lambert;
    m.albedo = read_band_value(r, "albedo");
  } else {
    m.kind = Material::Kind::ashikhmin_shirley;
    m.rd = read_band_value(r, "rd");
    m.rs = read_band_value(r, "rs");
    m.nu = r.get_number("nu", Range::positive());
    m.nv = r.get_number_or("nv", m.nu, Range::positive());
  }
  if (auto mr = r.opt_object("macro_roughness")) {
    MacroRoughness rough;
    rough.rms_slope = mr->get_number("rms_slope", Range::closed(0.0, 1.0));
    rough.length_m = mr->get_number("length_m", Range::positive());
    mr->finish();
    m.roughness = rough;
  }
  r.opt_string("description");
  r.opt_string("source");
  r.opt_number("thesis_rho", Range::closed(0, 1));
  r.opt_number("thesis_s", Range::closed(0, 1));
  r.finish();
  return m;
}

MaterialLibrary MaterialLibrary::load_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(ErrorCode::file_not_found, dir, "material folder does not exist");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  MaterialLibrary lib;
  for (const auto& f : files) lib.add(load_file(f.string()));
  return lib;
}

void MaterialLibrary::add(Material m) {
  std::string key = m.name;
  by_name_[key] = std::move(m);
}

const Material& MaterialLibrary::get(const std::string& name, const std::string& where) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) {
    std::string known;
    for (const auto& [n, _] : by_name_) known += (known.empty() ? "" : ", ") + n;
    throw InputError(ErrorCode::unknown_material, where, "unknown material '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

std::vector<std::string> MaterialLibrary::names() const {
  std::vector<std::string> n;
  for (const auto& [k, _] : by_name_) n.push_back(k);
  return n;
}

}  // namespace glint::render
