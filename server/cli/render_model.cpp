#include "server/cli/render_model.hpp"

#include "renderer/model/articulation.hpp"
#include "renderer/scene/model_source.hpp"

namespace glint::cli {

RenderModel load_render_model(const GlobalOptions& global, const std::string& name, const std::string& articulation,
                              const Eigen::Vector3d& sun_dir_body) {
  RenderModel rm{render::resolve_model(assets_dir(global), name, "--model"), {}, {}};
  // --articulation over the defaults (preset); Sun-tracking joints not named there turn to
  // the Sun, as an active satellite's arrays do. Table laws keep their default angle (no time).
  render::JointAngles angles = render::parse_joint_angles(rm.model, articulation, "--articulation");
  for (size_t j = 0; j < rm.model.joints.size(); ++j) {
    const auto& joint = rm.model.joints[j];
    const bool named = articulation.find(joint.name + "=") != std::string::npos;
    if (joint.law == render::ArticulationLaw::sun_tracking && !named)
      angles[j] = render::sun_tracking_angle(rm.model, static_cast<int>(j), angles, sun_dir_body);
  }
  rm.pose = render::pose_model(rm.model, angles);
  rm.angles = angles;
  return rm;
}

}  // namespace glint::cli
