#pragma once
// Unidirectional path tracer (pbrt-style): orthographic camera rays, next-event estimation to
// the Sun as a finite disk (angular radius 0.2666°) combined with BRDF sampling by multiple
// importance sampling (power heuristic), optional Earthshine by next-event estimation only,
// Russian roulette after the second bounce, max_depth surface interactions.
//
// Structure (pbrt-v4's): render() fits the camera and sets up the epoch's lights, then runs
// tile passes (render_pass) over a ReplicateFilm; li() is the radiance of one camera path,
// sample_ld_sun()/sample_ld_earth() the next-event estimates; adaptive mode sizes its final
// pass with neyman_allocation(); the film estimates the totals and exports the images.
//
// | setting          | default | meaning                                                  |
// |------------------|---------|----------------------------------------------------------|
// | spp              | 4       | samples per pixel of the first pass (≥ 2)                |
// | target_rel_noise | 0       | adaptive: stop when σ/I ≤ target in every band (0 = off) |
// | max_spp          | 1024    | adaptive: per-pixel budget                               |
// | max_depth        | 4       | surface interactions per path                            |
// | resolution       | 128     | pixels on the longer image side                          |
// | seed             | 0       | random seed                                              |
// | earthshine       | false   | add light from the sunlit Earth                          |
// | earth_albedo     | 0.3     | Lambertian Earth albedo                                  |
#include <memory>
#include <vector>

#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/integrator/replicate_film.hpp"
#include "renderer/sampling/sampler.hpp"
#include "renderer/scene/scene.hpp"

namespace glint::render {

constexpr double kSunAngularRadiusRad = 0.2666 * 3.14159265358979323846 / 180.0;

namespace path_tracer_detail {  // defined in path_tracer.cpp
struct EpochContext;  // the posed scene and the epoch's lights
struct Interaction;   // a shaded surface point of a path
struct Hit;           // an Embree hit: distance, part, triangle, barycentrics
}  // namespace path_tracer_detail

class PathTracer final : public RenderEngine {
 public:
  PathTracer(const Model& model, const MaterialLibrary& materials, const RenderSettings& settings);
  RenderResult render(const Pose& pose, const ViewGeometry& view, SampleKey key,
                      FrameImages* images) const override;
  const RenderSettings& settings() const override { return settings_; }
  const SceneModel& scene() const { return scene_; }

 private:
  using EpochContext = path_tracer_detail::EpochContext;
  using Interaction = path_tracer_detail::Interaction;
  using Hit = path_tracer_detail::Hit;

  /// Radiance toward the observer along a camera ray, per band, per unit solar irradiance.
  Spectrum li(const EpochContext& ctx, Vec3 org, Vec3 dir, const PixelSampler& ps, std::uint64_t& rays) const;
  /// The shading point of hit `h` on the ray org + t dir; false for a back face (absorbs).
  bool interaction(const EpochContext& ctx, const Hit& h, const Vec3& org, const Vec3& dir, Interaction& it) const;
  /// Next-event estimates (β × f × L cosθ / pdf) from the Sun's disk (MIS with BRDF sampling)
  /// and from the Earth (light sampling only), at sample dimension pair `base`.
  Spectrum sample_ld_sun(const EpochContext& ctx, const Interaction& it, const Spectrum& beta, const Sample2& u,
                         std::uint64_t& rays) const;
  Spectrum sample_ld_earth(const EpochContext& ctx, const Interaction& it, const Spectrum& beta, const Sample2& u,
                           std::uint64_t& rays) const;
  /// One pass over the image in tiles, in parallel: n = film.samples(pix) paths per pixel,
  /// scrambled by (seed, epoch, pixel, pass). Adds the rays traced per tile to tile_rays.
  void render_pass(const EpochContext& ctx, const OrthoCamera& cam, SampleKey sample_key, int pass,
                   ReplicateFilm& film, std::vector<std::uint64_t>& tile_rays) const;

  struct MaterialInstance {
    std::unique_ptr<BxDF> bxdf;
    std::optional<MacroRoughness> roughness;
    bool lobe_sample = true;  // bxdf->uses_lobe_sample(), read once
  };
  RenderSettings settings_;
  SceneModel scene_;
  std::vector<MaterialInstance> materials_;  // by Model::materials index
  // per part, per triangle: the wrinkle field's tangent frame of the flat facet (part frame)
  std::vector<std::vector<ShadingFrame>> facet_frames_;
  int n_bands_;
};

}  // namespace glint::render
