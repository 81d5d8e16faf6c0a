#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "renderer/integrator/mirror_footprints.hpp"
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

void PathTracer::set_mirror_footprints(const EpochContext& ctx, const Vec3& obs_dir,
                                       const std::vector<const MirrorPlane*>& lit, const ProjectedArea& area,
                                       MirrorFootprints& out) const {
  // Two kinds. (a) A lit mirror's beam on a seen non-mirror triangle: toward the Sun's image
  // (the cone's axis), as wide as two σ of the mirror lobe's reflected direction (2/√N per
  // axis) plus the Sun's radius; guess R_mirror · f cos θ of the triangle toward the observer.
  // (b) A lit glossy face seen in a seen mirror triangle: along the observer's direction
  // mirrored about the triangle, as wide as two σ of its lobe; guess R_mirror · f cos θ_sun of
  // the face toward the mirror (on GOES, the cover glass showing the bus's glint held up to
  // 99.9% of the survey's worst epochs' second moment once (a) was in).
  const PosedScene& posed = *ctx.posed;
  // A source: its outline and bounding sphere (body frame), and the part and plane it is on.
  struct Source {
    std::vector<Vec3> outline;
    Vec3 centre, n;
    double radius;
    int part;
  };
  auto source = [&](int part, const std::vector<Eigen::Vector3d>& outline_part, const Vec3& n) {
    Source s{{}, Vec3::Zero(), n, 0.0, part};
    for (const auto& q : outline_part) s.outline.push_back(posed.body_from_part(part) * q), s.centre += s.outline.back();
    s.centre /= static_cast<double>(std::max<size_t>(1, s.outline.size()));
    for (const Vec3& q : s.outline) s.radius = std::max(s.radius, (q - s.centre).norm());
    return s;
  };
  struct Beam { Source src; Vec3 w; double spread, reflectance; };
  std::vector<Beam> beams;
  for (size_t k = 0; k < lit.size(); ++k)
    beams.push_back({source(lit[k]->part, lit[k]->outline_part, ctx.mirrors[k].normal), ctx.mirrors[k].cone.frame.z,
                     kSunAngularRadiusRad + 4.0 / std::sqrt(lit[k]->lobe_exponent), lit[k]->reflectance});
  struct Face { Source src; Vec3 n_part; const MaterialInstance* mat; };
  std::vector<Face> faces;  // the lit glossy faces the continuation aims at (EpochGlintFaces, ≤ 4)
  for (const GlintFaceGroup& g : glint_groups_) {
    if (!((posed.rotation(g.part) * g.normal_part).dot(ctx.sun.frame.z) > 0.0)) continue;
    if (g.material < 0 || g.outline.size() < 3) continue;
    faces.push_back({source(g.part, g.outline, posed.rotation(g.part) * g.normal_part), g.normal_part,
                     &materials_[static_cast<size_t>(g.material)]});
  }
  if (beams.empty() && faces.empty()) return;
  const double tol = ctx.eps;
  for (int p = 0; p < area.parts(); ++p) {
    if (!(area.area_m2(p) > 0.0)) continue;
    const PartBVH& part = scene_.parts()[static_cast<size_t>(p)];
    const PartTriangles& pt = triangles_[static_cast<size_t>(p)];
    const Eigen::Matrix3d& rot = posed.rotation(p);
    const Eigen::Isometry3d& to_body = posed.body_from_part(p);
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      if (!(area.triangle_area_m2(p, i) > 0.0)) continue;  // faces away or hidden
      const MaterialInstance& mat = materials_[part.triangles[pt.prim[i]].material];
      const Vec3 n = rot * pt.normal[i].cast<double>();
      const PlaneTriangle t =
          PlaneTriangle::from(to_body * pt.p0[i].cast<double>(), rot * pt.e1[i].cast<double>(), rot * pt.e2[i].cast<double>());
      const Vec3 t_centre = t.p0 + (t.e1 + t.e2) / 3.0;
      const double t_radius = std::max({(t.p0 - t_centre).norm(), (t.p0 + t.e1 - t_centre).norm(), (t.p0 + t.e2 - t_centre).norm()});
      // The footprint of `s` along w, if the source can reach the triangle at all (its sphere,
      // widened by the spread over its distance and projected along w, meets the triangle's),
      // with its guessed radiance, asked for only then.
      auto add = [&](const Source& s, const Vec3& w, double spread, auto&& radiance, bool aim) {
        if (s.part == p && s.n.dot(n) > 0.99999) return;  // (its own plane)
        const double wn = w.dot(n), h = (s.centre - t.p0).dot(n);
        if (!(wn > 0.0) || !(h + s.radius > tol)) return;
        const Vec3 c = s.centre - (h / wn) * w;  // the centre's projection along w
        const double reach = (s.radius + (s.centre - c).norm() * std::tan(spread)) / wn;
        if ((c - t_centre).norm() > 1.1 * reach + t_radius) return;
        const ConvexPolygon f = beam_footprint(t, s.outline, w, spread, tol);
        if (f.n < 3) return;
        const double l = radiance();
        if (!(l > 0.0)) return;
        const double a_perp = 2.0 * f.area() * area.facing_area_m2(p, i);
        out.add(p, static_cast<unsigned>(i), f, a_perp, a_perp * l, aim);
      };
      if (!mat.mirror) {  // (a mirror shows the Sun's image itself: the cones find it)
        for (const Beam& b : beams)
          add(b.src, b.w, b.spread, [&] { return b.reflectance * facet_brdf_cos(mat, rot, pt.normal[i].cast<double>(), obs_dir, b.w, nullptr); },
              true);
      } else {
        const Vec3 w = 2.0 * n.dot(obs_dir) * n - obs_dir;  // what the mirror shows the observer
        for (const Face& f : faces)
          add(f.src, w, 6.0 / std::sqrt(mat.lobe_exponent),
              [&] { return mat.specular_albedo * facet_brdf_cos(*f.mat, posed.rotation(f.src.part), f.n_part, -w, ctx.sun.frame.z, nullptr); },
              false);
      }
    }
  }
  std::vector<double> part_guess(static_cast<size_t>(area.parts()));
  for (int p = 0; p < area.parts(); ++p) part_guess[static_cast<size_t>(p)] = area.guessed_intensity(p);
  out.finish(part_guess);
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
