// Hostile meshes (issue #11): huge strip meshes and deep node chains must not overflow the
// stack, files may not reach outside the model's folder, and non-finite vertices are named as such.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dynamics/core/error.hpp"
#include "renderer/model/load_model.hpp"
#include "renderer/model/mesh_check.hpp"
#include "renderer/model/mesh_import.hpp"

using namespace glint::render;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("glint_mesh_hardening_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// One triangle as a glTF 2.0 file whose node chain is `depth` levels deep (mesh on the leaf).
std::string deep_gltf(int depth, const std::string& buffer_uri = "") {
  // 3 float32 positions + 3 uint16 indices (padded to 4 bytes) = 36 + 8 bytes.
  const unsigned char bytes[44] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,       0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 0, 0,
                                   0, 0, 0, 0, 0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0};
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (int i = 0; i < 44; i += 3) {
    unsigned v = bytes[i] << 16 | (i + 1 < 44 ? bytes[i + 1] << 8 : 0) | (i + 2 < 44 ? bytes[i + 2] : 0);
    enc += b64[(v >> 18) & 63];
    enc += b64[(v >> 12) & 63];
    enc += i + 1 < 44 ? b64[(v >> 6) & 63] : '=';
    enc += i + 2 < 44 ? b64[v & 63] : '=';
  }
  const std::string uri = buffer_uri.empty() ? "data:application/octet-stream;base64," + enc : buffer_uri;
  std::ostringstream os;
  os << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)";
  for (int i = 0; i < depth; ++i) os << (i ? "," : "") << R"({"children":[)" << i + 1 << "]}";
  os << (depth ? "," : "") << R"({"mesh":0}],)"
     << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
     << R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
     << R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],)"
     << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],)"
     << R"("buffers":[{"byteLength":44,"uri":")" << uri << R"("}]})";
  return os.str();
}

std::string import_error(const fs::path& file) {
  try {
    import_mesh(file.string(), "/parts/0/mesh");
  } catch (const glint::InputError& e) {
    return std::string(e.code_name()) + ": " + e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a strip-ordered ribbon of a million triangles checks without deep recursion", "[mesh][hardening]") {
  // Vertices in two rows, triangles in strip order: the old recursive union-find built a chain
  // as long as the mesh and overflowed the stack. Independent counts: one component, and an
  // open ribbon of n quads has 2n + 2 boundary edges.
  const std::uint32_t n = 500000;
  Mesh m;
  for (std::uint32_t i = 0; i <= n; ++i) {
    m.positions.emplace_back(float(i) * 0.01f, 0.0f, 0.0f);
    m.positions.emplace_back(float(i) * 0.01f, 0.01f, 0.0f);
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    m.triangles.push_back({a, c, b});
    m.triangles.push_back({b, c, d});
  }
  m.material_of_triangle.assign(m.triangles.size(), 0);
  const MeshCheck c = check_mesh(m);
  CHECK(c.components == 1);
  CHECK(c.unmatched_edges == 2 * long(n) + 2);
  CHECK(c.degenerate_triangle == -1);
}

TEST_CASE("glTF node chains: a shallow one loads, a 10,000-deep one is refused clearly", "[mesh][hardening]") {
  const fs::path dir = fresh_dir("deep");
  std::ofstream(dir / "shallow.gltf") << deep_gltf(50);
  const ImportedMesh im = import_mesh((dir / "shallow.gltf").string(), "/parts/0/mesh");
  CHECK(im.mesh.triangles.size() == 1);
  std::ofstream(dir / "deep.gltf") << deep_gltf(10000);
  const std::string err = import_error(dir / "deep.gltf");
  INFO(err);
  CHECK(err.find("invalid_mesh") == 0);
  CHECK(err.find("deeper than 1000") != std::string::npos);
}

TEST_CASE("mesh files cannot reach outside the model's folder", "[mesh][hardening]") {
  const fs::path dir = fresh_dir("confine");
  fs::create_directories(dir / "model");
  std::ofstream(dir / "secret.bin") << std::string(44, '\0');
  // glTF buffer URI escaping the folder.
  std::ofstream(dir / "model" / "escape.gltf") << deep_gltf(0, "../secret.bin");
  std::string err = import_error(dir / "model" / "escape.gltf");
  INFO(err);
  CHECK(err.find("path_outside_model") == 0);
  // OBJ material library escaping the folder.
  std::ofstream(dir / "model" / "escape.obj") << "mtllib ../../../../etc/passwd\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  err = import_error(dir / "model" / "escape.obj");
  INFO(err);
  CHECK(err.find("path_outside_model") == 0);
  // A buffer that is a device, not a file (through a symlink inside the folder).
  fs::create_symlink("/dev/zero", dir / "model" / "zero.bin");
  std::ofstream(dir / "model" / "device.gltf") << deep_gltf(0, "zero.bin");
  err = import_error(dir / "model" / "device.gltf");
  INFO(err);
  CHECK(err.find("path_outside_model") == 0);
  // The mesh itself: a device is refused before assimp sees it.
  try {
    import_mesh("/dev/zero", "/parts/0/mesh");
    FAIL("accepted /dev/zero");
  } catch (const glint::InputError& e) {
    CHECK(e.code_name() == "not_a_regular_file");
  }
  // model.json mesh paths stay inside too.
  std::ofstream(dir / "model" / "model.json") << R"({"format": "glint.model/1", "name": "m", "description": "d",
    "optical": {"l": {"rho": 0.5, "s": 0}}, "parts": [{"name": "a", "mesh": "../../x.obj", "material": "l"}],
    "joints": [], "mass": {"mass_kg": 1, "com_m": [0, 0, 0], "inertia_kgm2": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "moving_parts": []}})";
  try {
    load_model_file((dir / "model" / "model.json").string());
    FAIL("accepted a mesh outside the folder");
  } catch (const glint::InputError& e) {
    CHECK(e.code_name() == "path_outside_model");
    CHECK(e.where().find("/parts/0/mesh") != std::string::npos);
  }
}

TEST_CASE("non-finite vertices are reported as such", "[mesh][hardening]") {
  const fs::path dir = fresh_dir("nan");
  std::ofstream(dir / "inf.obj") << "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string err = import_error(dir / "inf.obj");
  INFO(err);
  CHECK(err.find("non-finite") != std::string::npos);
}

TEST_CASE("preset names with long digit runs sort without overflow", "[model][hardening]") {
  // natural_less used std::stol on digit runs: a 20-digit run threw out_of_range (exit 4).
  const fs::path dir = fresh_dir("presets");
  fs::create_directories(dir / "m");
  std::ofstream(dir / "m" / "cube.obj")
      << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  std::ofstream(dir / "m" / "model.json") << R"({"format": "glint.model/1", "name": "m", "description": "d",
    "optical": {"l": {"rho": 0.5, "s": 0}},
    "parts": [{"name": "a", "mesh": "cube.obj", "material": "l"}, {"name": "b", "parent": "a", "mesh": "cube.obj", "material": "l"}],
    "joints": [{"name": "j", "child": "b", "axis": [0, 0, 1], "origin_m": [0, 0, 0], "default_deg": 0, "limits_deg": [-90, 90], "law": "fixed"}],
    "mass": {"mass_kg": 1, "com_m": [0, 0, 0], "inertia_kgm2": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "moving_parts": []},
    "presets": {"stol123456789012345678901": {"description": "x", "angles_deg": {"j": 1}},
                "stol2": {"description": "y", "angles_deg": {"j": 2}},
                "stol0010": {"description": "z", "angles_deg": {"j": 3}}}})";
  const auto models = list_models(dir.string());
  REQUIRE(models.size() == 4);
  CHECK(models[1].name == "stol2");
  CHECK(models[2].name == "stol0010");
  CHECK(models[3].name == "stol123456789012345678901");
}
