#pragma once
// The raster engine ("raster"): OpenGL 4.5 core on OSMesa (llvmpipe), headless. Deterministic
// and fast, for preview light curves and debug images of the geometry behind a glint.
//
// Light curve (render): a G-buffer of the observer's frame (same OrthoCamera pixels as the path
// tracer) and the Sun's shadow map are rasterised in float framebuffers; each pixel is shaded on
// the CPU with the material library's own BRDFs (the path tracer's code: Ashikhmin–Shirley,
// Lambert, vertex normals, macro roughness), direct sunlight from the Sun's disk (a fixed
// quadrature for narrow lobes near their mirror direction, sun_disk.hpp; the centre direction
// elsewhere), self-shadowing from the shadow map (centre direction). No inter-reflection, no
// Earthshine: it is the path tracer at max_depth 1 with a shadow map (docs/raster.md lists the
// differences). sigma_m2 = 0, samples = pixels shaded.
//
// Debug views (draw_view): shaded | normals | parts | wire | overlay as 8-bit RGB images.
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/render_engine.hpp"

namespace glint::render {

enum class DebugView { shaded, normals, parts, wire, overlay };

/// "shaded" … "overlay"; InputError(where) naming the known views otherwise.
DebugView parse_debug_view(const std::string& name, const std::string& where = "--view");
const std::vector<std::string>& debug_view_names();

/// What the overlay view annotates besides the model (all optional; body frame).
struct OverlayInfo {
  std::vector<std::string> text;                 ///< the text block, one line each (epoch, phase, range, ...)
  std::optional<Eigen::Vector3d> h_body;         ///< angular momentum direction
  std::optional<Eigen::Matrix3d> principal_axes; ///< columns: principal axes in B
  Eigen::Vector3d com_body_m = Eigen::Vector3d::Zero();
};

/// An 8-bit RGB image, row 0 at the top (PNG orientation).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

class RasterEngine final : public RenderEngine {
 public:
  RasterEngine(const Model& model, const MaterialLibrary& materials, const RenderSettings& settings);
  ~RasterEngine() override;
  RenderResult render(const Pose& pose, const ViewGeometry& view, SampleKey key, FrameImages* images) const override;
  const RenderSettings& settings() const override { return settings_; }

  /// One debug view at `pose`/`view` (the light-curve frame, first band for shading).
  RgbImage draw_view(DebugView kind, const Pose& pose, const ViewGeometry& view, const OverlayInfo& overlay = {}) const;

  /// [px] side of the square shadow map for an image whose longer side is `resolution`.
  static int shadow_map_size(int resolution);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderSettings settings_;
};

/// The raster engine with settings validated (InputError naming the key).
std::unique_ptr<RasterEngine> make_raster_engine(const Model& model, const MaterialLibrary& materials,
                                                 const RenderSettings& settings);

}  // namespace glint::render
