#pragma once
// The two OpenGL passes of the raster engine, read back to the CPU:
//  - depth_pass: the Sun's shadow map (orthographic along −ŝ, depth only);
//  - gbuffer_pass: per pixel of the observer's frame, the body-frame position, part index,
//    interpolated part-frame vertex normal and triangle index (two RGBA32F targets).
// Both use the camera of OrthoCamera (same axes and pixel grid as the path tracer). Rows are
// returned top-down (GL reads bottom-up; flipped here, once).
#include <cstdint>
#include <vector>

#include "renderer/integrator/camera.hpp"
#include "renderer/model/model.hpp"

namespace glint::render::raster {

/// The model's triangles expanded (3 vertices each: position, vertex normal or 0), per part.
struct MeshData {
  std::uint64_t engine_id = 0;  ///< key of the per-thread GL copy
  std::vector<float> vertices;  ///< 6 floats per vertex
  std::vector<int> first, count;
  static MeshData from_model(const Model& model, std::uint64_t engine_id);
};

struct GBuffer {
  int width = 0, height = 0;
  std::vector<float> g0;  ///< RGBA: body position [m], part index + 1 (0 = background)
  std::vector<float> g1;  ///< RGBA: interpolated vertex normal (part frame), triangle index
};

struct DepthMap {
  int width = 0, height = 0;
  std::vector<float> depth;  ///< window depth in [0, 1], 0 at depth_m of the camera (1 = nothing)
};

/// Half-open depth range used by both passes: window depth d = (cam.depth_m − p·w) / range_m.
double depth_range_m(const Model& model, const Pose& pose, const OrthoCamera& cam);

void depth_pass(const MeshData& mesh, const Pose& pose, const OrthoCamera& cam, double range_m, DepthMap& out);
void gbuffer_pass(const MeshData& mesh, const Pose& pose, const OrthoCamera& cam, double range_m, GBuffer& out);

}  // namespace glint::render::raster
