#pragma once
// Unidirectional path tracer (pbrt-style): orthographic camera rays, next-event estimation to
// the Sun as a finite disk (angular radius 0.2666°) combined with BRDF sampling by multiple
// importance sampling (power heuristic), optional Earthshine by next-event estimation only,
// Russian roulette after the second bounce, max_depth surface interactions.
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

#include "renderer/integrator/render_engine.hpp"
#include "renderer/scene/scene.hpp"

namespace glint::render {

constexpr double kSunAngularRadiusRad = 0.2666 * 3.14159265358979323846 / 180.0;

class PathTracer final : public RenderEngine {
 public:
  PathTracer(const Model& model, const MaterialLibrary& materials, const RenderSettings& settings);
  RenderResult render(const Pose& pose, const ViewGeometry& view, SampleKey key,
                      FrameImages* images) const override;
  const RenderSettings& settings() const override { return settings_; }
  const SceneModel& scene() const { return scene_; }

 private:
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
