#pragma once
// The renderer's public interface, called by the light-curve pipeline and `glint render`.
// Everything is in the body frame B with the Sun and the observer as unit directions; the
// result is per unit solar irradiance at the object and at unit distance, so the pipeline
// scales by E_sun,band / d² (see docs/renderer.md).
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/core/constants.hpp"
#include "renderer/film/frame_images.hpp"
#include "renderer/integrator/render_settings.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/model.hpp"
#include "renderer/sampling/sample_key.hpp"

namespace glint::render {

/// The Earth as a Lambertian sphere lit by the Sun, seen from the object.
struct EarthshineGeometry {
  Eigen::Vector3d earth_dir_body;     ///< unit, object → Earth centre, body frame
  double earth_distance_m = 0.0;      ///< [m] object → Earth centre
  double earth_radius_m = kEarthEquatorialRadius_m;  ///< [m]
};

struct ViewGeometry {
  Eigen::Vector3d sun_dir_body;  ///< unit, object → Sun, body frame
  Eigen::Vector3d obs_dir_body;  ///< unit, object → observer, body frame
  std::optional<EarthshineGeometry> earth;  ///< used only if RenderSettings::earthshine
};

struct BandIntensity {
  double intensity_m2 = 0.0;  ///< [m²] radiant intensity toward the observer / solar irradiance at the object
  /// [m²] its 1σ Monte Carlo standard error. A deterministic engine (raster) reports 0: it has
  /// no sampling noise, and its approximation error (docs/raster.md) is a bias, not a σ.
  double sigma_m2 = 0.0;
  /// Estimator samples: camera paths (path tracer), or pixels shaded (deterministic engine).
  std::uint64_t samples = 0;
};

struct RenderResult {
  std::vector<BandIntensity> bands;  ///< aligned with RenderSettings::bands
  double render_s = 0.0;             ///< [s] wall time of render()
  int spp = 0;                       ///< samples per pixel taken
  int width = 0, height = 0;         ///< image size [px]
  double frame_area_m2 = 0.0;        ///< [m²] area of the framed image in the object plane
  std::uint64_t rays = 0;            ///< rays traced (camera + shadow + bounce)
  bool noise_target_missed = false;  ///< adaptive mode: σ > target × intensity in some band after the final pass
};

/// Concurrency contract. `render` is const and callable concurrently from any number of
/// threads (the pipeline renders epochs in parallel; the service renders jobs in parallel).
/// An engine owns whatever per-thread state it needs: the path tracer shares read-only BVHs;
/// the raster engine keeps one OpenGL (OSMesa) context per calling thread, because a GL context
/// is current on one thread at a time and must never be shared. The result is a pure function
/// of (model, settings, pose, view, key) — bit-identical for any thread count.
class RenderEngine {
 public:
  virtual ~RenderEngine() = default;
  /// Renders one epoch of one curve (see the contract above; `key` = {curve, epoch}). `images` may be null.
  virtual RenderResult render(const Pose& pose, const ViewGeometry& view, SampleKey key,
                              FrameImages* images) const = 0;
  virtual const RenderSettings& settings() const = 0;
};

/// The path tracer; validates settings (InputError naming the field) and builds the part BVHs
/// once. Front ends use make_render_engine (renderer/integrator/make_render_engine.hpp).
std::unique_ptr<RenderEngine> make_path_tracer(const Model& model, const MaterialLibrary& materials,
                                               const RenderSettings& settings);

}  // namespace glint::render
