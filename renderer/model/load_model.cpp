// Reads model.json (glint.model/1). Every error names its JSON pointer in the descriptor file.
#include "renderer/model/load_model.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "dynamics/core/constants.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "dynamics/util/json_parse.hpp"
#include "dynamics/util/json_reader.hpp"
#include "renderer/model/facets.hpp"
#include "renderer/model/mesh_check.hpp"
#include "renderer/model/mesh_import.hpp"
#include "renderer/model/mesh_normals.hpp"

namespace glint::render {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr const char* kFormat = "glint.model/1";

json read_descriptor(const std::string& path) {
  try {
    return parse_json_file(path, "model descriptor");
  } catch (const InputError& e) {
    // Strict-parse rejections carry only the JSON pointer: say which file.
    if (e.where().rfind(path, 0) == 0) throw;
    throw InputError(e.code(), path + "#" + e.where(), e.message());
  }
}

Eigen::Vector3d vec3(JsonReader& r, const std::string& key) {
  auto v = r.get_numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d unit3(JsonReader& r, const std::string& key) {
  Eigen::Vector3d v = vec3(r, key);
  if (std::abs(v.norm() - 1.0) > 1e-6)
    r.fail(key, ErrorCode::invalid_value, "expected a unit vector (|v| = 1 within 1e-6), found |v| = " + std::to_string(v.norm()));
  return v;
}

Eigen::Matrix3d inertia3(JsonReader& r, const std::string& key, bool allow_zero) {
  const json& m = r.raw(key);
  const std::string where = r.at(key);
  if (!m.is_array() || m.size() != 3) throw InputError(ErrorCode::wrong_type, where, "expected a 3x3 array of numbers");
  Eigen::Matrix3d I;
  for (int i = 0; i < 3; ++i) {
    if (!m[i].is_array() || m[i].size() != 3) throw InputError(ErrorCode::wrong_type, where, "expected a 3x3 array of numbers");
    for (int j = 0; j < 3; ++j) I(i, j) = checked_number(m[i][j], where + "/" + std::to_string(i) + "/" + std::to_string(j), {});
  }
  const double scale = I.cwiseAbs().maxCoeff();
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(scale, 1.0))
    throw InputError(ErrorCode::invalid_inertia, where, "inertia tensor must be symmetric");
  if (allow_zero && scale == 0.0) return I;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d p = es.eigenvalues();
  if (!(p(0) > 0.0))
    throw InputError(ErrorCode::invalid_inertia, where,
                     "inertia tensor must be positive definite; smallest principal moment is " + std::to_string(p(0)));
  // A real mass distribution satisfies the triangle inequality I1 + I2 >= I3.
  if (p(0) + p(1) < p(2) * (1.0 - 1e-6))  // 1e-6: descriptors print rounded values
    throw InputError(ErrorCode::invalid_inertia, where, "principal moments violate I1 + I2 >= I3");
  return I;
}

Eigen::Isometry3d placement(JsonReader& part) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (part.has("rotation")) {
    JsonReader rot = part.object("rotation");
    Eigen::Vector3d axis = unit3(rot, "axis");
    double deg = rot.get_number("deg");
    rot.finish();
    T.linear() = Eigen::AngleAxisd(deg * kDeg, axis).toRotationMatrix();
  }
  if (part.has("offset_m")) T.translation() = vec3(part, "offset_m");
  return T;
}

int material_index(Model& model, const std::string& name) {
  for (size_t i = 0; i < model.materials.size(); ++i)
    if (model.materials[i] == name) return int(i);
  model.materials.push_back(name);
  return int(model.materials.size() - 1);
}

void read_part(Model& model, JsonReader p, const std::string& dir, const std::map<std::string, Optical>& optical) {
  Part part;
  part.name = p.get_string("name");
  if (part.name.empty()) p.fail("name", ErrorCode::invalid_value, "part name must not be empty");
  if (find_part(model, part.name) >= 0) p.fail("name", ErrorCode::duplicate, "part '" + part.name + "' is defined twice");
  if (auto parent = p.opt_string("parent")) {
    part.parent = find_part(model, *parent);
    if (part.parent < 0)
      p.fail("parent", ErrorCode::unknown_part, "unknown part '" + *parent + "' (parents must be listed before their children)");
  }
  part.closed = p.get_bool_or("closed", true);
  part.parent_from_part_rest = placement(p);
  const std::string mesh_file = p.get_string("mesh");
  const bool file_normals = p.get_bool_or("file_normals", false);
  // Mesh paths stay inside the model's folder (issue #11, item 23).
  const fs::path mesh_rel = fs::path(mesh_file).lexically_normal();
  if (mesh_file.empty() || mesh_rel.is_absolute() || (!mesh_rel.empty() && *mesh_rel.begin() == ".."))
    p.fail("mesh", ErrorCode::path_outside_model, "expected a path inside the model's folder, found \"" + printable(mesh_file) + "\"");
  ImportedMesh im = import_mesh((fs::path(dir) / mesh_rel).string(), p.at("mesh"), file_normals);

  // Group -> material: one material for the whole part, or a map over the file's groups.
  std::vector<int> group_material(im.groups.size(), -1);
  const std::string key = p.one_of({"material", "materials"});
  auto check_optical = [&](const std::string& mat, const std::string& where) {
    if (!optical.count(mat))
      throw InputError(ErrorCode::unknown_material, where, "material '" + mat + "' has no entry in /optical (rho, s)");
  };
  if (key == "material") {
    const std::string mat = p.get_string("material");
    check_optical(mat, p.at("material"));
    std::fill(group_material.begin(), group_material.end(), material_index(model, mat));
  } else {
    JsonReader mats = p.object("materials");
    for (size_t g = 0; g < im.groups.size(); ++g) {
      if (!mats.has(im.groups[g]))
        mats.fail("", ErrorCode::invalid_model, "mesh group '" + im.groups[g] + "' of " + mesh_file + " has no material");
      const std::string mat = mats.get_string(im.groups[g]);
      check_optical(mat, mats.at(im.groups[g]));
      group_material[g] = material_index(model, mat);
    }
    mats.finish();  // a mapped group that the mesh lacks is an error too
  }
  for (auto& m : im.mesh.material_of_triangle) m = static_cast<std::uint16_t>(group_material[m]);
  part.mesh = std::move(im.mesh);

  MeshCheck c = check_mesh(part.mesh);
  if (c.degenerate_triangle >= 0)
    p.fail("mesh", ErrorCode::invalid_mesh,
           mesh_file + ": triangle " + std::to_string(c.degenerate_triangle) + " is degenerate (area below 1e-10 m^2 or repeated vertex)");
  if (part.closed && !c.watertight())
    p.fail("mesh", ErrorCode::invalid_mesh,
           mesh_file + ": " + std::to_string(c.unmatched_edges) + " edges are not shared by exactly two consistently oriented triangles (set \"closed\": false for open surfaces)");
  if (part.closed && !c.outward()) p.fail("mesh", ErrorCode::invalid_mesh, mesh_file + ": closed mesh has inward-facing triangles");
  if (auto crease = p.opt_number("smooth_angle_deg", {0.0, 90.0, true, false})) {
    if (file_normals) p.fail("smooth_angle_deg", ErrorCode::conflicting_fields, "use either \"file_normals\" or \"smooth_angle_deg\"");
    smooth_vertex_normals(part.mesh, *crease * kDeg);
  }
  p.finish();
  model.parts.push_back(std::move(part));
}

void read_joint(Model& model, JsonReader j) {
  Joint joint;
  joint.name = j.get_string("name");
  if (joint.name.empty()) j.fail("name", ErrorCode::invalid_value, "joint name must not be empty");
  if (find_joint(model, joint.name) >= 0) j.fail("name", ErrorCode::duplicate, "joint '" + joint.name + "' is defined twice");
  const std::string child = j.get_string("child");
  joint.child_part = find_part(model, child);
  if (joint.child_part < 0) j.fail("child", ErrorCode::unknown_part, "unknown part '" + child + "'");
  if (model.parts[joint.child_part].joint >= 0)
    j.fail("child", ErrorCode::duplicate, "part '" + child + "' already has a joint");
  joint.axis_parent = unit3(j, "axis");
  joint.origin_parent_m = vec3(j, "origin_m");
  auto lim = j.get_numbers("limits_deg", 2);
  if (!(lim[0] <= lim[1])) j.fail("limits_deg", ErrorCode::invalid_value, "expected [min, max] with min <= max");
  joint.min_rad = lim[0] * kDeg;
  joint.max_rad = lim[1] * kDeg;
  double def = j.get_number("default_deg", Range::closed(lim[0], lim[1]));
  joint.default_rad = def * kDeg;
  joint.sun_side_normal_child = j.has("sun_side_normal") ? unit3(j, "sun_side_normal") : Eigen::Vector3d::UnitZ();
  joint.law = j.get_enum_as<ArticulationLaw>("law", articulation_law_names());
  if (joint.law == ArticulationLaw::table) {
    JsonReader t = j.object("table");
    joint.table_time_s = t.get_numbers("time_s", t.raw("time_s").size());
    auto deg = t.get_numbers("deg", t.raw("deg").size(), Range::closed(lim[0], lim[1]));
    if (joint.table_time_s.size() < 2 || deg.size() != joint.table_time_s.size())
      t.fail("", ErrorCode::invalid_value, "table needs at least 2 entries and as many angles as times");
    for (size_t i = 1; i < deg.size(); ++i)
      if (!(joint.table_time_s[i] > joint.table_time_s[i - 1]))
        t.fail("time_s", ErrorCode::invalid_value, "times must be strictly increasing");
    for (double d : deg) joint.table_rad.push_back(d * kDeg);
    t.finish();
  }
  j.finish();
  model.parts[joint.child_part].joint = int(model.joints.size());
  model.joints.push_back(std::move(joint));
}

const json& object_at(JsonReader& r, const std::string& key) {
  const json& o = r.raw(key);
  require_object(o, r.at(key));
  return o;
}

/// {"joint": deg, ...} -> angles by joint index; unnamed joints get 0 or their default.
std::vector<double> joint_angle_map(const Model& model, const json& m, const std::string& where, bool all_zero_default) {
  std::vector<double> q(model.joints.size(), 0.0);
  if (!all_zero_default)
    for (size_t i = 0; i < q.size(); ++i) q[i] = model.joints[i].default_rad;
  for (const auto& [name, value] : m.items()) {
    const std::string at = json_pointer_append(where, name);
    int ji = find_joint(model, name);
    if (ji < 0) throw InputError(ErrorCode::unknown_joint, at, "unknown joint '" + name + "'");
    const Joint& jt = model.joints[ji];
    q[ji] = checked_number(value, at, Range::closed(jt.min_rad / kDeg - 1e-9, jt.max_rad / kDeg + 1e-9)) * kDeg;
  }
  return q;
}

void read_mass(Model& model, JsonReader m) {
  MassProperties& mp = model.mass;
  mp.mass_kg = m.get_number("mass_kg", Range::positive());
  mp.com_body_m = vec3(m, "com_m");
  mp.inertia_body_kgm2 = inertia3(m, "inertia_kgm2", false);
  if (m.has("reference_angles_deg"))
    mp.reference_rad = joint_angle_map(model, object_at(m, "reference_angles_deg"), m.at("reference_angles_deg"), true);
  const json& moving = m.raw("moving_parts");
  if (!moving.is_array()) m.fail("moving_parts", ErrorCode::wrong_type, "expected an array");
  double moving_mass = 0.0;
  for (size_t i = 0; i < moving.size(); ++i) {
    JsonReader r(moving[i], m.at("moving_parts") + "/" + std::to_string(i));
    PartMass pm;
    const std::string part = r.get_string("part");
    pm.part = find_part(model, part);
    if (pm.part < 0) r.fail("part", ErrorCode::unknown_part, "unknown part '" + part + "'");
    pm.mass_kg = r.get_number("mass_kg", Range::positive());
    pm.com_part_m = vec3(r, "com_m");
    pm.inertia_com_part = inertia3(r, "inertia_kgm2", false);
    r.finish();
    moving_mass += pm.mass_kg;
    mp.moving_parts.push_back(pm);
  }
  if (moving_mass > mp.mass_kg) m.fail("moving_parts", ErrorCode::invalid_value, "moving parts weigh more than the whole model");
  m.finish();
}

void read_presets(Model& model, const json& presets, const std::string& where) {
  for (const auto& [name, value] : presets.items()) {
    JsonReader r(value, json_pointer_append(where, name));
    model.preset_descriptions[name] = r.get_string("description");
    std::vector<double> q = joint_angle_map(model, object_at(r, "angles_deg"), r.at("angles_deg"), false);
    r.finish();
    for (size_t i = 0; i < q.size(); ++i) model.presets[name][model.joints[i].name] = q[i];
  }
}

}  // namespace

int find_joint(const Model& model, const std::string& name) {
  for (size_t i = 0; i < model.joints.size(); ++i)
    if (model.joints[i].name == name) return int(i);
  return -1;
}

int find_part(const Model& model, const std::string& name) {
  for (size_t i = 0; i < model.parts.size(); ++i)
    if (model.parts[i].name == name) return int(i);
  return -1;
}

Model load_model_file(const std::string& descriptor_path) {
  const json doc = read_descriptor(descriptor_path);
  JsonReader r(doc, "");
  const std::string dir = fs::path(descriptor_path).parent_path().string();
  Model model;
  model.source_dir = dir;
  try {
    const std::string format = r.get_string("format");
    if (format != kFormat) r.fail("format", ErrorCode::unsupported_format, "expected \"" + std::string(kFormat) + "\", found \"" + format + "\"");
    model.name = r.get_string("name");
    model.description = r.get_string("description");

    std::map<std::string, Optical> optical;
    for (const auto& [mat, v] : object_at(r, "optical").items()) {
      JsonReader e(v, json_pointer_append("/optical", mat));
      Optical op;
      op.albedo = e.get_number("rho", Range::closed(0, 1));
      op.specular_fraction = e.get_number("s", Range::closed(0, 1));
      e.finish();
      optical[mat] = op;
    }
    const json& parts = r.raw("parts");
    if (!parts.is_array() || parts.empty()) r.fail("parts", ErrorCode::invalid_value, "expected a non-empty array of parts");
    for (size_t i = 0; i < parts.size(); ++i) read_part(model, JsonReader(parts[i], "/parts/" + std::to_string(i)), dir, optical);
    const json& joints = r.raw("joints");
    if (!joints.is_array()) r.fail("joints", ErrorCode::wrong_type, "expected an array of joints");
    for (size_t i = 0; i < joints.size(); ++i) read_joint(model, JsonReader(joints[i], "/joints/" + std::to_string(i)));
    read_mass(model, r.object("mass"));
    if (r.has("magnetic_tensor")) {
      model.mass.magnetic_tensor_body = inertia3(r, "magnetic_tensor", true);
      model.mass.has_magnetic_tensor = true;
    }
    if (r.has("presets")) read_presets(model, object_at(r, "presets"), "/presets");
    r.finish();
    for (const auto& m : model.materials) model.optical.push_back(optical.at(m));
  } catch (const InputError& e) {
    // Prefix the descriptor file so the pointer can be found.
    throw InputError(e.code(), descriptor_path + "#" + e.where(), e.message());
  }
  model.facets = build_facets(model);
  return model;
}

void apply_preset(Model& model, const std::string& preset) {
  auto it = model.presets.find(preset);
  if (it == model.presets.end()) throw InputError(ErrorCode::unknown_preset, preset, "model '" + model.name + "' has no preset '" + preset + "'");
  for (auto& j : model.joints) j.default_rad = it->second.at(j.name);
  model.preset = preset;
}

namespace {

std::vector<std::string> model_folders(const std::string& models_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(models_dir, ec)) throw InputError(ErrorCode::file_not_found, models_dir, "models folder not found");
  for (const auto& e : fs::directory_iterator(models_dir))
    if (e.is_directory() && fs::is_regular_file(e.path() / "model.json")) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Model load_model(const std::string& models_dir, const std::string& name_or_preset) {
  const fs::path direct = fs::path(models_dir) / name_or_preset / "model.json";
  if (name_or_preset.find('/') == std::string::npos && fs::is_regular_file(direct)) return load_model_file(direct.string());
  for (const auto& folder : model_folders(models_dir)) {
    const std::string path = (fs::path(models_dir) / folder / "model.json").string();
    const json doc = read_descriptor(path);
    if (doc.is_object() && doc.contains("presets") && doc["presets"].is_object() && doc["presets"].contains(name_or_preset)) {
      Model m = load_model_file(path);
      apply_preset(m, name_or_preset);
      return m;
    }
  }
  std::string known;
  for (const auto& s : list_models(models_dir)) known += (known.empty() ? "" : ", ") + s.name;
  throw InputError(ErrorCode::unknown_model, name_or_preset, "no model or preset of that name; known: " + known);
}

std::vector<ModelSummary> list_models(const std::string& models_dir) {
  std::vector<ModelSummary> out;
  for (const auto& folder : model_folders(models_dir)) {
    const std::string path = (fs::path(models_dir) / folder / "model.json").string();
    const json doc = read_descriptor(path);
    if (!doc.is_object()) throw InputError(ErrorCode::wrong_type, path, "descriptor must be a JSON object");
    ModelSummary s;
    s.name = s.model = folder;
    s.description = doc.value("description", std::string());
    out.push_back(s);
    if (doc.contains("presets") && doc["presets"].is_object())
      for (const auto& [pname, p] : doc["presets"].items()) {
        ModelSummary ps;
        ps.name = pname;
        ps.model = folder;
        ps.is_preset = true;
        ps.description = p.is_object() ? p.value("description", std::string()) : std::string();
        out.push_back(ps);
      }
  }
  // Names must be unique across models and presets, or load_model would be ambiguous.
  std::set<std::string> seen;
  for (const auto& s : out)
    if (!seen.insert(s.name).second)
      throw InputError(ErrorCode::duplicate, models_dir + "/" + s.model + "/model.json",
                       "name '" + s.name + "' is used by more than one model or preset");
  // Models in name order, each followed by its presets in natural order (goes8 < goes10).
  auto natural_less = [](const std::string& a, const std::string& b) {
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
      if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
        size_t i2 = i, j2 = j;
        while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
        while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
        // Compare digit runs as numbers of any length (std::stol threw on 20 digits).
        std::string x = a.substr(i, i2 - i), y = b.substr(j, j2 - j);
        x.erase(0, std::min(x.find_first_not_of('0'), x.size()));
        y.erase(0, std::min(y.find_first_not_of('0'), y.size()));
        if (x.size() != y.size()) return x.size() < y.size();
        if (x != y) return x < y;
        i = i2, j = j2;
      } else {
        if (a[i] != b[j]) return a[i] < b[j];
        ++i, ++j;
      }
    }
    return a.size() - i < b.size() - j;
  };
  std::stable_sort(out.begin(), out.end(), [&](const ModelSummary& a, const ModelSummary& b) {
    if (a.model != b.model) return a.model < b.model;
    if (a.is_preset != b.is_preset) return !a.is_preset;
    return natural_less(a.name, b.name);
  });
  return out;
}

}  // namespace glint::render
