#include "renderer/integrator/path_tracer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "dynamics/core/error.hpp"
#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/neyman_allocation.hpp"
#include "renderer/sampling/sampler.hpp"
#include "renderer/sampling/sincos.hpp"

namespace glint::render {

namespace {

constexpr int kTile = 8;  // pixels per tile side: the unit of parallel work (small, so that the few
                          // tiles holding the glints after adaptive allocation do not serialise)

inline double power_heuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 / (a2 + b2);
}

/// Uniform direction in a cone of directions, with its solid-angle pdf.
struct ConeSampler {
  ShadingFrame frame;
  double cos_max = 1.0, pdf = 0.0;
  ConeSampler() = default;
  ConeSampler(const Vec3& axis, double cos_max_) : frame(ShadingFrame::from_normal(axis)), cos_max(cos_max_) {
    pdf = 1.0 / (2.0 * kPi * (1.0 - cos_max));
  }
  Vec3 sample(double u1, double u2) const {
    const double c = 1.0 - u1 * (1.0 - cos_max);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const SinCos phi = sincos_turns(u2);  // azimuth 2π u2
    return frame.from_local(Vec3(s * phi.c, s * phi.s, c));
  }
  bool contains(const Vec3& d) const { return d.dot(frame.z) >= cos_max; }
};

struct EarthLight {
  ConeSampler cone;
  Vec3 centre;        // Earth centre in units of the Earth radius, from the object
  Vec3 sun;           // unit, toward the Sun
  double albedo_over_pi = 0.0;
  double radiance(const Vec3& dir) const {  // Lambertian sphere lit by a distant Sun
    const double b = dir.dot(centre);
    const double disc = b * b - (centre.squaredNorm() - 1.0);
    if (disc < 0.0) return 0.0;
    const Vec3 n = dir * (b - std::sqrt(disc)) - centre;  // unit sphere normal at the hit
    return albedo_over_pi * std::max(0.0, n.dot(sun));
  }
};

}  // namespace

namespace path_tracer_detail {

struct Hit {
  double t;
  unsigned part, prim;
  float u, v;  // barycentrics of vertices 1 and 2
};

struct EpochContext {
  RTCScene scene;
  const PosedScene* posed;
  ConeSampler sun;
  double sun_radiance;  // per unit irradiance normal to the Sun
  std::optional<EarthLight> earth;
  double eps;           // [m] ray-origin offset
  int max_depth;
};

struct Interaction {
  Vec3 wo;                             // unit, toward the previous vertex
  Vec3 ng;                             // geometric normal (body frame), facing wo
  Vec3 p_off;                          // the hit point pushed off the surface along ng
  ShadingFrame frame;                  // shading frame: interpolated normal, then wrinkles
  Vec3 wo_l;                           // wo in the shading frame
  const BxDF* bxdf;
  bool lobe_sample;                    // the BxDF uses the lobe-choice sample
};

}  // namespace path_tracer_detail

namespace {

using path_tracer_detail::Hit;

inline RTCRay make_ray(const Vec3& o, const Vec3& d) {
  RTCRay r;
  r.org_x = static_cast<float>(o.x()), r.org_y = static_cast<float>(o.y()), r.org_z = static_cast<float>(o.z());
  r.dir_x = static_cast<float>(d.x()), r.dir_y = static_cast<float>(d.y()), r.dir_z = static_cast<float>(d.z());
  r.tnear = 0.0f;
  r.tfar = std::numeric_limits<float>::infinity();
  r.time = 0.0f;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
  return r;
}

inline bool intersect(RTCScene scene, const Vec3& o, const Vec3& d, Hit& hit) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray = make_ray(o, d);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit = {rh.ray.tfar, rh.hit.instID[0], rh.hit.primID, rh.hit.u, rh.hit.v};
  return true;
}

inline bool occluded(RTCScene scene, const Vec3& o, const Vec3& d) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r = make_ray(o, d);
  rtcOccluded1(scene, &ctx, &r);
  return r.tfar < 0.0f;
}

}  // namespace

void validate_render_settings(const RenderSettings& s) {
  if (s.bands.empty()) throw InputError(ErrorCode::invalid_value, "bands", "expected at least one band");
  if (s.bands.size() > static_cast<size_t>(kMaxBands))
    throw InputError(ErrorCode::invalid_value, "bands", "at most " + std::to_string(kMaxBands) + " bands");
  std::set<std::string> seen;
  for (const auto& b : s.bands) {
    if (band_index(b) < 0) {
      std::string known;
      for (const auto& n : known_band_names()) known += (known.empty() ? "" : ", ") + n;
      throw InputError(ErrorCode::unknown_band, "bands", "unknown band '" + b + "' (known: " + known + ")");
    }
    if (!seen.insert(b).second) throw InputError(ErrorCode::invalid_value, "bands", "band '" + b + "' given twice");
  }
  if (s.spp < 2 || s.spp % 2 != 0)
    throw InputError(ErrorCode::invalid_value, "spp", "expected an even integer ≥ 2 (samples alternate between two "
                                             "independent sequences for the 1σ estimate), got " + std::to_string(s.spp));
  if (!std::isfinite(s.target_rel_noise) || s.target_rel_noise < 0.0)
    throw InputError(ErrorCode::invalid_value, "target_rel_noise", "expected a finite number ≥ 0 (0 = fixed spp)");
  if (s.target_rel_noise > 0.0 && s.max_spp < s.spp)
    throw InputError(ErrorCode::invalid_value, "max_spp", "expected ≥ spp (" + std::to_string(s.spp) + "), got " +
                                                     std::to_string(s.max_spp));
  if (s.max_depth < 1) throw InputError(ErrorCode::invalid_value, "max_depth", "expected an integer ≥ 1, got " +
                                                                           std::to_string(s.max_depth));
  if (s.resolution < 1 || s.resolution > 16384)
    throw InputError(ErrorCode::invalid_value, "resolution", "expected an integer in [1, 16384], got " +
                                                        std::to_string(s.resolution));
  if (!(s.earth_albedo >= 0.0 && s.earth_albedo <= 1.0))
    throw InputError(ErrorCode::invalid_value, "earth_albedo", "expected a number in [0, 1]");
}

PathTracer::PathTracer(const Model& model, const MaterialLibrary& library, const RenderSettings& settings)
    : settings_(settings), scene_(model), n_bands_(static_cast<int>(settings.bands.size())) {
  validate_render_settings(settings_);
  std::vector<int> bands;
  for (const auto& b : settings_.bands) bands.push_back(band_index(b));
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const Material& m = library.get(model.materials[i], "model '" + model.name + "' material " + std::to_string(i));
    auto bxdf = m.make_bxdf(bands);
    const bool lobe_sample = bxdf->uses_lobe_sample();
    materials_.push_back({std::move(bxdf), m.roughness, lobe_sample});
  }
  for (const auto& part : scene_.parts()) {
    facet_frames_.emplace_back();
    for (const auto& tri : part.triangles)
      facet_frames_.back().push_back(ShadingFrame::from_normal_tangent(tri.normal_part.cast<double>(), Vec3::UnitX()));
  }
}

bool PathTracer::interaction(const EpochContext& ctx, const Hit& h, const Vec3& org, const Vec3& dir,
                             Interaction& it) const {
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
  if (mat.roughness) {
    const ShadingFrame fp = flat ? facet_frames_[h.part][h.prim]
                                 : ShadingFrame::from_normal_tangent(n_part, Vec3::UnitX());
    const Vec3 p_part = rot.transpose() * (p - ctx.posed->body_from_part(static_cast<int>(h.part)).translation());
    const Vec3 ns = rot * mat.roughness->perturb(fp, p_part);
    if (ns.dot(wo) > 0.0) n_shade = ns;
  }
  it.wo = wo;
  it.ng = ng;
  it.p_off = p + ng * ctx.eps;
  it.frame = ShadingFrame::from_normal_tangent(n_shade, rot.col(0));
  it.wo_l = it.frame.to_local(wo);
  it.bxdf = mat.bxdf.get();
  it.lobe_sample = mat.lobe_sample;
  return true;
}

Spectrum PathTracer::sample_ld_sun(const EpochContext& ctx, const Interaction& it, const Spectrum& beta,
                                   const Sample2& u, std::uint64_t& rays) const {
  const Vec3 wi = ctx.sun.sample(u.x, u.y);
  const Vec3 wi_l = it.frame.to_local(wi);
  if (!(it.ng.dot(wi) > 0.0 && wi_l.z() > 0.0)) return Spectrum();
  double pdf_b = 0.0;
  const Spectrum f = it.bxdf->f_pdf(it.wo_l, wi_l, pdf_b);
  if (f.is_black()) return Spectrum();
  ++rays;
  if (occluded(ctx.scene, it.p_off, wi)) return Spectrum();
  const double w = power_heuristic(ctx.sun.pdf, pdf_b);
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
  Spectrum L, beta(1.0f);
  double prev_pdf = 0.0;
  Hit h;
  bool have_hit = intersect(ctx.scene, org, dir, h);
  ++rays;
  for (int depth = 0; have_hit; ++depth) {
    Interaction it;
    if (!interaction(ctx, h, org, dir, it)) break;
    const BxDF& bxdf = *it.bxdf;
    const auto base = static_cast<std::uint32_t>(1 + 3 * depth);

    // Next-event estimation: the Sun's disk, MIS-weighted against BRDF sampling; Earthshine
    // by next-event estimation only (BRDF-sampled hits on the Earth are not counted).
    L += sample_ld_sun(ctx, it, beta, ps.get2d(base), rays);
    if (ctx.earth) L += sample_ld_earth(ctx, it, beta, ps.get2d(base + 1000), rays);

    // BRDF sampling: continues the path and finds the Sun by chance.
    // ur.x picks the lobe, ur.y plays Russian roulette (after depth 0 only): skip it if unused
    const Sample2 ub = ps.get2d(base + 1);
    const Sample2 ur = (depth >= 1 || it.lobe_sample) ? ps.get2d(base + 2) : Sample2{0.0, 0.0};
    const auto wi_l = bxdf.sample_wi(it.wo_l, ur.x, ub.x, ub.y);
    if (!wi_l) break;
    const Vec3 wi = it.frame.from_local(*wi_l);
    if (it.ng.dot(wi) <= 0.0) break;
    if (depth + 1 >= ctx.max_depth) {
      // No more surface interactions; only the direct Sun along this ray still counts.
      if (ctx.sun.contains(wi)) {
        double pdf = 0.0;
        const Spectrum f = bxdf.f_pdf(it.wo_l, *wi_l, pdf);
        ++rays;
        if (pdf > 0.0 && !occluded(ctx.scene, it.p_off, wi))
          L += beta * f * static_cast<float>(wi_l->z() / pdf * ctx.sun_radiance * power_heuristic(pdf, ctx.sun.pdf));
      }
      break;
    }
    const Spectrum f = bxdf.f_pdf(it.wo_l, *wi_l, prev_pdf);
    if (!(prev_pdf > 0.0)) break;
    beta *= f * static_cast<float>(wi_l->z() / prev_pdf);
    org = it.p_off;
    dir = wi;
    ++rays;
    have_hit = intersect(ctx.scene, org, dir, h);
    if (!have_hit) {
      if (ctx.sun.contains(dir))
        L += beta * static_cast<float>(ctx.sun_radiance * power_heuristic(prev_pdf, ctx.sun.pdf));
      break;
    }
    if (depth >= 1) {  // Russian roulette from the third vertex on
      const float q = std::min(0.95f, beta.max_value());
      if (ur.y >= q) break;
      beta *= 1.0f / q;
    }
  }
  return L;
}

void PathTracer::render_pass(const EpochContext& ctx, const OrthoCamera& cam, SampleKey sample_key, int pass,
                             ReplicateFilm& film, std::vector<std::uint64_t>& tile_rays) const {
  const int W = film.width(), H = film.height(), nb = film.bands();
  const int ntx = (W + kTile - 1) / kTile;
  film.clear();
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(tile_rays.size()), 1),
                    [&](const tbb::blocked_range<int>& r) {
    for (int t = r.begin(); t != r.end(); ++t) {
      const int tx = t % ntx, ty = t / ntx;
      std::uint64_t rays = 0;
      for (int y = ty * kTile; y < std::min(H, (ty + 1) * kTile); ++y)
        for (int x = tx * kTile; x < std::min(W, (tx + 1) * kTile); ++x) {
          const int pix = y * W + x;
          const std::uint64_t key = PixelSampler::pixel_key(settings_.seed, sample_key, static_cast<std::uint64_t>(pix));
          const std::uint64_t rep_key[2] = {hash_combine(key, 2 * static_cast<std::uint64_t>(pass)),
                                            hash_combine(key, 2 * static_cast<std::uint64_t>(pass) + 1)};
          double* acc = film.pixel_sums(pix);
          const auto n = static_cast<int>(film.samples(pix));
          for (int si = 0; si < n; ++si) {
            const int rep = si & 1;
            const PixelSampler ps(rep_key[rep], static_cast<std::uint32_t>(si >> 1));
            const Sample2 pos = ps.get2d(0);
            const Spectrum L = li(ctx, cam.origin(x + pos.x, y + pos.y), -cam.w, ps, rays);
            for (int b = 0; b < nb; ++b) acc[2 * b + rep] += L[b];
          }
        }
      tile_rays[static_cast<size_t>(t)] += rays;
    }
  });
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
  const OrthoCamera cam = OrthoCamera::fit(scene_, posed, obs_dir, sun_dir, settings_.resolution);

  EpochContext ctx{posed.get(), &posed, ConeSampler(sun_dir, std::cos(kSunAngularRadiusRad)),
                   1.0 / (kPi * std::pow(std::sin(kSunAngularRadiusRad), 2)), std::nullopt,
                   2e-5 * std::max(1.0, cam.pixel_m * std::max(cam.width, cam.height)), settings_.max_depth};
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

  const int W = cam.width, H = cam.height;
  ReplicateFilm film(W, H, n_bands_, static_cast<std::uint32_t>(settings_.spp));
  const int ntiles = ((W + kTile - 1) / kTile) * ((H + kTile - 1) / kTile);
  std::vector<std::uint64_t> tile_rays(static_cast<size_t>(ntiles), 0);
  const double a_pix = cam.pixel_m * cam.pixel_m;

  // Adaptive mode renders two passes. The pilot takes `spp` samples in every pixel; the final
  // pass spreads a budget sized to reach the target over the pixels (neyman_allocation). The
  // passes have independent scrambles and only the final pass makes the estimate, which is
  // therefore unbiased: neither its allocation nor the decision to stop depends on its own
  // samples. (Stopping when a pass's own σ looks small prefers passes that missed rare
  // glints; measured −1.4% on GOES 8.) The reported σ may then exceed the target when the
  // pilot missed a glint altogether.
  RenderResult result;
  constexpr int kMaxPasses = 2;
  for (int pass = 0;; ++pass) {
    render_pass(ctx, cam, sample_key, pass, film, tile_rays);
    result.bands = film.estimate(a_pix);
    if (settings_.target_rel_noise <= 0.0 || pass + 1 >= kMaxPasses) break;
    auto n_pix = neyman_allocation(film, result.bands, a_pix, settings_.target_rel_noise,
                                   static_cast<std::uint32_t>(settings_.max_spp));
    if (!n_pix) break;
    film.set_samples(std::move(*n_pix));
  }

  const std::uint64_t paths = film.total_samples();
  const auto npix = static_cast<std::uint64_t>(film.pixels());
  result.spp = static_cast<int>((paths + npix - 1) / npix);
  result.width = W;
  result.height = H;
  result.frame_area_m2 = cam.frame_area_m2();
  for (auto r : tile_rays) result.rays += r;
  if (images) film.export_images(cam.pixel_m, settings_.bands, *images);
  result.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

std::unique_ptr<RenderEngine> make_path_tracer(const Model& model, const MaterialLibrary& materials,
                                               const RenderSettings& settings) {
  validate_render_settings(settings);
  return std::make_unique<PathTracer>(model, materials, settings);
}

Pose pose_at_joint_angles(const Model& model, const JointAngles& angles) {
  Pose pose;
  pose.body_from_part.resize(model.parts.size(), Eigen::Isometry3d::Identity());
  for (size_t p = 0; p < model.parts.size(); ++p) {
    const Part& part = model.parts[p];
    Eigen::Isometry3d parent_from_part = part.parent_from_part_rest;
    if (part.joint >= 0) {
      const Joint& j = model.joints[static_cast<size_t>(part.joint)];
      const double a = angles.empty() ? j.default_rad : angles[static_cast<size_t>(part.joint)];
      Eigen::Isometry3d hinge = Eigen::Isometry3d::Identity();
      hinge.translate(j.origin_parent_m).rotate(Eigen::AngleAxisd(a, j.axis_parent.normalized()))
          .translate(-j.origin_parent_m);
      parent_from_part = hinge * parent_from_part;
    }
    pose.body_from_part[p] = part.parent < 0 ? parent_from_part
                                             : pose.body_from_part[static_cast<size_t>(part.parent)] * parent_from_part;
  }
  return pose;
}

}  // namespace glint::render
