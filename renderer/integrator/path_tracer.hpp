#pragma once
// Unidirectional path tracer (pbrt-style): orthographic camera rays, next-event estimation to
// the Sun as a finite disk (angular radius 0.2666°) combined with BRDF sampling by multiple
// importance sampling (power heuristic), optional Earthshine by next-event estimation only,
// Russian roulette after the second bounce, max_depth surface interactions.
//
// Settings, defaults and ranges: renderer/integrator/render_settings.hpp.
#include <memory>
#include <vector>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/scene/scene.hpp"

namespace glint::render {

constexpr double kSunAngularRadiusRad = 0.2666 * 3.14159265358979323846 / 180.0;

class PathTracer final : public RenderEngine {
 public:
  PathTracer(const Model& model, const MaterialLibrary& materials, const RenderSettings& settings);
  RenderResult render(const Pose& pose, const ViewGeometry& view, std::uint64_t epoch_index,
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
  Model model_;  // frames the camera (OrthoCamera::fit), as every engine does
  SceneModel scene_;
  std::vector<MaterialInstance> materials_;  // by Model::materials index
  // per part, per triangle: the wrinkle field's tangent frame of the flat facet (part frame)
  std::vector<std::vector<ShadingFrame>> facet_frames_;
  int n_bands_;
};

}  // namespace glint::render
