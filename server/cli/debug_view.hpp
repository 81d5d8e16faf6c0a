#pragma once
// The raster engine's debug views (shaded | normals | parts | wire | overlay) of one pose,
// with the overlay's annotations (text block, principal axes, centre of mass, angular
// momentum): the one implementation behind `glint render --view` and POST /v1/render?view=.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/model.hpp"
#include "server/pipeline/simulation.hpp"

namespace glint::cli {

/// What the overlay view writes beside the geometry.
struct OverlayText {
  std::vector<std::string> lines;
  render::JointAngles angles;
  std::optional<Eigen::Vector3d> omega_body_radps;
};

/// The overlay text of a scenario's frame (model, epoch, phase, range, attitude model).
OverlayText frame_overlay_text(const server::Scenario& scenario, const server::Simulation::Frame& frame);
/// The overlay text of a model seen from body-frame directions (model, phase).
OverlayText model_overlay_text(const std::string& model, double phase_angle_deg, const render::JointAngles& angles);

struct DebugImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  ///< 8-bit RGB, row 0 at the top
  render::RenderResult raster;     ///< the raster engine's intensities of the same view
  double view_s = 0.0;             ///< [s] drawing the view
};

/// True if this build has the raster engine (OSMesa found at configure time).
bool have_debug_views();
/// The view names ("shaded" … "overlay"); empty without the raster engine.
std::vector<std::string> debug_view_list();
/// InputError naming `field` for an unknown view, or when the build has no raster engine.
void check_debug_view(const std::string& view_name, const std::string& field);
/// Draws `view_name` (InputError naming `field` for an unknown view, or when the build has no
/// raster engine). The raster engine draws direct sunlight only (earthshine is switched off).
DebugImage draw_debug_image(const std::string& view_name, const std::string& field, const render::Model& model,
                            const render::MaterialLibrary& materials, const render::RenderSettings& settings,
                            const render::Pose& pose, const render::ViewGeometry& view, const OverlayText& text);

}  // namespace glint::cli
