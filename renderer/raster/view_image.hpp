#pragma once
// Turns a shaded raster frame into one of the debug views (8-bit RGB, row 0 at the top):
// shaded (tone-mapped direct light + a little ambient so shadowed parts stay visible),
// normals (body-frame shading normal as RGB), parts (false colour per part, legend with the
// part's material), wire (triangle edges over shaded, hidden lines removed by the G-buffer),
// overlay (shaded + body axes, principal axes, H, Sun and observer arrows, joint names and a
// text block; OpenCV's Hershey fonts via imgproc).
#include <vector>

#include "renderer/raster/raster_engine.hpp"
#include "renderer/raster/rasterize.hpp"

namespace glint::render::raster {

struct ViewInputs {
  const OrthoCamera& cam;  ///< output pixels
  const OrthoCamera& sub;  ///< G-buffer pixels
  int supersample;
  const GBuffer& g;
  const std::vector<float>& radiance;  ///< [band][sub-pixel], band 0 is shown
  const std::vector<float>& lit;
  const std::vector<Eigen::Vector3f>& n_shade;
  const Model& model;
  const Pose& pose;
  Eigen::Vector3d sun, obs;
};

RgbImage compose_view(DebugView kind, const ViewInputs& in, const OverlayInfo& overlay);

}  // namespace glint::render::raster
