// The debug views' names (executable side: the CLI and the service parse them without loading
// the raster module; the pictures themselves are view_image.cpp, inside it).
#include <string>
#include <vector>

#include "dynamics/core/error.hpp"
#include "renderer/raster/raster_engine.hpp"

namespace glint::render {

const std::vector<std::string>& debug_view_names() {
  static const std::vector<std::string> names{"shaded", "normals", "parts", "wire", "overlay"};
  return names;
}

DebugView parse_debug_view(const std::string& name, const std::string& where) {
  const auto& n = debug_view_names();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<DebugView>(i);
  std::string known;
  for (const auto& k : n) known += (known.empty() ? "" : ", ") + k;
  throw InputError(ErrorCode::invalid_value, where, "unknown view '" + name + "' (known: " + known + ")");
}

}  // namespace glint::render
