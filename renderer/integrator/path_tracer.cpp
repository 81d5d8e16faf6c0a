#include "renderer/integrator/path_tracer.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "dynamics/core/error.hpp"
#include "renderer/integrator/path_trace.hpp"
#include "renderer/integrator/path_tracer_detail.hpp"
#include "renderer/integrator/visible_regions.hpp"
#include "renderer/material/wrinkle_slopes.hpp"

namespace glint::render {

using namespace path_tracer_detail;

PathTracer::PathTracer(const Model& model, const MaterialLibrary& library, const RenderSettings& settings,
                       WrinkleMode wrinkles)
    : settings_(settings), model_(model), scene_(model), wrinkle_mode_(wrinkles),
      n_bands_(static_cast<int>(settings.bands.size())) {
  validate_render_settings(settings_);
  std::vector<int> bands;
  for (const auto& b : settings_.bands) bands.push_back(band_index(b));
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const Material& m = library.get(model.materials[i], "model '" + model.name + "' material " + std::to_string(i));
    auto bxdf = m.make_bxdf(bands);
    const bool lobe_sample = bxdf->uses_lobe_sample();
    const double lobe = m.kind == Material::Kind::ashikhmin_shirley ? std::sqrt(m.nu * m.nv) : 0.0;
    const bool isotropic = m.kind != Material::Kind::ashikhmin_shirley || m.nu == m.nv;
    const bool wrinkled = m.roughness && m.roughness->rms_slope > 0.0;
    double rs = 0.0, albedo = 0.0;
    for (int b : bands) {
      if (m.kind == Material::Kind::ashikhmin_shirley) {
        rs = std::max(rs, static_cast<double>(m.rs[b]));
        albedo = std::max(albedo, static_cast<double>(m.rs[b] + m.rd[b]));
      } else {
        albedo = std::max(albedo, static_cast<double>(m.albedo[b]));
      }
    }
    const bool mirror = lobe >= kMirrorLobe && !wrinkled;
    // the reflected direction's spread per axis: 2 √(1/N + σ_s²) (lobe and wrinkle slopes)
    const double rms = wrinkled ? m.roughness->rms_slope : 0.0;
    const double spread = lobe > 0.0 ? 2.0 * std::sqrt(1.0 / lobe + rms * rms) : 0.0;
    materials_.push_back({std::move(bxdf), m.roughness, lobe_sample, lobe, isotropic, mirror, rs,
                          !wrinkled && !mirror && rs == 0.0, albedo, spread});
  }
  triangles_ = part_triangles(model);
  collect_mirror_planes();
  collect_glint_faces();
  for (const auto& part : scene_.parts()) {
    facet_frames_.emplace_back();
    for (const auto& tri : part.triangles)
      facet_frames_.back().push_back(ShadingFrame::from_normal_tangent(tri.normal_part.cast<double>(), Vec3::UnitX()));
  }
}

void PathTracer::collect_mirror_planes() {
  // Flat faces of near-mirror materials (lobe exponent ≥ 500, not wrinkled: cover glass,
  // aluminium tape), grouped by normal per part; the largest (by area) are kept. Sun → such a
  // face → another surface → observer is the interreflection that BRDF sampling at the other
  // surface finds only by chance. (Glossy wrinkled MLI and Kapton panels were tried too: their
  // cones are ~30° wide and the harness showed no gain.)
  struct Group { int part; Eigen::Vector3d n; double half_angle, area, lobe, reflectance; Eigen::AlignedBox3d box; std::vector<Eigen::Vector3d> v; };
  std::vector<Group> groups;
  for (size_t p = 0; p < triangles_.size(); ++p) {
    const PartTriangles& pt = triangles_[p];
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      const MaterialInstance& m = materials_[scene_.parts()[p].triangles[pt.prim[i]].material];
      if (!m.mirror) continue;
      // A lobe (n·h)^N ≈ exp(−N θ_h²/2) spreads the half vector by σ_h = 1/√N and the
      // reflected direction by 2σ_h: the cone holds 3σ of it, 6/√N. (It was 3/√N, 1.5σ: a
      // third of the lobe's light was left to chance, and Sun → cover glass → bus → observer
      // paths outside the cone made bench_variance `random 3` 6.5% off at 16 spp, now 1.6%.)
      const double half_angle = kSunAngularRadiusRad + 6.0 / std::sqrt(m.lobe_exponent);
      const Eigen::Vector3d n = pt.normal[i].cast<double>().normalized();
      auto g = std::find_if(groups.begin(), groups.end(),
                            [&](const Group& x) { return x.part == static_cast<int>(p) && x.n.dot(n) > 0.99999; });
      if (g == groups.end()) {
        groups.push_back({static_cast<int>(p), n, half_angle, 0.0, m.lobe_exponent, 0.0, {}, {}});
        g = groups.end() - 1;
      }
      g->half_angle = std::max(g->half_angle, half_angle), g->area += pt.area_m2[i];
      g->lobe = std::min(g->lobe, m.lobe_exponent);
      g->reflectance = std::max(g->reflectance, m.specular_albedo);
      const Eigen::Vector3d p0 = pt.p0[i].cast<double>();
      const Eigen::Vector3d p1 = p0 + pt.e1[i].cast<double>(), p2 = p0 + pt.e2[i].cast<double>();
      for (const Eigen::Vector3d& q : {p0, p1, p2})
        g->box.extend(q), g->v.push_back(q);
    }
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) { return a.area > b.area; });
  for (size_t i = 0; i < groups.size() && i < 16; ++i) {
    const Eigen::Vector3d c = groups[i].box.center();
    double r = 0.0;
    for (const Eigen::Vector3d& q : groups[i].v) r = std::max(r, (q - c).norm());
    // (a hair wider, so a direction at the face's rim is never left outside by rounding)
    mirror_planes_.push_back({groups[i].part, groups[i].n, groups[i].half_angle, groups[i].area, c, r * (1.0 + 1e-6) + 1e-6,
                              groups[i].lobe, groups[i].reflectance, planar_outline(groups[i].v, groups[i].n)});
  }
}

void PathTracer::collect_glint_faces() {
  // Glossy, non-mirror Ashikhmin–Shirley faces (MLI, Kapton, bare aluminium): their glints
  // light the rest of the object (glint_faces.hpp).
  std::vector<bool> glossy;
  std::vector<double> specular, sigma;
  for (const MaterialInstance& m : materials_) {
    glossy.push_back(!m.mirror && m.lobe_exponent > 0.0 && m.specular_albedo > 0.0);
    specular.push_back(m.specular_albedo);
    sigma.push_back(m.reflected_sigma);
  }
  std::vector<std::vector<int>> material_of(triangles_.size());
  for (size_t p = 0; p < triangles_.size(); ++p)
    for (unsigned prim : triangles_[p].prim)
      material_of[p].push_back(static_cast<int>(scene_.parts()[p].triangles[prim].material));
  glint_groups_ = glint_face_groups(triangles_, material_of, glossy, specular, sigma);
  // Sunlit diffuse faces are what a mirror shows as often (GOES's sail base showing the sunlit
  // graphite boom): the mirror footprints' sources, beside the glossy ones (none without a
  // mirror to show them).
  if (mirror_planes_.empty()) return;
  std::vector<bool> diffuse;
  std::vector<double> albedo;
  for (const MaterialInstance& m : materials_) diffuse.push_back(m.diffuse && m.albedo > 0.0), albedo.push_back(m.albedo);
  diffuse_groups_ = glint_face_groups(triangles_, material_of, diffuse, albedo, std::vector<double>(materials_.size(), 0.0));
}

bool PathTracer::interaction(const EpochContext& ctx, const Hit& h, const Vec3& org, const Vec3& dir,
                             const PixelSampler& ps, std::uint32_t wrinkle_pair, Interaction& it) const {
  const PartBVH& part = scene_.parts()[h.part];
  const TriangleInfo& tri = part.triangles[h.prim];
  const Eigen::Matrix3d& rot = ctx.posed->rotation(static_cast<int>(h.part));
  const Vec3 ng = rot * tri.normal_part.cast<double>();
  const Vec3 wo = -dir;
  if (ng.dot(wo) <= 0.0) return false;  // back face: one-sided surfaces absorb from behind
  const Vec3 p = org + h.t * dir;
  const MaterialInstance& mat = materials_[tri.material];
  // Shading normal: interpolated vertex normals if the mesh has them, then wrinkles.
  Vec3 n_part = tri.normal_part.cast<double>();
  bool flat = true;
  if (!part.normals.empty()) {
    const auto& ix = part.indices[h.prim];
    const Eigen::Vector3f ni =
        (1.0f - h.u - h.v) * part.normals[ix[0]] + h.u * part.normals[ix[1]] + h.v * part.normals[ix[2]];
    const Vec3 cand = ni.cast<double>().normalized();
    if ((rot * cand).dot(wo) > 0.0) n_part = cand, flat = false;
  }
  Vec3 n_shade = rot * n_part;
  it.wo = wo;
  it.wrinkles = nullptr;
  if (mat.roughness && mat.roughness->rms_slope > 0.0) {
    const ShadingFrame fp = flat ? facet_frames_[h.part][h.prim]
                                 : ShadingFrame::from_normal_tangent(n_part, Vec3::UnitX());
    if (wrinkle_mode_ == WrinkleMode::statistical) {
      it.wrinkles = &*mat.roughness;
      it.lobe_exponent = mat.lobe_exponent;
      it.isotropic = mat.isotropic;
      it.wrinkle_axes = {rot * fp.x, rot * fp.y, n_shade};
      it.wrinkle_shift = ps.get2d(wrinkle_pair);
      it.tangent = rot.col(0);
      // the path continues from one normal of the field's law
      const double s = mat.roughness->rms_slope;
      n_shade = it.wrinkle_normal(s * wrinkle_slope_quantile(it.wrinkle_shift.x),
                                  s * wrinkle_slope_quantile(it.wrinkle_shift.y));
    } else {
      const Vec3 p_part = rot.transpose() * (p - ctx.posed->body_from_part(static_cast<int>(h.part)).translation());
      const Vec3 ns = rot * mat.roughness->perturb(fp, p_part);
      if (ns.dot(wo) > 0.0) n_shade = ns;
    }
  }
  it.ng = ng;
  it.p_off = p + ng * ctx.eps;
  it.mirrors = VertexMirrors(ctx.mirrors.data(), ctx.n_mirrors, it.p_off);
  it.shares = ctx.shares(it.mirrors);
  it.frame = ShadingFrame::from_normal_tangent(n_shade, rot.col(0));
  it.wo_l = it.frame.to_local(wo);
  it.bxdf = mat.bxdf.get();
  it.lobe_sample = mat.lobe_sample;
  return true;
}

Spectrum PathTracer::sample_ld_sun(const EpochContext& ctx, const Interaction& it, const Spectrum& beta,
                                   const Sample2& u, std::uint64_t& rays) const {
  const Vec3 wi = ctx.sun.sample(u.x, u.y);
  if (it.wrinkles) {
    // The wrinkle-averaged BRDF, ∫ D(s) f(n(s)) cos ds over the slope law D, by importance
    // sampling over a shifted lattice, one shadow ray. No MIS: at a wrinkled point only
    // next-event estimation finds the Sun (a BRDF-sampled ray from one normal would estimate
    // another integrand); for lobes ≥ 2° wide against the 0.27° disk it is the better choice.
    if (!(it.ng.dot(wi) > 0.0)) return Spectrum();
    const Spectrum sum = wrinkle_averaged_brdf_cos(it, wi, ctx.sun.frame.z);
    if (sum.is_black()) return Spectrum();
    ++rays;
    if (occluded(ctx.scene, it.p_off, wi)) return Spectrum();
    return beta * sum * static_cast<float>(ctx.sun_radiance / ctx.sun.pdf);
  }
  const Vec3 wi_l = it.frame.to_local(wi);
  if (!(it.ng.dot(wi) > 0.0 && wi_l.z() > 0.0)) return Spectrum();
  double pdf_b = 0.0;
  const Spectrum f = it.bxdf->f_pdf(it.wo_l, wi_l, pdf_b);
  if (f.is_black()) return Spectrum();
  ++rays;
  if (occluded(ctx.scene, it.p_off, wi)) return Spectrum();
  const double w = power_heuristic(ctx.sun.pdf, ctx.continuation_pdf(pdf_b, wi, it.p_off, it.mirrors, it.shares));
  return beta * f * static_cast<float>(wi_l.z() * ctx.sun_radiance * w / ctx.sun.pdf);
}

Spectrum PathTracer::sample_ld_earth(const EpochContext& ctx, const Interaction& it, const Spectrum& beta,
                                     const Sample2& u, std::uint64_t& rays) const {
  const Vec3 wi = ctx.earth->cone.sample(u.x, u.y);
  const Vec3 wi_l = it.frame.to_local(wi);
  const double le = ctx.earth->radiance(wi);
  if (!(le > 0.0 && it.ng.dot(wi) > 0.0 && wi_l.z() > 0.0)) return Spectrum();
  const Spectrum f = it.bxdf->f(it.wo_l, wi_l);
  if (f.is_black()) return Spectrum();
  ++rays;
  if (occluded(ctx.scene, it.p_off, wi)) return Spectrum();
  return beta * f * static_cast<float>(wi_l.z() * le / ctx.earth->cone.pdf);
}

Spectrum PathTracer::li(const EpochContext& ctx, Vec3 org, Vec3 dir, const PixelSampler& ps,
                        std::uint64_t& rays) const {
  Hit h;
  ++rays;
  if (!intersect(ctx.scene, org, dir, h)) return Spectrum();
  return li_from_hit(ctx, org, dir, h, ps, rays);
}

Spectrum PathTracer::li_from_hit(const EpochContext& ctx, Vec3 org, Vec3 dir, const Hit& first,
                                 const PixelSampler& ps, std::uint64_t& rays,
                                 const FirstVertexAim* first_aim) const {
  Hit h = first;
  Spectrum L, beta(1.0f);
  double prev_pdf = 0.0;
  bool have_hit = true;
  for (int depth = 0; have_hit; ++depth) {
    Interaction it;
    if (!interaction(ctx, h, org, dir, ps, kWrinklePair + static_cast<std::uint32_t>(depth), it)) break;
    // (before next-event estimation: its MIS weight must use the shares the continuation uses)
    if (depth == 0 && first_aim) it.shares = ctx.shares(it.mirrors, *first_aim);
    path_trace::vertex(h.part, it.wrinkles != nullptr);
    const BxDF& bxdf = *it.bxdf;
    const auto base = static_cast<std::uint32_t>(1 + 3 * depth);

    // Next-event estimation: the Sun's disk, MIS-weighted against BRDF sampling; Earthshine
    // by next-event estimation only (BRDF-sampled hits on the Earth are not counted).
    const Spectrum ld = sample_ld_sun(ctx, it, beta, ps.get2d(base), rays);
    L += ld;
    path_trace::light('N', depth, ld[0]);
    if (ctx.earth) L += sample_ld_earth(ctx, it, beta, ps.get2d(base + 1000), rays);

    // The continuation: BRDF sampling, which finds the Sun by chance, or (a share
    // kMirrorGuideShare when a lit near-mirror face can be aimed at from here) a direction
    // toward the Sun's image in that face, so Sun → mirror → here paths are found on purpose.
    // ur.x picks the lobe, ur.y plays Russian roulette (kRouletteFromDepth on): skip it if unused
    const Sample2 ub = ps.get2d(base + 1);
    const Sample2 ur = (depth >= kRouletteFromDepth || it.lobe_sample) ? ps.get2d(base + 2) : Sample2{0.0, 0.0};
    std::optional<Vec3> wi_l;
    const auto sh = it.shares;
    const Sample2 um = sh.cones + sh.glints > 0.0 ? ps.get2d(base + 2000) : Sample2{1.0, 0.0};
    if (um.x < sh.cones) {
      Vec3 d;
      if (!it.mirrors.sample(um.y, ub.x, ub.y, d)) break;
      path_trace::technique('c');
      wi_l = it.frame.to_local(d);
      // (at a wrinkled point other normals of the field reflect into it: see below)
      if (!it.wrinkles && !(wi_l->z() > 0.0)) break;
    } else if (um.x < sh.cones + sh.glints) {
      Vec3 d;
      if (!ctx.glint_faces(sh).sample(it.p_off, um.y, ub.x, ub.y, d)) break;
      path_trace::technique(sh.faces ? 's' : 'g');
      wi_l = it.frame.to_local(d);
      if (!it.wrinkles && !(wi_l->z() > 0.0)) break;
    } else {
      wi_l = bxdf.sample_wi(it.wo_l, ur.x, ub.x, ub.y);
      if (!wi_l) break;
    }
    const Vec3 wi = it.frame.from_local(*wi_l);
    if (it.ng.dot(wi) <= 0.0) break;
    // Only the direct Sun along the last vertex's ray still counts: evaluate f only then.
    const bool last = depth + 1 >= ctx.max_depth;
    if (last && (it.wrinkles || !ctx.sun.contains(wi))) break;
    if (it.wrinkles) {
      const Spectrum w = wrinkled_continuation_weight(ctx, it, *wi_l, wi, um.x >= sh.cones + sh.glints);
      if (w.is_black()) break;
      beta *= w;
    } else {
      double pdf_b = 0.0;
      const Spectrum f = bxdf.f_pdf(it.wo_l, *wi_l, pdf_b);
      prev_pdf = ctx.continuation_pdf(pdf_b, wi, it.p_off, it.mirrors, it.shares);
      if (!(prev_pdf > 0.0) || f.is_black()) break;
      if (last) {
        ++rays;
        if (!occluded(ctx.scene, it.p_off, wi)) {
          const Spectrum ls = beta * f * static_cast<float>(wi_l->z() / prev_pdf * ctx.sun_radiance * power_heuristic(prev_pdf, ctx.sun.pdf));
          L += ls;
          path_trace::light('L', depth, ls[0]);
        }
        break;
      }
      beta *= f * static_cast<float>(wi_l->z() / prev_pdf);
    }
    org = it.p_off;
    dir = wi;
    ++rays;
    have_hit = intersect(ctx.scene, org, dir, h);
    if (!have_hit) {
      if (!it.wrinkles && ctx.sun.contains(dir)) {
        const Spectrum ls = beta * static_cast<float>(ctx.sun_radiance * power_heuristic(prev_pdf, ctx.sun.pdf));
        L += ls;
        path_trace::light('S', depth, ls[0]);
      }
      break;
    }
    if (depth >= kRouletteFromDepth) {  // Russian roulette from the fifth vertex on
      const float q = std::min(0.95f, beta.max_value());
      if (ur.y >= q) break;
      beta *= 1.0f / q;
    }
  }
  return L;
}

RenderResult PathTracer::render(const Pose& pose, const ViewGeometry& view, SampleKey sample_key,
                                FrameImages* images) const {
  const auto t_start = std::chrono::steady_clock::now();
  auto unit = [](const Vec3& v, const char* where) {
    const double n = v.norm();
    if (!std::isfinite(n) || n < 1e-12) throw InputError(ErrorCode::invalid_value, where, "expected a non-zero finite direction");
    return Vec3(v / n);
  };
  const Vec3 sun_dir = unit(view.sun_dir_body, "view.sun_dir_body");
  const Vec3 obs_dir = unit(view.obs_dir_body, "view.obs_dir_body");

  const PosedScene posed = scene_.pose(pose);
  const OrthoCamera cam = OrthoCamera::fit(model_, pose, obs_dir, sun_dir, settings_.resolution);

  EpochContext ctx{posed.get(), &posed, ConeSampler(sun_dir, std::cos(kSunAngularRadiusRad)),
                   1.0 / (kPi * std::pow(std::sin(kSunAngularRadiusRad), 2)), std::nullopt,
                   2e-5 * std::max(1.0, cam.pixel_m * std::max(cam.width, cam.height)), settings_.max_depth, {}, 0, {}};
  if (settings_.earthshine) {
    if (!view.earth) throw InputError(ErrorCode::missing_field, "view.earth", "earthshine is on but no Earth geometry was given");
    const EarthshineGeometry& e = *view.earth;
    if (!(e.earth_radius_m > 0.0) || !(e.earth_distance_m > e.earth_radius_m))
      throw InputError(ErrorCode::invalid_value, "view.earth.earth_distance_m", "must exceed the Earth radius");
    const double ratio = e.earth_radius_m / e.earth_distance_m;
    const Vec3 ed = unit(e.earth_dir_body, "view.earth.earth_dir_body");
    EarthLight el;
    el.cone = ConeSampler(ed, std::sqrt(1.0 - ratio * ratio));
    el.centre = ed / ratio;
    el.sun = sun_dir;
    el.albedo_over_pi = settings_.earth_albedo * kInvPi;
    ctx.earth = el;
  }

  // This epoch's mirror images of the Sun: the lit faces that intercept the most sunlight
  // (area × cos incidence), at most kMaxMirrors.
  std::vector<const MirrorPlane*> lit_mirrors;  // ctx.mirrors' faces
  {
    struct Lit { double power; Vec3 axis, n; const MirrorPlane* m; };
    std::vector<Lit> lit;
    for (const MirrorPlane& m : mirror_planes_) {
      const Vec3 n = posed.rotation(m.part) * m.normal_part;
      const double c = n.dot(sun_dir);
      // A ray along d meets the face and goes on to the Sun if d reflected about n is the
      // Sun's direction: d = s − 2 (s·n) n.
      if (c > 0.0) lit.push_back({m.area_m2 * c, sun_dir - 2.0 * c * n, n, &m});
    }
    std::stable_sort(lit.begin(), lit.end(), [](const Lit& x, const Lit& y) { return x.power > y.power; });
    for (size_t i = 0; i < lit.size() && i < static_cast<size_t>(kMaxMirrors); ++i) {
      ctx.mirrors[static_cast<size_t>(ctx.n_mirrors++)] = {ConeSampler(lit[i].axis, std::cos(lit[i].m->cone_half_angle_rad)),
                                                           posed.body_from_part(lit[i].m->part) * lit[i].m->centre_part,
                                                           lit[i].m->radius_m, lit[i].n, sun_dir, lit[i].m->lobe_exponent};
      lit_mirrors.push_back(lit[i].m);
    }
  }
  ctx.glints.select(glint_groups_, posed, sun_dir);

  // The intensity is sampled over the object's projected area (projected_area.hpp), each part
  // a stratum: I = Σ_p A_p · mean of L over part p's visible points (less the control variate,
  // whose integral is added back exactly). Every part's sampling CDF is cut into kBlocks equal
  // strata, each sampled by kPairs independently scrambled Sobol' streams (kStreams above): the
  // streams of a stratum are i.i.d., so the spread of their means gives an unbiased variance
  // that keeps the QMC gain (a sample variance would treat stratified samples as independent),
  // and the strata are independent of each other and of the other parts'. The budget is spp ×
  // pixels of the framed image, as for a pixel sampler, spread over the parts by area and
  // guessed direct intensity.
  //
  // Adaptive mode renders two passes with independent scrambles: the pilot sizes the final
  // pass and spreads it over the parts by Neyman allocation (∝ A_p σ_p, the per-sample σ of
  // each part, with 10% kept proportional to area so no lit part is starved); only the final
  // pass makes the estimate, which is therefore unbiased (its allocation does not depend on
  // its own samples). If its σ still exceeds the target, the result says so
  // (noise_target_missed) instead of looking converged.
  const double frame_m = cam.pixel_m * std::max(cam.width, cam.height);
  const VisibleRegions regions(triangles_, posed, obs_dir, sun_dir, 1e-5 * std::max(1.0, frame_m));
  ProjectedArea area(triangles_, posed, obs_dir, regions);
  const int nb = n_bands_, np = area.parts();
  DirectControlVariate cv(np);
  set_facet_importance(ctx, cam, obs_dir, sun_dir, area, cv);
  MirrorFootprints footprints(np);
  set_mirror_footprints(ctx, obs_dir, lit_mirrors, area, footprints);
  const double a_total = area.total_m2();
  double guess_total = 0.0;
  for (int p = 0; p < np; ++p) guess_total += area.guessed_intensity(p);
  const int W = cam.width, H = cam.height;
  const double n_budget = static_cast<double>(settings_.spp) * W * H;
  AreaPass pass_data;
  pass_data.n.assign(static_cast<size_t>(np), 0);
  // The first pass's budget: half by projected area (every part, lit or not, for the light it
  // receives by interreflection), half by the guessed direct intensity. An adaptive pilot gives
  // every visible part at least kMinPilotPerPart samples: a small dark part (the boom) whose
  // light comes by rare interreflection paths got 48, saw none of them, and was then starved
  // by the Neyman allocation (bench_variance `random 1`). Never beyond max_spp.
  constexpr double kMinPilotPerPart = 128.0;
  const double min_per_part =  // per stream
      settings_.target_rel_noise > 0.0
          ? std::max(1.0, std::min(kMinPilotPerPart / kStreams,
                                   std::floor(static_cast<double>(settings_.max_spp) * W * H / (np * kStreams))))
          : 1.0;
  if (a_total > 0.0)
    for (int p = 0; p < np; ++p)
      if (area.area_m2(p) > 0.0) {
        const double share = guess_total > 0.0 ? 0.5 * area.area_m2(p) / a_total + 0.5 * area.guessed_intensity(p) / guess_total
                                               : area.area_m2(p) / a_total;
        pass_data.n[static_cast<size_t>(p)] =
            static_cast<std::uint32_t>(std::max(min_per_part, std::ceil(n_budget * share / kStreams)));
      }

  RenderResult result;
  result.bands.resize(static_cast<size_t>(nb));
  std::uint64_t rays = 0, paths = 0;
  auto estimate = [&](const AreaPass& ap) {
    paths = 0;
    for (int p = 0; p < np; ++p) paths += static_cast<std::uint64_t>(ap.n[static_cast<size_t>(p)]) * kStreams;
    for (int b = 0; b < nb; ++b) {
      double mean = 0.0, var = 0.0;
      for (int p = 0; p < np; ++p) {
        const auto n = ap.n[static_cast<size_t>(p)];
        if (cv.active(p)) mean += cv.integral_m2(p, b);
        if (n == 0) continue;
        // stream r's estimate of its stratum's share of the part: A_p / kBlocks × its mean
        const double scale = area.area_m2(p) / (static_cast<double>(n) * kBlocks);
        const BlockStats st = block_stats(&ap.sum[static_cast<size_t>(p) * kStreams * nb + b], nb, scale);
        mean += st.mean, var += st.var;
      }
      result.bands[static_cast<size_t>(b)] = {mean, std::sqrt(var), paths};
    }
  };
  constexpr int kMaxPasses = 2;
  const bool adaptive = settings_.target_rel_noise > 0.0;
  for (int pass = 0;; ++pass) {
    pass_data.keep_samples = images && (!adaptive || pass + 1 >= kMaxPasses);
    render_area_pass(ctx, cam, area, cv, footprints, sample_key, pass, pass_data);
    rays += pass_data.rays;
    pass_data.rays = 0;
    estimate(pass_data);
    if (!adaptive || pass + 1 >= kMaxPasses) break;
    // Neyman allocation over the parts from the pilot's per-sample σ (worst band, relative).
    std::vector<double> w(static_cast<size_t>(np), 0.0);
    double wsum = 0.0, var_iid = 0.0, var_rep = 0.0;
    for (int p = 0; p < np; ++p) {
      const double n = static_cast<double>(pass_data.n[static_cast<size_t>(p)]) * kStreams;
      if (!(n > 0)) continue;
      for (int b = 0; b < nb; ++b) {
        const double ib = result.bands[static_cast<size_t>(b)].intensity_m2;
        if (!(ib > 0.0)) continue;
        double s1 = 0.0;
        for (int r = 0; r < kStreams; ++r) s1 += pass_data.sum[(static_cast<size_t>(p) * kStreams + r) * nb + b];
        const double m = s1 / n, v = std::max(0.0, pass_data.sum2[static_cast<size_t>(p) * nb + b] / n - m * m);
        w[static_cast<size_t>(p)] = std::max(w[static_cast<size_t>(p)], area.area_m2(p) * std::sqrt(v) / ib);
      }
      wsum += w[static_cast<size_t>(p)];
      var_iid += w[static_cast<size_t>(p)] * w[static_cast<size_t>(p)] / n;
    }
    for (int b = 0; b < nb; ++b) {
      const auto& r = result.bands[static_cast<size_t>(b)];
      if (r.intensity_m2 > 0.0) var_rep = std::max(var_rep, std::pow(r.sigma_m2 / r.intensity_m2, 2));
    }
    if (!(wsum > 0.0)) break;  // nothing lit at all: the pilot is the answer (σ = 0)
    // N from σ_rel² = (Σw)²/N (Neyman, i.i.d.) times the pilot's measured QMC gain
    // (replicate σ² / i.i.d. σ², floored at 0.1 against a lucky pilot), with a margin of 2 on
    // the variance (the 8-replicate σ scatters by ~27%, so aiming at the target itself would
    // miss it on half the epochs; with the default 16-spp pilot, margins 2 and 3 both reach
    // ≤ 1.2% true error on 24 of 26 GOES 8 rows of bench_variance, with a 4-spp pilot 22 and
    // 23), and never fewer paths than the pilot: only the final pass makes the estimate, which
    // must not be worse than the pilot's own.
    constexpr double kMargin = 2.0;
    const double gain = std::clamp(var_iid > 0.0 ? var_rep / var_iid : 1.0, 0.1, 1.0);
    double n_pilot = 0.0;
    for (int p = 0; p < np; ++p) n_pilot += static_cast<double>(pass_data.n[static_cast<size_t>(p)]) * kStreams;
    double n_final = std::max(kMargin * gain * std::pow(wsum / settings_.target_rel_noise, 2), n_pilot);
    n_final = std::min(n_final, static_cast<double>(settings_.max_spp) * W * H);
    // Spread: 70% by Neyman, 30% as the pilot was spread (by area and guessed intensity), so a
    // part whose pilot σ came out small by chance is not starved; and no part gets fewer
    // samples than it had in the pilot.
    std::vector<double> pilot_share(static_cast<size_t>(np), 0.0);
    for (int p = 0; p < np; ++p)
      pilot_share[static_cast<size_t>(p)] = static_cast<double>(pass_data.n[static_cast<size_t>(p)]) * kStreams / n_pilot;
    for (int p = 0; p < np; ++p) {
      if (!(area.area_m2(p) > 0.0)) continue;
      const double share = 0.7 * w[static_cast<size_t>(p)] / wsum + 0.3 * pilot_share[static_cast<size_t>(p)];
      pass_data.n[static_cast<size_t>(p)] =
          std::max(pass_data.n[static_cast<size_t>(p)], static_cast<std::uint32_t>(std::ceil(n_final * share / kStreams)));
    }
  }
  if (adaptive)
    for (const auto& b : result.bands)
      if (b.sigma_m2 > settings_.target_rel_noise * b.intensity_m2) result.noise_target_missed = true;

  result.spp = static_cast<int>((paths + static_cast<std::uint64_t>(W) * H - 1) / (static_cast<std::uint64_t>(W) * H));
  result.width = W;
  result.height = H;
  result.frame_area_m2 = cam.frame_area_m2();
  result.rays = rays;
  if (images) export_area_images(pass_data, area, cam, *images);
  result.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

std::unique_ptr<RenderEngine> make_path_tracer(const Model& model, const MaterialLibrary& materials,
                                               const RenderSettings& settings) {
  validate_render_settings(settings);
  return std::make_unique<PathTracer>(model, materials, settings);
}

}  // namespace glint::render
