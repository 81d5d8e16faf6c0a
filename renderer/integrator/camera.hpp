#pragma once
// Orthographic camera looking along −ô_B, re-fitted per epoch to the projected bounds of the
// posed model. Image axes: u points to the Sun's side of the view (the Sun's direction
// projected on the image plane), v = ô × u is image "up"; if the Sun is (anti)parallel to
// the view, u is any unit vector ⟂ ô (deterministic).
#include <Eigen/Core>

#include <vector>

#include "renderer/model/model.hpp"

namespace glint::render {

struct OrthoCamera {
  Eigen::Vector3d w;        ///< unit, toward the observer (rays travel along −w)
  Eigen::Vector3d u, v;     ///< image axes
  double u0 = 0, v0 = 0;    ///< [m] image-plane coordinates of the top-left corner (u min, v max)
  double pixel_m = 0;       ///< [m] pixel side
  double depth_m = 0;       ///< [m] w-coordinate of ray origins (in front of every vertex)
  int width = 0, height = 0;

  /// Ray origin for image-plane position (x, y) in pixels from the top-left corner.
  Eigen::Vector3d origin(double x_px, double y_px) const {
    return u * (u0 + x_px * pixel_m) + v * (v0 - y_px * pixel_m) + w * depth_m;
  }
  double frame_area_m2() const { return width * height * pixel_m * pixel_m; }

  /// Fits the frame to the vertices of every part of `model` placed by `pose`, square pixels,
  /// the longer side `resolution` pixels. An empty model gets a 1 m frame. Depends only on the
  /// model and pose (not on an engine's scene), so every engine frames identical pixels.
  static OrthoCamera fit(const Model& model, const Pose& pose, const Eigen::Vector3d& obs_dir,
                         const Eigen::Vector3d& sun_dir, int resolution);

  /// Image-plane position (x right, y down, pixels from the top-left corner) of a body-frame point.
  Eigen::Vector2d project(const Eigen::Vector3d& p_body) const {
    return {(p_body.dot(u) - u0) / pixel_m, (v0 - p_body.dot(v)) / pixel_m};
  }
};

}  // namespace glint::render
