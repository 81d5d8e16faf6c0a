#include "renderer/integrator/path_tracer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "dynamics/core/error.hpp"
#include "renderer/integrator/camera.hpp"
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

struct EpochContext {
  RTCScene scene;
  const PosedScene* posed;
  ConeSampler sun;
  double sun_radiance;  // per unit irradiance normal to the Sun
  std::optional<EarthLight> earth;
  double eps;           // [m] ray-origin offset
  int max_depth;
};

struct Hit {
  double t;
  unsigned part, prim;
  float u, v;  // barycentrics of vertices 1 and 2
};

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

PathTracer::PathTracer(const Model& model, const MaterialLibrary& library, const RenderSettings& settings)
    : settings_(settings), model_(model), scene_(model), n_bands_(static_cast<int>(settings.bands.size())) {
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

RenderResult PathTracer::render(const Pose& pose, const ViewGeometry& view, std::uint64_t epoch_index,
                                FrameImages* images) const {
  const auto t_start = std::chrono::steady_clock::now();
  auto unit = [](const Vec3& v, const char* where) {
    const double n = v.norm();
    if (!std::isfinite(n) || n < 1e-12) throw InputError("invalid_value", where, "expected a non-zero finite direction");
    return Vec3(v / n);
  };
  const Vec3 sun_dir = unit(view.sun_dir_body, "view.sun_dir_body");
  const Vec3 obs_dir = unit(view.obs_dir_body, "view.obs_dir_body");

  const PosedScene posed = scene_.pose(pose);
  const OrthoCamera cam = OrthoCamera::fit(model_, pose, obs_dir, sun_dir, settings_.resolution);

  EpochContext ctx{posed.get(), &posed, ConeSampler(sun_dir, std::cos(kSunAngularRadiusRad)),
                   1.0 / (kPi * std::pow(std::sin(kSunAngularRadiusRad), 2)), std::nullopt,
                   2e-5 * std::max(1.0, cam.pixel_m * std::max(cam.width, cam.height)), settings_.max_depth};
  if (settings_.earthshine) {
    if (!view.earth) throw InputError("missing_value", "view.earth", "earthshine is on but no Earth geometry was given");
    const EarthshineGeometry& e = *view.earth;
    if (!(e.earth_radius_m > 0.0) || !(e.earth_distance_m > e.earth_radius_m))
      throw InputError("invalid_value", "view.earth.earth_distance_m", "must exceed the Earth radius");
    const double ratio = e.earth_radius_m / e.earth_distance_m;
    const Vec3 ed = unit(e.earth_dir_body, "view.earth.earth_dir_body");
    EarthLight el;
    el.cone = ConeSampler(ed, std::sqrt(1.0 - ratio * ratio));
    el.centre = ed / ratio;
    el.sun = sun_dir;
    el.albedo_over_pi = settings_.earth_albedo * kInvPi;
    ctx.earth = el;
  }

  const int nb = n_bands_;
  const int W = cam.width, H = cam.height, npix = W * H;
  std::vector<double> sum(static_cast<size_t>(npix) * nb * 2, 0.0);  // [pixel][band][replicate]
  const int ntx = (W + kTile - 1) / kTile, nty = (H + kTile - 1) / kTile, ntiles = ntx * nty;
  std::vector<std::uint64_t> tile_rays(static_cast<size_t>(ntiles), 0);
  const auto& parts = scene_.parts();

  // One camera path; returns radiance per band toward the observer (per unit solar irradiance).
  auto trace = [&](Vec3 org, Vec3 dir, const PixelSampler& ps, std::uint64_t& rays) {
    Spectrum L, beta(1.0f);
    double prev_pdf = 0.0;
    Hit h;
    bool have_hit = intersect(ctx.scene, org, dir, h);
    ++rays;
    for (int depth = 0; have_hit; ++depth) {
      const PartBVH& part = parts[h.part];
      const TriangleInfo& tri = part.triangles[h.prim];
      const Eigen::Matrix3d& rot = posed.rotation(static_cast<int>(h.part));
      const Vec3 ng = rot * tri.normal_part.cast<double>();
      const Vec3 wo = -dir;
      if (ng.dot(wo) <= 0.0) break;  // back face: one-sided surfaces absorb from behind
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
        const Vec3 p_part = rot.transpose() * (p - posed.body_from_part(static_cast<int>(h.part)).translation());
        const Vec3 ns = rot * mat.roughness->perturb(fp, p_part);
        if (ns.dot(wo) > 0.0) n_shade = ns;
      }
      const ShadingFrame frame = ShadingFrame::from_normal_tangent(n_shade, rot.col(0));
      const Vec3 wo_l = frame.to_local(wo);
      const BxDF& bxdf = *mat.bxdf;
      const Vec3 p_off = p + ng * ctx.eps;
      const auto base = static_cast<std::uint32_t>(1 + 3 * depth);

      // Next-event estimation: the Sun's disk, MIS-weighted against BRDF sampling.
      {
        const Sample2 u = ps.get2d(base);
        const Vec3 wi = ctx.sun.sample(u.x, u.y);
        const Vec3 wi_l = frame.to_local(wi);
        if (ng.dot(wi) > 0.0 && wi_l.z() > 0.0) {
          double pdf_b = 0.0;
          const Spectrum f = bxdf.f_pdf(wo_l, wi_l, pdf_b);
          if (!f.is_black()) {
            ++rays;
            if (!occluded(ctx.scene, p_off, wi)) {
              const double w = power_heuristic(ctx.sun.pdf, pdf_b);
              L += beta * f * static_cast<float>(wi_l.z() * ctx.sun_radiance * w / ctx.sun.pdf);
            }
          }
        }
      }
      // Earthshine: next-event estimation only (BRDF-sampled hits on the Earth are not counted).
      if (ctx.earth) {
        const Sample2 u = ps.get2d(base + 1000);
        const Vec3 wi = ctx.earth->cone.sample(u.x, u.y);
        const Vec3 wi_l = frame.to_local(wi);
        const double le = ctx.earth->radiance(wi);
        if (le > 0.0 && ng.dot(wi) > 0.0 && wi_l.z() > 0.0) {
          const Spectrum f = bxdf.f(wo_l, wi_l);
          if (!f.is_black()) {
            ++rays;
            if (!occluded(ctx.scene, p_off, wi))
              L += beta * f * static_cast<float>(wi_l.z() * le / ctx.earth->cone.pdf);
          }
        }
      }

      // BRDF sampling: continues the path and finds the Sun by chance.
      // ur.x picks the lobe, ur.y plays Russian roulette (after depth 0 only): skip it if unused
      const Sample2 ub = ps.get2d(base + 1);
      const Sample2 ur = (depth >= 1 || mat.lobe_sample) ? ps.get2d(base + 2) : Sample2{0.0, 0.0};
      const auto wi_l = bxdf.sample_wi(wo_l, ur.x, ub.x, ub.y);
      if (!wi_l) break;
      const Vec3 wi = frame.from_local(*wi_l);
      if (ng.dot(wi) <= 0.0) break;
      if (depth + 1 >= ctx.max_depth) {
        // No more surface interactions; only the direct Sun along this ray still counts.
        if (ctx.sun.contains(wi)) {
          double pdf = 0.0;
          const Spectrum f = bxdf.f_pdf(wo_l, *wi_l, pdf);
          ++rays;
          if (pdf > 0.0 && !occluded(ctx.scene, p_off, wi))
            L += beta * f *
                 static_cast<float>(wi_l->z() / pdf * ctx.sun_radiance * power_heuristic(pdf, ctx.sun.pdf));
        }
        break;
      }
      const Spectrum f = bxdf.f_pdf(wo_l, *wi_l, prev_pdf);
      if (!(prev_pdf > 0.0)) break;
      beta *= f * static_cast<float>(wi_l->z() / prev_pdf);
      org = p_off;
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
  };

  // Samples of a pixel alternate between two independently scrambled Sobol' sequences
  // (replicates r = 0, 1). The two replicate means of a pixel are i.i.d., so (m0 − m1)²/4 is
  // an unbiased estimate of the variance of their average that keeps the QMC gain, unlike
  // the sample variance, which treats stratified samples as independent (measured: ~5× too
  // large on a mirror sphere).
  //
  // Adaptive mode renders two stages. The pilot takes `spp` samples in every pixel; the final
  // stage spreads a budget sized to reach the target over the pixels in proportion to their
  // per-sample σ in the pilot (Neyman allocation, σ taken as the 3×3 neighbourhood maximum),
  // within [2, max_spp]. The stages have independent scrambles and only the final stage makes
  // the estimate, which is therefore unbiased: neither its allocation nor the decision to stop
  // depends on its own samples. (Stopping when a stage's own σ looks small prefers stages that
  // missed rare glints; measured −1.4% on GOES 8.) The reported σ may then exceed the target
  // when the pilot missed a glint altogether.
  std::vector<std::uint32_t> n_pix(static_cast<size_t>(npix), static_cast<std::uint32_t>(settings_.spp));
  auto render_stage = [&](int stage) {
    std::fill(sum.begin(), sum.end(), 0.0);
    tbb::parallel_for(tbb::blocked_range<int>(0, ntiles, 1), [&](const tbb::blocked_range<int>& r) {
      for (int t = r.begin(); t != r.end(); ++t) {
        const int tx = t % ntx, ty = t / ntx;
        std::uint64_t rays = 0;
        for (int y = ty * kTile; y < std::min(H, (ty + 1) * kTile); ++y)
          for (int x = tx * kTile; x < std::min(W, (tx + 1) * kTile); ++x) {
            const int pix = y * W + x;
            const std::uint64_t key = PixelSampler::pixel_key(settings_.seed, epoch_index, static_cast<std::uint64_t>(pix));
            const std::uint64_t rep_key[2] = {hash_combine(key, 2 * static_cast<std::uint64_t>(stage)),
                                              hash_combine(key, 2 * static_cast<std::uint64_t>(stage) + 1)};
            double* acc = &sum[static_cast<size_t>(pix) * nb * 2];
            const auto n = static_cast<int>(n_pix[static_cast<size_t>(pix)]);
            for (int si = 0; si < n; ++si) {
              const int rep = si & 1;
              const PixelSampler ps(rep_key[rep], static_cast<std::uint32_t>(si >> 1));
              const Sample2 pos = ps.get2d(0);
              const Spectrum L = trace(cam.origin(x + pos.x, y + pos.y), -cam.w, ps, rays);
              for (int b = 0; b < nb; ++b) acc[2 * b + rep] += L[b];
            }
          }
        tile_rays[static_cast<size_t>(t)] += rays;
      }
    });
  };

  RenderResult result;
  result.bands.resize(static_cast<size_t>(nb));
  const double a_pix = cam.pixel_m * cam.pixel_m;
  // Pixel mean and variance-of-mean of band b from the two replicate sums (n/2 samples each).
  auto pixel_stats = [&](int p, int b, double& mean, double& var) {
    const double half = 0.5 * n_pix[static_cast<size_t>(p)];
    const double m0 = sum[(static_cast<size_t>(p) * nb + b) * 2] / half;
    const double m1 = sum[(static_cast<size_t>(p) * nb + b) * 2 + 1] / half;
    mean = 0.5 * (m0 + m1);
    var = 0.25 * (m0 - m1) * (m0 - m1);
  };
  std::uint64_t stage_paths = 0;
  auto estimate = [&]() {  // sequential, fixed order: bit-identical for any thread count
    stage_paths = 0;
    for (auto n : n_pix) stage_paths += n;
    for (int b = 0; b < nb; ++b) {
      double total = 0.0, var = 0.0;
      for (int p = 0; p < npix; ++p) {
        double m, v;
        pixel_stats(p, b, m, v);
        total += m;
        var += v;
      }
      result.bands[static_cast<size_t>(b)] = {a_pix * total, a_pix * std::sqrt(var), stage_paths};
    }
  };
  constexpr int kMaxStages = 2;
  const auto max_n = static_cast<std::uint32_t>(settings_.max_spp - (settings_.max_spp & 1));
  for (int stage = 0;; ++stage) {
    render_stage(stage);
    estimate();
    if (settings_.target_rel_noise <= 0.0 || stage + 1 >= kMaxStages) break;
    // per-sample relative σ of each pixel (worst band), then its 3×3 maximum
    std::vector<double> w(static_cast<size_t>(npix), 0.0), ws(static_cast<size_t>(npix), 0.0);
    for (int p = 0; p < npix; ++p)
      for (int b = 0; b < nb; ++b) {
        const double ib = result.bands[static_cast<size_t>(b)].intensity_m2;
        if (!(ib > 0.0)) continue;
        double m, v;
        pixel_stats(p, b, m, v);
        w[static_cast<size_t>(p)] = std::max(w[static_cast<size_t>(p)], std::sqrt(v * n_pix[static_cast<size_t>(p)]) / ib);
      }
    double wsum = 0.0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        double m = 0.0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx >= 0 && xx < W && yy >= 0 && yy < H) m = std::max(m, w[static_cast<size_t>(yy * W + xx)]);
          }
        ws[static_cast<size_t>(y * W + x)] = m;
        wsum += m;
      }
    if (!(wsum > 0.0)) break;
    // σ_rel² = a² Σ w²/n with n ∝ w gives a² (Σw)²/N; 30% margin for the σ estimate's noise
    const double budget = 1.3 * std::pow(a_pix * wsum / settings_.target_rel_noise, 2);
    for (int p = 0; p < npix; ++p) {
      double n = std::ceil(budget * ws[static_cast<size_t>(p)] / wsum);
      n = std::min<double>(max_n, std::max(2.0, n + std::fmod(n, 2.0)));
      n_pix[static_cast<size_t>(p)] = static_cast<std::uint32_t>(n);
    }
  }

  result.spp = static_cast<int>((stage_paths + static_cast<std::uint64_t>(npix) - 1) / static_cast<std::uint64_t>(npix));
  result.width = W;
  result.height = H;
  result.frame_area_m2 = cam.frame_area_m2();
  for (auto r : tile_rays) result.rays += r;
  if (images) {
    images->width = W;
    images->height = H;
    images->pixel_size_m = cam.pixel_m;
    images->bands = settings_.bands;
    images->radiance.assign(static_cast<size_t>(nb), std::vector<float>(static_cast<size_t>(npix)));
    images->variance.assign(static_cast<size_t>(nb), std::vector<float>(static_cast<size_t>(npix)));
    images->samples = n_pix;
    for (int b = 0; b < nb; ++b)
      for (int p = 0; p < npix; ++p) {
        double m, v;
        pixel_stats(p, b, m, v);
        images->radiance[static_cast<size_t>(b)][static_cast<size_t>(p)] = static_cast<float>(m);
        images->variance[static_cast<size_t>(b)][static_cast<size_t>(p)] = static_cast<float>(v);
      }
  }
  result.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

std::unique_ptr<RenderEngine> make_path_tracer(const Model& model, const MaterialLibrary& materials,
                                               const RenderSettings& settings) {
  validate_render_settings(settings);
  return std::make_unique<PathTracer>(model, materials, settings);
}

}  // namespace glint::render
