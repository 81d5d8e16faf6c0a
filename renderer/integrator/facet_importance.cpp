#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "renderer/integrator/path_tracer_detail.hpp"
#include "renderer/integrator/reflected_light_guess.hpp"
#include "renderer/integrator/visible_regions.hpp"

namespace glint::render {

using namespace path_tracer_detail;

// The reflected-light guess costs one term per (facing glossy triangle, sunlit diffuse
// triangle) pair; beyond this many pairs per epoch (the rocket stage has up to ~8 × 10⁵) it is
// left out, so a huge mesh does not spend more on the guess than on its render.
constexpr size_t kMaxReflectedGuessPairs = size_t{1} << 20;

double PathTracer::facet_brdf_cos(const MaterialInstance& mat, const Eigen::Matrix3d& rot, const Vec3& n_part,
                                  const Vec3& wo_dir, const Vec3& wi_dir, Spectrum* smooth) const {
  const Vec3 n = rot * n_part;
  if (n.dot(wo_dir) <= 0.0) return 0.0;
  const ShadingFrame fr = ShadingFrame::from_normal_tangent(n, rot.col(0));
  const Vec3 wi = fr.to_local(wi_dir), wo = fr.to_local(wo_dir);
  Spectrum f;
  if (smooth && wi.z() > 0.0) *smooth = mat.bxdf->f_smooth(wo, wi) * static_cast<float>(wi.z());
  if (mat.roughness && mat.roughness->rms_slope > 0.0 && wrinkle_mode_ == WrinkleMode::statistical) {
    Interaction it;
    const ShadingFrame fp = ShadingFrame::from_normal_tangent(n_part, Vec3::UnitX());
    it.wo = wo_dir;
    it.bxdf = mat.bxdf.get();
    it.wrinkles = &*mat.roughness;
    it.lobe_exponent = mat.lobe_exponent;
    it.isotropic = mat.isotropic;
    it.wrinkle_axes = {rot * fp.x, rot * fp.y, n};
    it.wrinkle_shift = {0.1, 0.5};
    it.tangent = rot.col(0);
    f = wrinkle_averaged_brdf_cos(it, wi_dir, wi_dir, 5, 3);  // a guess: 5 normals do
  } else if (wi.z() > 0.0) {
    f = mat.bxdf->f(wo, wi) * static_cast<float>(wi.z());
  }
  double g = 0.0;
  for (int b = 0; b < n_bands_; ++b) g = std::max(g, static_cast<double>(f[b]));
  return g;
}

void PathTracer::set_facet_importance(const EpochContext& ctx, const OrthoCamera& cam, const Vec3& obs_dir,
                                      const Vec3& sun_dir, ProjectedArea& area, DirectControlVariate& cv) const {
  // L̂ of a triangle: its unshadowed direct light toward the observer, f · cos θ_i at the Sun's
  // centre for its flat normal, or the mean over its three vertex normals; wrinkled: averaged
  // over the slope law (a fixed lattice); plus, lit or not, the glints' guessed light on it
  // (glint_faces.hpp) and, on a glossy facet, what it shows of the sunlit diffuse faces
  // (reflected_light_guess.hpp). Only a guess (sampling stays unbiased for any L̂),
  // but the closer to the truth, the more evenly the samples carry the intensity. The control
  // variate takes the smooth term's share of the same light (f_smooth · cos θ_i, at the
  // unperturbed normal), per vertex, so it follows the shading across a curved surface, on
  // the triangles whose centre the observer sees and the Sun's centre lights (two probe rays,
  // deterministic, so the choice keeps the estimate unbiased): on a hidden or shadowed facet
  // L is 0 and c would add the noise it removes elsewhere.
  const PosedScene& posed = *ctx.posed;
  const double sin_sun = std::sin(kSunAngularRadiusRad);
  auto centroid = [&](int p, const PartTriangles& pt, size_t i) -> Vec3 {
    return posed.body_from_part(p) * (pt.p0[i] + (pt.e1[i] + pt.e2[i]) / 3.0f).cast<double>();
  };
  auto seen_and_lit = [&](int p, const PartTriangles& pt, size_t i, const Vec3& ng) {
    const Vec3 x = centroid(p, pt, i);
    double t;
    return seen_first(ctx.scene, cam, x, t) && !occluded(ctx.scene, x + ng * ctx.eps, sun_dir);
  };
  struct Guess {
    double importance = 0.0;
    Spectrum smooth;
  };
  // The diffuse faces lit by the Sun or by the glints of lit glossy faces (their forecast,
  // glint_faces.hpp), for the guess of what the glossy facets show of them
  // (reflected_light_guess.hpp). (The glint-lit ones: GOES's array back, turned from the Sun,
  // lit by the bus's MLI glint and seen in the same MLI, was most of the variance of the
  // survey's worst epochs once the sail base's were fixed.)
  std::vector<LitDiffuseFace> lit_diffuse;
  for (int p = 0; p < area.parts(); ++p) {
    const PartBVH& part = scene_.parts()[static_cast<size_t>(p)];
    const PartTriangles& pt = triangles_[static_cast<size_t>(p)];
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      const MaterialInstance& m = materials_[part.triangles[pt.prim[i]].material];
      if (!m.diffuse) continue;
      const Vec3 n = posed.rotation(p) * pt.normal[i].cast<double>();
      const double e = std::max(0.0, n.dot(sun_dir)) + (ctx.glints.size() > 0 ? ctx.glints.irradiance_guess(centroid(p, pt, i), n) : 0.0);
      if (e > 0.0) {
        const Eigen::Isometry3d& to_body = posed.body_from_part(p);
        lit_diffuse.push_back(lit_diffuse_triangle(to_body * pt.p0[i].cast<double>(), to_body.linear() * pt.e1[i].cast<double>(),
                                                   to_body.linear() * pt.e2[i].cast<double>(), n, pt.area_m2[i],
                                                   m.albedo * kInvPi * e));
      }
    }
  }
  if (!lit_diffuse.empty()) {
    size_t glossy_facing = 0;
    for (int p = 0; p < area.parts(); ++p) {
      const PartBVH& part = scene_.parts()[static_cast<size_t>(p)];
      const PartTriangles& pt = triangles_[static_cast<size_t>(p)];
      for (size_t i = 0; i < pt.prim.size(); ++i)
        if (materials_[part.triangles[pt.prim[i]].material].specular_albedo > 0.0 &&
            (posed.rotation(p) * pt.normal[i].cast<double>()).dot(obs_dir) > 0.0)
          ++glossy_facing;
    }
    if (glossy_facing * lit_diffuse.size() > kMaxReflectedGuessPairs) lit_diffuse.clear();
  }
  const auto np = static_cast<size_t>(area.parts());
  std::vector<std::vector<double>> l_hat(np);
  std::vector<std::vector<DirectControlVariate::VertexValues>> cv_values(np);
  std::vector<std::pair<int, size_t>> probes;  // (part, triangle): has a control variate to check
  std::vector<std::pair<int, Guess>> vertex_cache;  // [vertex]: (material, its guess at its normal)
  for (int p = 0; p < area.parts(); ++p) {
    if (!(area.area_m2(p) > 0.0)) continue;
    const PartBVH& part = scene_.parts()[static_cast<size_t>(p)];
    const PartTriangles& pt = triangles_[static_cast<size_t>(p)];
    const Eigen::Matrix3d& rot = posed.rotation(p);
    l_hat[static_cast<size_t>(p)].assign(pt.prim.size(), 0.0);
    cv_values[static_cast<size_t>(p)].assign(pt.prim.size(), {});
    vertex_cache.assign(part.normals.size(), {-1, {}});
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      const unsigned prim = pt.prim[i];
      const TriangleInfo& tri = part.triangles[prim];
      const Vec3 ng = rot * tri.normal_part.cast<double>();
      if (ng.dot(obs_dir) <= 0.0) continue;
      const MaterialInstance& mat = materials_[tri.material];
      const Vec3 x = centroid(p, pt, i);
      // the light that is not direct, lit by the Sun or not: the glints' on it (its smooth term
      // at normal incidence, times their guessed irradiance), and on a glossy facet what it
      // shows of the sunlit diffuse faces
      double indirect = 0.0;
      if (ctx.glints.size() > 0) {
        const Spectrum f = mat.bxdf->f_smooth(ShadingFrame::from_normal(ng).to_local(obs_dir), Vec3(0, 0, 1));
        if (!f.is_black()) {  // (an all-specular MLI facet has none: skip the faces)
          const double e = ctx.glints.irradiance_guess(x, ng);
          for (int b = 0; b < n_bands_; ++b) indirect = std::max(indirect, static_cast<double>(f[b]) * e);
        }
      }
      if (mat.specular_albedo > 0.0 && !lit_diffuse.empty())
        indirect += reflected_light_guess(lit_diffuse, x, ng, obs_dir, mat.specular_albedo, mat.reflected_sigma);
      if (ng.dot(sun_dir) <= -sin_sun) {
        l_hat[static_cast<size_t>(p)][i] = indirect;
        continue;
      }
      auto value = [&](const Vec3& n_part) {
        Guess g;
        g.importance = facet_brdf_cos(mat, rot, n_part, obs_dir, sun_dir, &g.smooth);
        return g;
      };
      auto& cv_i = cv_values[static_cast<size_t>(p)][i];
      double& l_hat_i = l_hat[static_cast<size_t>(p)][i];
      if (part.normals.empty()) {
        const Guess g = value(tri.normal_part.cast<double>());
        l_hat_i = g.importance;
        cv_i = {g.smooth, g.smooth, g.smooth};
      } else {  // per vertex, once per material (a vertex is shared by ~6 triangles)
        const auto& ix = part.indices[prim];
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t v = ix[static_cast<size_t>(k)];
          const Vec3 nv = part.normals[v].cast<double>().normalized();
          Guess g;
          if ((rot * nv).dot(obs_dir) <= 0.0) {
            g = value(tri.normal_part.cast<double>());
          } else {
            auto& c = vertex_cache[v];
            if (c.first != tri.material) c = {tri.material, value(nv)};
            g = c.second;
          }
          l_hat_i += g.importance / 3.0;
          cv_i[static_cast<size_t>(k)] = g.smooth;
        }
      }
      l_hat_i += indirect;
      bool smooth = false;
      for (const Spectrum& s : cv_i)
        for (int b = 0; b < n_bands_; ++b) smooth = smooth || s[b] > 0.0f;
      if (smooth && !area.regions().cut()) probes.push_back({p, i});
    }
  }
  // every part's probes in one parallel loop (a loop per part cost more than its rays); with
  // the cut regions the control variate knows its lit pieces and there are none
  tbb::parallel_for(tbb::blocked_range<size_t>(0, probes.size(), 32), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t k = r.begin(); k != r.end(); ++k) {
      const auto [p, i] = probes[k];
      const PartTriangles& pt = triangles_[static_cast<size_t>(p)];
      if (!seen_and_lit(p, pt, i, posed.rotation(p) * pt.normal[i].cast<double>())) cv_values[static_cast<size_t>(p)][i] = {};
    }
  });
  for (int p = 0; p < area.parts(); ++p) {
    if (!(area.area_m2(p) > 0.0)) continue;
    area.set_importance(p, l_hat[static_cast<size_t>(p)], kImportanceFloor);
    bool any_smooth = false;
    for (const auto& v : cv_values[static_cast<size_t>(p)])
      for (int b = 0; b < n_bands_; ++b) any_smooth = any_smooth || v[0][b] > 0.0f || v[1][b] > 0.0f || v[2][b] > 0.0f;
    if (any_smooth) cv.set(p, std::move(cv_values[static_cast<size_t>(p)]), area);
  }
}

}  // namespace glint::render
