// Bad descriptors fail with an InputError naming the item (file#JSON pointer).
#include <catch2/catch.hpp>

#include <filesystem>
#include <cstdint>
#include <fstream>

#include "dynamics/core/error.hpp"
#include "renderer/model/load_model.hpp"

using namespace glint::render;
namespace fs = std::filesystem;

namespace {

const char* kGood = R"({
  "format": "glint.model/1", "name": "t", "description": "test",
  "optical": {"lambert50": {"rho": 0.5, "s": 0}},
  "parts": [{"name": "a", "mesh": "cube.obj", "material": "lambert50"},
            {"name": "b", "parent": "a", "mesh": "cube.obj", "material": "lambert50"}],
  "joints": [{"name": "j", "child": "b", "axis": [0, 0, 1], "origin_m": [0, 0, 0], "default_deg": 0,
              "limits_deg": [-90, 90], "law": "fixed"}],
  "mass": {"mass_kg": 1, "com_m": [0, 0, 0], "inertia_kgm2": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "moving_parts": []}
})";

const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

std::string write_model(const std::string& tag, std::string json, const std::string& obj = kCube) {
  const fs::path dir = fs::temp_directory_path() / ("glint_model_test_" + tag);
  fs::create_directories(dir);
  std::ofstream(dir / "model.json") << json;
  std::ofstream(dir / "cube.obj") << obj;
  return (dir / "model.json").string();
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

void expect_error(const std::string& tag, const std::string& json, const std::string& where_part,
                  const std::string& code, const std::string& obj = kCube) {
  INFO(tag);
  try {
    load_model_file(write_model(tag, json, obj));
    FAIL("accepted a bad descriptor");
  } catch (const glint::InputError& e) {
    INFO(e.what());
    CHECK(e.where().find(where_part) != std::string::npos);
    CHECK(e.code_name() == code);
  }
}

}  // namespace

TEST_CASE("a good synthetic descriptor loads", "[model]") {
  Model m = load_model_file(write_model("good", kGood));
  CHECK(m.parts.size() == 2);
  CHECK(m.joints.size() == 1);
}

TEST_CASE("bad descriptors name the offending item", "[model]") {
  expect_error("parent", replace(kGood, "\"parent\": \"a\"", "\"parent\": \"zz\""), "/parts/1/parent", "unknown_part");
  expect_error("child", replace(kGood, "\"child\": \"b\"", "\"child\": \"q\""), "/joints/0/child", "unknown_part");
  expect_error("axis", replace(kGood, "\"axis\": [0, 0, 1]", "\"axis\": [0, 0, 2]"), "/joints/0/axis", "invalid_value");
  expect_error("spd", replace(kGood, "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "[[1, 0, 0], [0, -1, 0], [0, 0, 1]]"),
               "/mass/inertia_kgm2", "invalid_inertia");
  expect_error("sym", replace(kGood, "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "[[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]"),
               "/mass/inertia_kgm2", "invalid_inertia");
  expect_error("mesh", replace(kGood, "\"mesh\": \"cube.obj\"", "\"mesh\": \"nope.obj\""), "/parts/0/mesh", "file_not_found");
  expect_error("optical", replace(kGood, "\"material\": \"lambert50\"}", "\"material\": \"unobtainium\"}"),
               "/parts/0/material", "unknown_material");
  expect_error("unknown_key", replace(kGood, "\"name\": \"t\"", "\"name\": \"t\", \"colour\": 3"), "colour", "unknown_field");
  expect_error("default", replace(kGood, "\"default_deg\": 0", "\"default_deg\": 100"), "/joints/0/default_deg", "out_of_range");
  // degenerate triangle: the last face repeats a collinear triple
  expect_error("degenerate", kGood, "/parts/0/mesh", "invalid_mesh", std::string(kCube) + "v 2 0 0\nf 1 2 9\n");
  // a closed part with a missing face is not watertight
  std::string open = kCube;
  open = replace(open, "f 4 5 8\n", "");
  expect_error("open", kGood, "/parts/0/mesh", "invalid_mesh", open);
  // inverted cube: inward normals
  expect_error("inward", kGood, "/parts/0/mesh", "invalid_mesh",
               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
               "f 1 2 3\nf 1 3 4\nf 5 7 6\nf 5 8 7\nf 1 6 2\nf 1 5 6\nf 2 7 3\nf 2 6 7\nf 3 8 4\nf 3 7 8\nf 4 5 1\nf 4 8 5\n");
  expect_error("format", replace(kGood, "glint.model/1", "glint.model/9"), "/format", "unsupported_format");
}

TEST_CASE("unknown model names list the known ones", "[model]") {
  CHECK_THROWS_WITH(load_model(std::string(GLINT_ASSETS_DIR) + "/models", "goes99"), Catch::Contains("goes8"));
}

// A glTF 2.0 part: node translation applied, primitives grouped by their material names.
TEST_CASE("glTF 2.0 meshes load with node transforms and per-primitive materials", "[model]") {
  // Unit cube: 8 float32 vertices + 36 uint16 indices, two primitives (bottom/rest).
  const float v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::uint16_t bottom[6] = {0, 2, 1, 0, 3, 2};
  const std::uint16_t rest[30] = {4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  std::string bytes(reinterpret_cast<const char*>(v), sizeof v);
  bytes.append(reinterpret_cast<const char*>(bottom), sizeof bottom);
  bytes.append(reinterpret_cast<const char*>(rest), sizeof rest);
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    unsigned n = (unsigned char)bytes[i] << 16;
    if (i + 1 < bytes.size()) n |= (unsigned char)bytes[i + 1] << 8;
    if (i + 2 < bytes.size()) n |= (unsigned char)bytes[i + 2];
    enc += b64[(n >> 18) & 63];
    enc += b64[(n >> 12) & 63];
    enc += i + 1 < bytes.size() ? b64[(n >> 6) & 63] : '=';
    enc += i + 2 < bytes.size() ? b64[n & 63] : '=';
  }
  const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "translation": [10, 0, 0]}],
    "materials": [{"name": "base"}, {"name": "walls"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0},
                               {"attributes": {"POSITION": 0}, "indices": 2, "material": 1}]}],
    "buffers": [{"byteLength": )" + std::to_string(bytes.size()) + R"(, "uri": "data:application/octet-stream;base64,)" + enc + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96},
                    {"buffer": 0, "byteOffset": 96, "byteLength": 12},
                    {"buffer": 0, "byteOffset": 108, "byteLength": 60}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
                  {"bufferView": 2, "componentType": 5123, "count": 30, "type": "SCALAR"}]})";
  const fs::path dir = fs::temp_directory_path() / "glint_model_test_gltf";
  fs::create_directories(dir);
  std::ofstream(dir / "cube.gltf") << gltf;
  std::ofstream(dir / "model.json") << R"({"format": "glint.model/1", "name": "g", "description": "gltf",
    "optical": {"white_paint": {"rho": 0.75, "s": 0}, "graphite": {"rho": 0.07, "s": 0}},
    "parts": [{"name": "c", "mesh": "cube.gltf", "materials": {"base": "graphite", "walls": "white_paint"}}],
    "joints": [], "mass": {"mass_kg": 1, "com_m": [0, 0, 0], "inertia_kgm2": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "moving_parts": []}})";
  Model m = load_model_file((dir / "model.json").string());
  REQUIRE(m.parts.size() == 1);
  const Mesh& mesh = m.parts[0].mesh;
  CHECK(mesh.triangles.size() == 12);
  CHECK(mesh.positions.size() == 8);  // welded across the two primitives
  for (const auto& p : mesh.positions) CHECK(p.x() >= 10.0f);  // node translation applied
  double graphite_area = 0;
  for (const auto& f : m.facets)
    if (f.albedo == 0.07) {
      graphite_area += f.area_m2;
      CHECK(f.normal_part.z() == Approx(-1.0));
    }
  CHECK(graphite_area == Approx(1.0));
}

TEST_CASE("shading normals: crease-angle smoothing and file normals", "[model]") {
  // A cube smoothed with a 30 deg crease keeps its faces flat: 24 split vertices, face normals.
  Model m = load_model_file(write_model("crease", replace(kGood, "\"mesh\": \"cube.obj\", \"material\": \"lambert50\"}",
                                                           "\"mesh\": \"cube.obj\", \"material\": \"lambert50\", \"smooth_angle_deg\": 30}")));
  const Mesh& mesh = m.parts[0].mesh;
  REQUIRE(mesh.normals.size() == 24);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f n = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]).normalized();
    for (auto v : t) CHECK((mesh.normals[v] - n).norm() < 1e-6f);
  }
  // With a 90 deg-plus crease nothing is sharp: a corner's normal is the diagonal.
  Model r = load_model_file(write_model("round", replace(kGood, "\"mesh\": \"cube.obj\", \"material\": \"lambert50\"}",
                                                         "\"mesh\": \"cube.obj\", \"material\": \"lambert50\", \"smooth_angle_deg\": 90}")));
  CHECK(r.parts[0].mesh.normals.size() == 8);
  for (const auto& n : r.parts[0].mesh.normals) CHECK(std::abs(std::abs(n.x()) - 1 / std::sqrt(3.0f)) < 1e-5f);
  // file_normals on a mesh without normals
  expect_error("no_normals", replace(kGood, "\"mesh\": \"cube.obj\", \"material\": \"lambert50\"}",
                                     "\"mesh\": \"cube.obj\", \"material\": \"lambert50\", \"file_normals\": true}"),
               "/parts/0/mesh", "invalid_mesh");
}

TEST_CASE("presets are found by name and names must be unique", "[model]") {
  const fs::path root = fs::temp_directory_path() / "glint_model_test_catalogue";
  fs::remove_all(root);
  auto add = [&](const std::string& folder, const std::string& json) {
    fs::create_directories(root / folder);
    std::ofstream(root / folder / "model.json") << json;
    std::ofstream(root / folder / "cube.obj") << kCube;
  };
  add("alpha", replace(kGood, "\"moving_parts\": []}", "\"moving_parts\": []}, \"presets\": {\"alpha_tilted\": {\"description\": \"d\", \"angles_deg\": {\"j\": 30}}}"));
  Model m = load_model(root.string(), "alpha_tilted");
  CHECK(m.preset == "alpha_tilted");
  CHECK(m.joints[0].default_rad == Approx(30 * M_PI / 180));
  CHECK(list_models(root.string()).size() == 2);
  // an out-of-limit preset angle is rejected, naming the preset
  add("beta", replace(kGood, "\"moving_parts\": []}", "\"moving_parts\": []}, \"presets\": {\"beta_bad\": {\"description\": \"d\", \"angles_deg\": {\"j\": 95}}}"));
  try {
    load_model(root.string(), "beta_bad");
    FAIL("accepted");
  } catch (const glint::InputError& e) {
    CHECK(e.where().find("/presets/beta_bad/angles_deg/j") != std::string::npos);
  }
  fs::remove_all(root / "beta");
  add("gamma", replace(kGood, "\"moving_parts\": []}", "\"moving_parts\": []}, \"presets\": {\"alpha\": {\"description\": \"d\", \"angles_deg\": {}}}"));
  CHECK_THROWS_WITH(list_models(root.string()), Catch::Contains("more than one"));
}
