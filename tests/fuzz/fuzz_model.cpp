// libFuzzer target: model.json (glint.model/1) with a fixed closed cube mesh beside it: the
// strict JSON reader, parts/joints/mass/presets, mesh path confinement, mass properties.
#include <cstdint>
#include <fstream>

#include "dynamics/core/error.hpp"
#include "fuzz_file.hpp"
#include "renderer/model/load_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool cube = [] {
    std::ofstream(glint::fuzz::dir() + "/cube.obj")
        << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
           "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    return true;
  }();
  (void)cube;
  const std::string path = glint::fuzz::write_input(data, size, "model.json");
  try {
    glint::render::load_model_file(path);
  } catch (const glint::InputError&) {
  }
  return 0;
}
