#pragma once
// Unidirectional path tracer (pbrt-style): paths start on the object's projected area seen by
// the observer (projected_area.hpp, each part a stratum; on each triangle's exactly cut seen
// pieces, visible_regions.hpp), next-event estimation to
// the Sun as a finite disk (angular radius 0.2666°) combined with BRDF sampling by multiple
// importance sampling (power heuristic), optional Earthshine by next-event estimation only,
// Russian roulette from the fifth vertex on, max_depth surface interactions.
//
// Structure (pbrt-v4's): render() fits the camera, sets up the epoch's lights and runs area
// passes (render_area_pass, parallel chunks reduced in a fixed order); li()/li_from_hit() is
// the radiance of one path, interaction() its shading point, sample_ld_sun()/sample_ld_earth()
// the next-event estimates; adaptive mode sizes its final pass by Neyman allocation over the
// parts; export_area_images() splats the samples into the frame images.
// Files: path_tracer.cpp (set-up, paths, next-event estimation, render()), area_pass.cpp (the
// passes and the images), facet_importance.cpp (first-pass guesses, control variate),
// mirror_footprint_sources.cpp (the first vertex's mirror footprints, mirror_footprints.hpp),
// wrinkled_shading.cpp (statistical wrinkles); shared internals in path_tracer_detail.hpp.
//
// Settings, defaults and ranges: renderer/integrator/render_settings.hpp.
#include <memory>
#include <vector>

#include "dynamics/core/constants.hpp"
#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/direct_control_variate.hpp"
#include "renderer/integrator/glint_faces.hpp"
#include "renderer/integrator/mirror_footprints.hpp"
#include "renderer/integrator/projected_area.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/sampling/sampler.hpp"
#include "renderer/scene/scene.hpp"

namespace glint::render {

constexpr double kSunAngularRadiusRad = 0.2666 * kPi / 180.0;

namespace path_tracer_detail {  // defined in path_tracer_detail.hpp
struct EpochContext;  // the posed scene and the epoch's lights
struct Interaction;   // a shaded surface point of a path
struct Hit;           // an Embree hit: distance, part, triangle, barycentrics
struct AreaPass;      // one pass of projected-area sampling: allocation and sums
struct FirstVertexAim;  // what a first vertex drawn on a mirror footprint aims at
}  // namespace path_tracer_detail

/// How the wrinkle field (macro_roughness.hpp) is rendered. `statistical` (the default): as
/// the field's distribution of normals over a large area (wrinkle_slopes.hpp), the Sun's
/// direct light averaged over kWrinkleNormals normals per shading point — the wrinkles are
/// sub-resolution for any observer of the disk-integrated intensity, and the pattern itself
/// is an arbitrary realisation. `explicit_field`: the deterministic pattern at each point
/// (images show it; the mean differs from the statistical one only by the pattern's
/// finite-area fluctuation, tests/renderer/test_variance_wrinkles.cpp).
enum class WrinkleMode { statistical, explicit_field };

class PathTracer final : public RenderEngine {
 public:
  PathTracer(const Model& model, const MaterialLibrary& materials, const RenderSettings& settings,
             WrinkleMode wrinkles = WrinkleMode::statistical);
  RenderResult render(const Pose& pose, const ViewGeometry& view, SampleKey key,
                      FrameImages* images) const override;
  const RenderSettings& settings() const override { return settings_; }
  const SceneModel& scene() const { return scene_; }

 private:
  using EpochContext = path_tracer_detail::EpochContext;
  using Interaction = path_tracer_detail::Interaction;
  using Hit = path_tracer_detail::Hit;
  using AreaPass = path_tracer_detail::AreaPass;
  using FirstVertexAim = path_tracer_detail::FirstVertexAim;

  /// Radiance toward the observer along a camera ray, per band, per unit solar irradiance.
  Spectrum li(const EpochContext& ctx, Vec3 org, Vec3 dir, const PixelSampler& ps, std::uint64_t& rays) const;
  /// The same from the ray's first hit `h`; `first_aim`: what the footprint its point was
  /// drawn on (if any) shows, which the continuation there aims at more.
  Spectrum li_from_hit(const EpochContext& ctx, Vec3 org, Vec3 dir, const Hit& first, const PixelSampler& ps,
                       std::uint64_t& rays, const FirstVertexAim* first_aim = nullptr) const;
  /// The shading point of hit `h` on the ray org + t dir; false for a back face (absorbs).
  /// ps.get2d(wrinkle_pair) places this point's statistical wrinkle normals (drawn only if needed).
  bool interaction(const EpochContext& ctx, const Hit& h, const Vec3& org, const Vec3& dir, const PixelSampler& ps,
                   std::uint32_t wrinkle_pair, Interaction& it) const;
  /// Next-event estimates (β × f × L cosθ / pdf) from the Sun's disk (MIS with BRDF sampling)
  /// and from the Earth (light sampling only), at sample dimension pair `base`.
  Spectrum sample_ld_sun(const EpochContext& ctx, const Interaction& it, const Spectrum& beta, const Sample2& u,
                         std::uint64_t& rays) const;
  Spectrum sample_ld_earth(const EpochContext& ctx, const Interaction& it, const Spectrum& beta, const Sample2& u,
                           std::uint64_t& rays) const;
  /// The path-weight factor of a continuation along wi from a point with statistical
  /// wrinkles (f̄ cos / pdf under one-sample MIS; see wrinkled_shading.cpp).
  Spectrum wrinkled_continuation_weight(const EpochContext& ctx, const Interaction& it, const Vec3& wi_l, const Vec3& wi,
                                        bool brdf_sampled) const;
  /// One pass of projected-area sampling (projected_area.hpp): pass.n[part] samples per
  /// replicate stream of each part, scrambled by (seed, epoch, part, replicate, pass), in
  /// parallel chunks reduced in a fixed order.
  /// Each sample carries L − c(x) of the control variate `cv` (its parts that have one).
  /// A part with mirror footprints (mirror_footprints.hpp) draws their share of its points on
  /// them, every point weighed by the mixture's density.
  void render_area_pass(const EpochContext& ctx, const OrthoCamera& cam, const ProjectedArea& area,
                        const DirectControlVariate& cv, const MirrorFootprints& footprints, SampleKey sample_key,
                        int pass, AreaPass& out) const;

  void collect_mirror_planes();
  void collect_glint_faces();
  /// Per part, the triangles' guessed unshadowed direct radiance as the area sampler's
  /// importance, and its smooth BRDF term's share as the control variate.
  void set_facet_importance(const EpochContext& ctx, const OrthoCamera& cam, const Vec3& obs_dir, const Vec3& sun_dir,
                            ProjectedArea& area, DirectControlVariate& cv) const;
  struct MirrorPlane;
  struct MaterialInstance;
  /// The footprints of the lit mirrors' beams (`lit`, this epoch's images) on the seen
  /// triangles that face them, each with a guess of the light it shows the observer.
  void set_mirror_footprints(const EpochContext& ctx, const Vec3& obs_dir, const std::vector<const MirrorPlane*>& lit,
                             const ProjectedArea& area, MirrorFootprints& out) const;
  /// max over bands of f · cos θ_i toward wo of light from wi on a flat facet of `mat` with
  /// normal n_part (part frame, rotated by rot), averaged over 5 wrinkle normals where
  /// wrinkled: a guess. The smooth term's f_smooth · cos θ_i in `smooth` if not null.
  double facet_brdf_cos(const MaterialInstance& mat, const Eigen::Matrix3d& rot, const Vec3& n_part, const Vec3& wo,
                        const Vec3& wi, Spectrum* smooth) const;

  /// Radiance, variance and sample-count images splatted from an area pass's samples.
  void export_area_images(const AreaPass& pass, const ProjectedArea& area, const OrthoCamera& cam,
                          FrameImages& out) const;

  struct MaterialInstance {
    std::unique_ptr<BxDF> bxdf;
    std::optional<MacroRoughness> roughness;
    bool lobe_sample = true;  // bxdf->uses_lobe_sample(), read once
    double lobe_exponent = 0;  // √(nu·nv) of a glossy lobe, 0 if none: where wrinkle normals are drawn
    bool isotropic = true;     // f does not depend on the tangent: any frame about the normal will do
    bool mirror = false;       // near-mirror: lobe ≥ kMirrorLobe and not wrinkled (cover glass, tape)
    double specular_albedo = 0;  // max R_s over bands (Ashikhmin–Shirley), 0 otherwise
    bool diffuse = false;        // no glossy term, not wrinkled (graphite, paint): lit, a secondary source
    double albedo = 0;           // max over bands of ρ (Lambert) or R_d + R_s
    double reflected_sigma = 0;  // the spread of its reflected direction per axis [rad] (lobe and wrinkles)
  };
  RenderSettings settings_;
  Model model_;  // frames the camera (OrthoCamera::fit), as every engine does
  SceneModel scene_;
  std::vector<MaterialInstance> materials_;  // by Model::materials index
  WrinkleMode wrinkle_mode_;
  // per part, per triangle: the wrinkle field's tangent frame of the flat facet (part frame)
  std::vector<std::vector<ShadingFrame>> facet_frames_;
  std::vector<PartTriangles> triangles_;  // per part, for sampling the projected area
  // The flat near-mirror faces (cover glass, aluminium tape): where the Sun's mirror image is,
  // so paths can be sent toward it (EpochContext::mirrors).
  struct MirrorPlane {
    int part;
    Eigen::Vector3d normal_part;  // unit, part frame
    double cone_half_angle_rad;   // the Sun's disk widened by the face's lobe
    double area_m2;
    Eigen::Vector3d centre_part;  // bounding sphere of the group's triangles, part frame [m]
    double radius_m;
    double lobe_exponent;         // the group's widest lobe (its materials' smallest N)
    double reflectance;           // the group's largest specular albedo
    std::vector<Eigen::Vector3d> outline_part;  // convex hull of its vertices, part frame
  };
  std::vector<MirrorPlane> mirror_planes_;
  std::vector<GlintFaceGroup> glint_groups_;  // flat glossy faces: secondary sources seen in mirrors
  // flat diffuse faces (graphite): sunlit, seen in mirrors too (specular_albedo holds their albedo)
  std::vector<GlintFaceGroup> diffuse_groups_;
  int n_bands_;
};

}  // namespace glint::render
