// libFuzzer target: mesh import through the project's loader (assimp + welding + node
// traversal + confinement) and the mesh check. The first byte picks the format (OBJ or glTF).
// InputError is the expected outcome for malformed input.
#include <cstdint>

#include "dynamics/core/error.hpp"
#include "fuzz_file.hpp"
#include "renderer/model/mesh_check.hpp"
#include "renderer/model/mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool gltf = (data[0] & 1) != 0;
  const std::string path = glint::fuzz::write_input(data + 1, size - 1, gltf ? "mesh.gltf" : "mesh.obj");
  try {
    const glint::render::ImportedMesh m = glint::render::import_mesh(path, "/parts/0/mesh", (data[0] & 2) != 0);
    glint::render::check_mesh(m.mesh);
  } catch (const glint::InputError&) {
  }
  return 0;
}
