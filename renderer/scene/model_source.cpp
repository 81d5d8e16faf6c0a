#include "renderer/scene/model_source.hpp"

#include "dynamics/core/error.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/model/load_model.hpp"
#include "renderer/scene/primitives.hpp"

namespace glint::render {

Model resolve_model(const std::string& assets_dir, const std::string& name, const std::string& where) {
  const std::string prefix = "builtin:";
  if (name.rfind(prefix, 0) == 0) {
    auto m = builtin_primitive(name.substr(prefix.size()));
    if (!m) {
      std::string known;
      for (const auto& n : builtin_primitive_names()) known += (known.empty() ? "" : ", ") + prefix + n;
      throw InputError(ErrorCode::unknown_model, where, "unknown built-in model '" + name + "' (known: " + known + ")");
    }
    return std::move(*m);
  }
  try {
    return load_model(assets_dir + "/models", name);
  } catch (const InputError& e) {
    if (e.code() == ErrorCode::unknown_model || e.code() == ErrorCode::file_not_found)
      throw InputError(e.code(), where, e.message() + " (or builtin:sphere|plate|cube|vgroove|mirror_sphere)");
    throw;
  }
}

Pose default_pose(const Model& model, const JointAngles& angles_rad) {
  return pose_model(model, angles_rad.empty() ? default_angles(model) : angles_rad);
}

}  // namespace glint::render
