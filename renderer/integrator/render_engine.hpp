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

#include "renderer/film/frame_images.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/model.hpp"
#include "renderer/sampling/sample_key.hpp"

namespace glint::render {

/// The Earth as a Lambertian sphere lit by the Sun, seen from the object.
struct EarthshineGeometry {
  Eigen::Vector3d earth_dir_body;     ///< unit, object → Earth centre, body frame
  double earth_distance_m = 0.0;      ///< [m] object → Earth centre
  double earth_radius_m = 6378137.0;  ///< [m]
};

struct ViewGeometry {
  Eigen::Vector3d sun_dir_body;  ///< unit, object → Sun, body frame
  Eigen::Vector3d obs_dir_body;  ///< unit, object → observer, body frame
  std::optional<EarthshineGeometry> earth;  ///< used only if RenderSettings::earthshine
};

struct RenderSettings {
  std::vector<std::string> bands{"V"};  ///< band names (known_band_names()), distinct
  int spp = 4;                   ///< samples per pixel of the first pass (≥ 2, for the 1σ estimate)
  double target_rel_noise = 0;   ///< adaptive: stop when σ/I ≤ this in every band; 0 = off
  int max_spp = 1024;            ///< adaptive: sample budget per pixel
  int max_depth = 4;             ///< surface interactions per path (1 = direct light only)
  int resolution = 128;          ///< pixels along the longer side of the framed image
  std::uint64_t seed = 0;
  bool earthshine = false;
  double earth_albedo = 0.3;     ///< Bond albedo of the Lambertian Earth
};

struct BandIntensity {
  double intensity_m2 = 0.0;  ///< [m²] radiant intensity toward the observer / solar irradiance at the object
  double sigma_m2 = 0.0;      ///< [m²] its 1σ Monte Carlo standard error
  std::uint64_t samples = 0;  ///< camera paths
};

struct RenderResult {
  std::vector<BandIntensity> bands;  ///< aligned with RenderSettings::bands
  double render_s = 0.0;             ///< [s] wall time of render()
  int spp = 0;                       ///< samples per pixel taken
  int width = 0, height = 0;         ///< image size [px]
  double frame_area_m2 = 0.0;        ///< [m²] area of the framed image in the object plane
  std::uint64_t rays = 0;            ///< rays traced (camera + shadow + bounce)
};

class RenderEngine {
 public:
  virtual ~RenderEngine() = default;
  /// Renders one epoch. Const and thread-safe: the pipeline calls it concurrently for different
  /// epochs and curves. The result is a pure function of (model, settings, pose, view, key) —
  /// bit-identical for any thread count. `images` may be null.
  virtual RenderResult render(const Pose& pose, const ViewGeometry& view, SampleKey key,
                              FrameImages* images) const = 0;
  virtual const RenderSettings& settings() const = 0;
};

/// Validates settings (InputError naming the field) and builds the part BVHs once.
std::unique_ptr<RenderEngine> make_path_tracer(const Model& model, const MaterialLibrary& materials,
                                               const RenderSettings& settings);

/// Checks a RenderSettings; throws InputError naming the field ("bands", "spp", ...).
void validate_render_settings(const RenderSettings& settings);

/// The pose with every part at its rest placement composed down the parent chain and all
/// joints at `angles` (rad, by joint index; empty = joint defaults). For models built in code
/// and tests; the models module has the articulation laws.
Pose pose_at_joint_angles(const Model& model, const JointAngles& angles = {});

}  // namespace glint::render
