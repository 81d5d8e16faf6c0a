#pragma once
// Overlay frames of a light curve (scenario outputs.overlay_every = k): every k-th epoch, the
// raster engine's `overlay` view (docs/raster.md) as frames/overlay_<index>.png beside the
// path-traced frames/frame_<index>.*, annotated with that epoch's row: epoch, phase angle,
// range, magnitude per band, I_d, tumbling mode, P_φ̄, P_ψ.
//
// Drawn on the worker that computed the row, in its own GL context (the raster engine keeps one
// per thread), so it runs in parallel with the other epochs; the image is a pure function of
// the scenario and the row, identical for any thread count. Written under a temporary name and
// renamed into place. The light curve itself is not touched.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "server/output/lightcurve_row.hpp"
#include "server/pipeline/simulation.hpp"

namespace glint::render {
class RenderEngine;
}

namespace glint::server {

class OverlayFrames {
 public:
  /// Inactive (due() always false) if `out_dir` is empty or the scenario asks for none; else
  /// builds the raster engine (outputs.overlay_resolution, the scenario's bands) before the
  /// run, loading the raster module (ComputeError opengl if it is missing: exit 3).
  OverlayFrames(const Simulation& sim, const std::string& out_dir);
  ~OverlayFrames();
  OverlayFrames(const OverlayFrames&) = delete;
  OverlayFrames& operator=(const OverlayFrames&) = delete;

  bool due(std::uint64_t index) const;
  /// Draws and writes the overlay of epoch row.index (thread-safe). ComputeError on failure.
  void write(const LightCurveRow& row) const;
  /// The file of epoch `index`: <out_dir>/frames/overlay_<index, 6 digits>.png.
  std::string path(std::uint64_t index) const;

 private:
  const Simulation& sim_;
  std::string out_dir_;
  std::uint64_t every_ = 0;
  std::unique_ptr<render::RenderEngine> engine_;  ///< made by the raster module (raster_module.hpp)
};

/// The overlay's text block for `row` of `sim` (one line each).
std::vector<std::string> overlay_text(const Simulation& sim, const LightCurveRow& row);

}  // namespace glint::server
