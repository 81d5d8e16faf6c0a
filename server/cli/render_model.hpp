#pragma once
// The model and pose `glint render` draws: a built-in primitive (builtin:NAME) or a model
// descriptor from the assets, with --articulation angles applied.
#include <Eigen/Core>

#include <string>

#include "renderer/model/model.hpp"
#include "server/cli/global_options.hpp"

namespace glint::cli {

struct RenderModel {
  render::Model model;
  render::Pose pose;
  render::JointAngles angles;  ///< the pose's joint angles [rad]
};

/// InputError naming --model / --articulation for an unknown model or joint.
RenderModel load_render_model(const GlobalOptions& global, const std::string& name, const std::string& articulation,
                              const Eigen::Vector3d& sun_dir_body);

}  // namespace glint::cli
