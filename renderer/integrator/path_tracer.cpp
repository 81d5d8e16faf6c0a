#include "renderer/integrator/path_tracer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "dynamics/core/error.hpp"
#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/mirror_guides.hpp"
#include "renderer/integrator/visible_regions.hpp"
#include "renderer/material/wrinkle_slopes.hpp"
#include "renderer/sampling/cone_sampler.hpp"
#include "renderer/sampling/sampler.hpp"
#include "renderer/sampling/sincos.hpp"

namespace glint::render {

namespace {

// Projected-area sampling streams (render()): each part's sampling CDF is cut into kBlocks
// strata of equal probability, and each stratum is sampled by kPairs independently scrambled
// Sobol' streams of equal length. σ comes from the pairs' differences within the strata, so
// the estimate keeps the stratification of kPairs replicates of half the samples each, with
// kBlocks degrees of freedom per part for the σ. (8 whole-part replicates, each an eighth of
// the samples, cost 3.3× in variance on the all-Lambertian GOES view 0, where the error is
// occlusion edges.)
constexpr int kBlocks = 8, kPairs = 3;
constexpr int kStreams = kBlocks * kPairs;  // streams per part; stream r samples block r / kPairs
constexpr int kChunk = 64;      // samples per parallel task of an area pass
// Statistical wrinkles: the Sun's direct light at a wrinkled point is averaged over the normals
// drawn at an 8-point Fibonacci lattice, shifted by the point's own 2D sample (Cranley–
// Patterson): each lattice point is uniform, so the average is an unbiased estimate of the
// wrinkle-averaged BRDF (wrinkle_averaged_brdf_cos), and one shadow ray serves all 8. (5, 8
// and 13 points gave the same true error on the bus glints of bench_variance, 0.05–0.3%;
// the average is most of a wrinkled path's cost.)
constexpr int kWrinkleNormals = 8, kWrinkleLatticeGen = 5;
constexpr std::uint32_t kWrinklePair = 2000;  // sample dimension pair (plus the depth)
// Russian roulette decides on the vertex after this depth (0 = the first surface), i.e. from
// the fifth vertex on: never at the default max_depth 4. Survival ∝ the path's throughput is
// wrong for a spacecraft, whose dark surfaces (graphite, ρ = 0.07) see bright glints: two
// graphite bounces left β ≈ 10⁻³, the one path in a thousand that survived carried β = 1 to
// an MLI glint, and such paths were most of the variance of bench_variance `random 2, 3, 6`
// (roulette from the third vertex: 3.5%, 23%, 0.70% true error at 16 spp over 96 seeds;
// from the fifth: 1.05%, 2.2%, 0.38%, at the same render time within the noise).
constexpr int kRouletteFromDepth = 3;
// Facet importance (ProjectedArea::set_importance): every triangle keeps at least this share
// of the part's mean guessed radiance, so shadowed or interreflection-lit facets keep samples
// (half the samples by area; 0.25 was measured worse where interreflections carry a third of
// the light, goes8 random 7 in bench_variance).
constexpr double kImportanceFloor = 1.0;
/// The stratified estimate from kStreams per-stream sums x[r · stride] (each × scale, the
/// stream's estimate of its stratum's share): the sum over strata of their pairs' means, and
/// its variance, Σ over strata of the pairs' sample variance / kPairs.
struct BlockStats {
  double mean = 0.0, var = 0.0;
};
inline BlockStats block_stats(const double* x, int stride, double scale) {
  BlockStats out;
  for (int k = 0; k < kBlocks; ++k) {
    double m = 0.0;
    for (int s = 0; s < kPairs; ++s) m += x[(k * kPairs + s) * stride];
    m /= kPairs;
    double v = 0.0;
    for (int s = 0; s < kPairs; ++s) v += (x[(k * kPairs + s) * stride] - m) * (x[(k * kPairs + s) * stride] - m);
    out.mean += scale * m;
    out.var += scale * scale * v / (static_cast<double>(kPairs) * (kPairs - 1));
  }
  return out;
}
inline double power_heuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 / (a2 + b2);
}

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

// Up to this many mirror images of the Sun guide the path's continuation (li_from_hit).
constexpr int kMaxMirrors = VertexMirrors::kMax;
// Share of continuation directions drawn toward a mirror image instead of from the BRDF.
constexpr double kMirrorGuideShare = 0.25;
// Share drawn toward a point on a lit glossy face (glint_faces.hpp).
constexpr double kGlintGuideShare = 0.25;
// Lobe exponent from which an unwrinkled Ashikhmin–Shirley surface counts as a near-mirror.
constexpr double kMirrorLobe = 500.0;

struct EpochContext {
  RTCScene scene;
  const PosedScene* posed;
  ConeSampler sun;
  double sun_radiance;  // per unit irradiance normal to the Sun
  std::optional<EarthLight> earth;
  double eps;           // [m] ray-origin offset
  int max_depth;
  // The Sun seen in each lit near-mirror face: the cone of directions (from anywhere) along
  // which a ray that meets the face is sent on to the Sun by it, and the face's extent.
  std::array<MirrorImage, kMaxMirrors> mirrors{};
  int n_mirrors = 0;
  // The lit glossy faces, sampled by area (secondary sources: their glints).
  EpochGlintFaces glints;

  struct Shares { double cones, glints; };
  /// The guided shares of the continuation from a point that can aim at the mirror images vm
  /// (the rest is BRDF sampling).
  Shares shares(const VertexMirrors& vm) const {
    return {vm.size() > 0 ? kMirrorGuideShare : 0.0, glints.size() > 0 ? kGlintGuideShare : 0.0};
  }
  // Solid-angle pdf of the continuation direction wi from x: the defensive mixture of BRDF
  // sampling (pdf_brdf), directions toward the mirror images (mirror_guides.hpp) and points on
  // the lit glossy faces. Unbiased for any lists (the BRDF part covers every direction); the
  // MIS weights against the Sun use this same pdf.
  double continuation_pdf(double pdf_brdf, const Vec3& wi, const Vec3& x, const VertexMirrors& vm) const {
    const Shares sh = shares(vm);
    double pdf = (1.0 - sh.cones - sh.glints) * pdf_brdf;
    if (sh.cones > 0.0) pdf += sh.cones * vm.pdf(wi);
    if (sh.glints > 0.0) pdf += sh.glints * glints.pdf(x, wi);
    return pdf;
  }
};

struct Interaction {
  Vec3 wo;                             // unit, toward the previous vertex
  Vec3 ng;                             // geometric normal (body frame), facing wo
  Vec3 p_off;                          // the hit point pushed off the surface along ng
  ShadingFrame frame;                  // shading frame: interpolated normal, then wrinkles
  Vec3 wo_l;                           // wo in the shading frame
  VertexMirrors mirrors;               // the Sun's mirror images worth aiming at from p_off
  const BxDF* bxdf;
  bool lobe_sample;                    // the BxDF uses the lobe-choice sample
  // Statistical wrinkles (null: none, or explicit): the field's axes around the unperturbed
  // shading normal (body frame), its rms slope, the lattice shift, the anisotropy tangent.
  const MacroRoughness* wrinkles = nullptr;
  double lobe_exponent = 0.0;
  bool isotropic = true;
  ShadingFrame wrinkle_axes;
  Sample2 wrinkle_shift{0.0, 0.0};
  Vec3 tangent;
  /// The normal of slopes (su, sv); as in the explicit field, one facing away from wo falls
  /// back to the unperturbed normal.
  Vec3 wrinkle_normal(double su, double sv) const {
    const Vec3 n = (wrinkle_axes.z - su * wrinkle_axes.x - sv * wrinkle_axes.y).normalized();
    return n.dot(wo) > 0.0 ? n : wrinkle_axes.z;
  }
};

struct AreaPass {
  std::vector<std::uint32_t> n;  // [part] samples per stream
  std::vector<double> sum;       // [part][stream][band] Σ L
  std::vector<double> sum2;      // [part][band] Σ L² over every stream
  std::uint64_t rays = 0;
  bool keep_samples = false;     // for the images: where each sample landed and what it carried
  std::vector<std::uint32_t> pixel;  // [sample]
  std::vector<float> value;          // [sample][band] L
};

}  // namespace path_tracer_detail

namespace {

using path_tracer_detail::Hit;
using path_tracer_detail::kMaxMirrors;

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

/// Whether anything lies on the ray from o along d before distance t_max (default: anywhere).
inline bool occluded(RTCScene scene, const Vec3& o, const Vec3& d,
                     float t_max = std::numeric_limits<float>::infinity()) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r = make_ray(o, d);
  r.tfar = t_max;
  rtcOccluded1(scene, &ctx, &r);
  return r.tfar < 0.0f;
}

/// Whether the observer sees body-frame point x as the first surface on its ray through the
/// orthographic frame: nothing nearer than x, less 10⁻⁵ of the frame size for coplanar faces.
/// t_out: the ray's length from the frame's origin plane to x.
inline bool seen_first(RTCScene scene, const OrthoCamera& cam, const Vec3& x, double& t_out) {
  const double tol = 1e-5 * std::max(1.0, cam.pixel_m * std::max(cam.width, cam.height));
  t_out = cam.depth_m - x.dot(cam.w);
  return !occluded(scene, x + cam.w * t_out, -cam.w, static_cast<float>(t_out - tol));
}

}  // namespace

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
    double rs = 0.0;
    if (m.kind == Material::Kind::ashikhmin_shirley)
      for (int b : bands) rs = std::max(rs, static_cast<double>(m.rs[b]));
    materials_.push_back({std::move(bxdf), m.roughness, lobe_sample, lobe, isotropic, lobe >= path_tracer_detail::kMirrorLobe && !wrinkled, rs});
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
  struct Group { int part; Eigen::Vector3d n; double half_angle, area; Eigen::AlignedBox3d box; std::vector<Eigen::Vector3d> v; };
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
        groups.push_back({static_cast<int>(p), n, half_angle, 0.0, {}, {}});
        g = groups.end() - 1;
      }
      g->half_angle = std::max(g->half_angle, half_angle), g->area += pt.area_m2[i];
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
    mirror_planes_.push_back({groups[i].part, groups[i].n, groups[i].half_angle, groups[i].area, c, r * (1.0 + 1e-6) + 1e-6});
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
    // the reflected direction's spread per axis: 2 √(1/N + σ_s²) (lobe and wrinkle slopes)
    const double rms = m.roughness ? m.roughness->rms_slope : 0.0;
    sigma.push_back(m.lobe_exponent > 0.0 ? 2.0 * std::sqrt(1.0 / m.lobe_exponent + rms * rms) : 0.0);
  }
  std::vector<std::vector<int>> material_of(triangles_.size());
  for (size_t p = 0; p < triangles_.size(); ++p)
    for (unsigned prim : triangles_[p].prim)
      material_of[p].push_back(static_cast<int>(scene_.parts()[p].triangles[prim].material));
  glint_groups_ = glint_face_groups(triangles_, material_of, glossy, specular, sigma);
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
  it.frame = ShadingFrame::from_normal_tangent(n_shade, rot.col(0));
  it.wo_l = it.frame.to_local(wo);
  it.bxdf = mat.bxdf.get();
  it.lobe_sample = mat.lobe_sample;
  return true;
}

namespace {

using path_tracer_detail::Interaction;

// Σ over the lattice of f(n(s)) cos θ_i(n(s)) · D(s)/q(s), divided by the lattice size: an
// unbiased estimate of ∫ D(s) f cos ds. The slopes s are drawn from the defensive mixture
// q = α·D + (1 − α)·G: G is the Gaussian approximation of D(s)·lobe(s), the lobe being the
// glossy peak (n·h)^N ≈ exp(−N θ²/2) around the slope s_h that turns the normal onto the
// half-vector of wo and the Sun's centre (slope width τ = (1 + |s_h|²)/√N), widened 1.5×;
// α·D keeps the weight D/q ≤ 1/α wherever the lobe approximation is poor (diffuse parts,
// grazing half-vectors). Off the specular direction, where only the tail of D lights the
// observer, drawing from D alone would hit the lobe with a few normals in a thousand.
Spectrum wrinkle_averaged_brdf_cos(const Interaction& it, const Vec3& wi, const Vec3& sun_centre,
                                   int points = kWrinkleNormals, int generator = kWrinkleLatticeGen) {
  constexpr double kAlpha = 0.15;
  const double sigma = it.wrinkles->rms_slope;
  const Vec3 h = (it.wo + sun_centre).normalized();
  const Vec3 hl = it.wrinkle_axes.to_local(h);
  double mu_u = 0.0, mu_v = 0.0, sd = sigma, alpha = 1.0;
  if (it.lobe_exponent > 0.0 && hl.z() > 0.1) {
    const double shu = -hl.x() / hl.z(), shv = -hl.y() / hl.z();
    const double tau = (1.0 + shu * shu + shv * shv) / std::sqrt(it.lobe_exponent);
    const double k = sigma * sigma / (sigma * sigma + tau * tau);
    mu_u = shu * k, mu_v = shv * k;
    sd = 1.5 * std::sqrt(k) * tau;
    alpha = kAlpha;
  }
  const double inv_sigma = 1.0 / sigma, g_norm = 1.0 / (2.0 * kPi * sd * sd);
  Spectrum sum;
  for (int m = 0; m < points; ++m) {
    double u1 = it.wrinkle_shift.x + static_cast<double>(m) / points;
    double u2 = it.wrinkle_shift.y + static_cast<double>((m * generator) % points) / points;
    u1 -= std::floor(u1), u2 -= std::floor(u2);
    double su, sv;
    if (u1 < alpha) {  // from D
      su = sigma * wrinkle_slope_quantile(u1 / alpha), sv = sigma * wrinkle_slope_quantile(u2);
    } else {           // from G (Box–Muller)
      const double r = sd * std::sqrt(-2.0 * std::log(std::max(1e-300, (u1 - alpha) / (1.0 - alpha))));
      const SinCos a = sincos_turns(u2);
      su = mu_u + r * a.c, sv = mu_v + r * a.s;
    }
    const double d = wrinkle_slope_density(su * inv_sigma) * wrinkle_slope_density(sv * inv_sigma) * inv_sigma * inv_sigma;
    if (!(d > 0.0)) continue;
    const double du = su - mu_u, dv = sv - mu_v;
    const double g = alpha < 1.0 ? g_norm * std::exp(-(du * du + dv * dv) / (2.0 * sd * sd)) : 0.0;
    const double weight = d / (alpha * d + (1.0 - alpha) * g);
    const Vec3 nm = it.wrinkle_normal(su, sv);
    const ShadingFrame fm = it.isotropic ? ShadingFrame::from_normal(nm) : ShadingFrame::from_normal_tangent(nm, it.tangent);
    const Vec3 wi_m = fm.to_local(wi);
    if (!(wi_m.z() > 0.0)) continue;
    const Spectrum f = it.bxdf->f(fm.to_local(it.wo), wi_m);
    if (f.is_black()) continue;
    sum += f * static_cast<float>(wi_m.z() * weight);
  }
  return sum * static_cast<float>(1.0 / points);
}

// A fixed stand-in for the density of BRDF sampling at a wrinkled point, marginalised over the
// field's normals: the lobe (n·h)^N about one normal, convolved with the slope law about the
// unperturbed normal n0, is close to a Gaussian in the half vector of per-axis variance
// 1/N + σ_s²; plus 5% cosine-weighted so it never vanishes. Only the MIS weights of
// wrinkled_continuation_weight use it, and they sum to one whatever it is: it sets how well
// the techniques are combined, not the mean.
double wrinkled_brdf_pdf_proxy(const Interaction& it, const Vec3& wi) {
  const Vec3& n0 = it.wrinkle_axes.z;
  const double cos_i = n0.dot(wi);
  const double diffuse = std::max(0.0, cos_i) * kInvPi;
  if (!(it.lobe_exponent > 0.0)) return diffuse;
  const Vec3 h = (it.wo + wi).normalized();
  const double var = 1.0 / it.lobe_exponent + it.wrinkles->rms_slope * it.wrinkles->rms_slope;
  const double th = std::acos(std::clamp(h.dot(n0), -1.0, 1.0));
  const double lobe = std::exp(-0.5 * th * th / var) / (2.0 * kPi * var) / (4.0 * std::max(1e-9, std::abs(it.wo.dot(h))));
  return 0.95 * lobe + 0.05 * diffuse;
}

}  // namespace

// The continuation's path-weight factor at a wrinkled point (statistical wrinkles). The
// surface's BRDF there is the field's average f̄ = E_n[f(n)] (wrinkle_averaged_brdf_cos), and
// a direction toward a mirror image or a glint face must be weighed by f̄, not by f at the
// point's one drawn normal: that f is a narrow lobe about a random normal, so a guided
// direction met it one time in hundreds with a huge weight (Sun → cover glass → bus →
// observer, docs/renderer.md). One-sample MIS with fixed weights w_t = c_t p_t / Σ c_k p_k
// (the BRDF technique's density replaced by wrinkled_brdf_pdf_proxy, which is deterministic):
// a guided direction weighs f̄ cos / Σ c_k p_k (f̄ by the 8-normal lattice); a BRDF-sampled one
// f cos · p̃ / (Σ c_k p_k · p(wi | drawn normal)). Each technique is unbiased for its w_t-share
// and the w_t sum to one, so the estimate is unbiased.
Spectrum PathTracer::wrinkled_continuation_weight(const EpochContext& ctx, const Interaction& it, const Vec3& wi_l,
                                                  const Vec3& wi, bool brdf_sampled) const {
  const double p_proxy = wrinkled_brdf_pdf_proxy(it, wi);
  const double denom = ctx.continuation_pdf(p_proxy, wi, it.p_off, it.mirrors);
  if (!(denom > 0.0)) return Spectrum();
  if (!brdf_sampled) return wrinkle_averaged_brdf_cos(it, wi, wi) * static_cast<float>(1.0 / denom);
  if (!(wi_l.z() > 0.0)) return Spectrum();
  double pdf_b = 0.0;
  const Spectrum f = it.bxdf->f_pdf(it.wo_l, wi_l, pdf_b);
  if (!(pdf_b > 0.0) || f.is_black()) return Spectrum();
  // (with no guided technique at this epoch p_proxy / denom = 1: plain BRDF sampling)
  return f * static_cast<float>(wi_l.z() * p_proxy / (denom * pdf_b));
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
  const double w = power_heuristic(ctx.sun.pdf, ctx.continuation_pdf(pdf_b, wi, it.p_off, it.mirrors));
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
                                 const PixelSampler& ps, std::uint64_t& rays) const {
  Hit h = first;
  Spectrum L, beta(1.0f);
  double prev_pdf = 0.0;
  bool have_hit = true;
  for (int depth = 0; have_hit; ++depth) {
    Interaction it;
    if (!interaction(ctx, h, org, dir, ps, kWrinklePair + static_cast<std::uint32_t>(depth), it)) break;
    const BxDF& bxdf = *it.bxdf;
    const auto base = static_cast<std::uint32_t>(1 + 3 * depth);

    // Next-event estimation: the Sun's disk, MIS-weighted against BRDF sampling; Earthshine
    // by next-event estimation only (BRDF-sampled hits on the Earth are not counted).
    L += sample_ld_sun(ctx, it, beta, ps.get2d(base), rays);
    if (ctx.earth) L += sample_ld_earth(ctx, it, beta, ps.get2d(base + 1000), rays);

    // The continuation: BRDF sampling, which finds the Sun by chance, or (a share
    // kMirrorGuideShare when a lit near-mirror face can be aimed at from here) a direction
    // toward the Sun's image in that face, so Sun → mirror → here paths are found on purpose.
    // ur.x picks the lobe, ur.y plays Russian roulette (kRouletteFromDepth on): skip it if unused
    const Sample2 ub = ps.get2d(base + 1);
    const Sample2 ur = (depth >= kRouletteFromDepth || it.lobe_sample) ? ps.get2d(base + 2) : Sample2{0.0, 0.0};
    std::optional<Vec3> wi_l;
    const auto sh = ctx.shares(it.mirrors);
    const Sample2 um = sh.cones + sh.glints > 0.0 ? ps.get2d(base + 2000) : Sample2{1.0, 0.0};
    if (um.x < sh.cones) {
      Vec3 d;
      if (!it.mirrors.sample(um.y, ub.x, ub.y, d)) break;
      wi_l = it.frame.to_local(d);
      // (at a wrinkled point other normals of the field reflect into it: see below)
      if (!it.wrinkles && !(wi_l->z() > 0.0)) break;
    } else if (um.x < sh.cones + sh.glints) {
      Vec3 d;
      if (!ctx.glints.sample(it.p_off, um.y, ub.x, ub.y, d)) break;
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
      prev_pdf = ctx.continuation_pdf(pdf_b, wi, it.p_off, it.mirrors);
      if (!(prev_pdf > 0.0) || f.is_black()) break;
      if (last) {
        ++rays;
        if (!occluded(ctx.scene, it.p_off, wi))
          L += beta * f * static_cast<float>(wi_l->z() / prev_pdf * ctx.sun_radiance * power_heuristic(prev_pdf, ctx.sun.pdf));
        break;
      }
      beta *= f * static_cast<float>(wi_l->z() / prev_pdf);
    }
    org = it.p_off;
    dir = wi;
    ++rays;
    have_hit = intersect(ctx.scene, org, dir, h);
    if (!have_hit) {
      if (!it.wrinkles && ctx.sun.contains(dir))
        L += beta * static_cast<float>(ctx.sun_radiance * power_heuristic(prev_pdf, ctx.sun.pdf));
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

void PathTracer::render_area_pass(const EpochContext& ctx, const OrthoCamera& cam, const ProjectedArea& area,
                                  const DirectControlVariate& cv, SampleKey sample_key, int pass, AreaPass& out) const {
  const int nb = n_bands_, np = area.parts();
  struct Task {
    int part, rep;
    std::uint32_t j0, j1;
    std::uint64_t first_sample;  // global index of sample j0 (images)
  };
  std::vector<Task> tasks;
  std::uint64_t n_total = 0;
  for (int p = 0; p < np; ++p)
    for (int r = 0; r < kStreams; ++r) {
      const std::uint32_t n = out.n[static_cast<size_t>(p)];
      for (std::uint32_t j = 0; j < n; j += kChunk) tasks.push_back({p, r, j, std::min(n, j + kChunk), n_total + j});
      n_total += n;
    }
  if (out.keep_samples) {
    out.pixel.assign(n_total, 0);
    out.value.assign(n_total * static_cast<std::uint64_t>(nb), 0.0f);
  }
  std::vector<double> task_sum(tasks.size() * static_cast<size_t>(nb) * 2, 0.0);  // [task][band][Σ, Σ²]
  std::vector<std::uint64_t> task_rays(tasks.size(), 0);
  const Vec3 dir = -cam.w;
  // tiny streams (a few samples each, at small budgets) go to the threads in groups
  const size_t grain = std::max<size_t>(1, static_cast<size_t>(kChunk / std::max<std::uint64_t>(1, n_total / std::max<size_t>(1, tasks.size()))));
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tasks.size(), grain), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t ti = range.begin(); ti != range.end(); ++ti) {
      const Task& t = tasks[ti];
      const std::uint64_t stream = static_cast<std::uint64_t>(t.part) * kStreams + static_cast<std::uint64_t>(t.rep);
      const double block = static_cast<double>(t.rep / kPairs);
      const std::uint64_t key =
          hash_combine(PixelSampler::pixel_key(settings_.seed, sample_key, stream), static_cast<std::uint64_t>(pass));
      double* acc = &task_sum[ti * static_cast<size_t>(nb) * 2];
      const bool control = cv.active(t.part);
      std::uint64_t rays = 0;
      for (std::uint32_t j = t.j0; j < t.j1; ++j) {
        const PixelSampler ps(key, j);
        const Sample2 u = ps.get2d(0);
        const ProjectedArea::Point pt = area.sample(t.part, (block + u.x) * (1.0 / kBlocks), u.y);
        // The sample counts only if its point is the first surface the observer sees there:
        // nothing nearer than it (less a tolerance for coplanar faces). Then the point itself
        // is the first hit, and an occlusion query (any hit, early out) does. On an exactly
        // cut triangle the point lies on a seen piece already, and the query is left out (what
        // it would still find: the float rounding of the cut's edges, ~1e-7 of the area).
        double t_expect = cam.depth_m - pt.x_body.dot(cam.w);
        bool seen = true;
        if (!pt.seen) seen = seen_first(ctx.scene, cam, pt.x_body, t_expect), ++rays;
        const Vec3 org = pt.x_body + cam.w * t_expect;
        Spectrum L;
        if (seen) {
          const Hit h{t_expect, static_cast<unsigned>(t.part), pt.prim, pt.b1, pt.b2};
          L = li_from_hit(ctx, org, dir, h, ps, rays) * static_cast<float>(pt.weight);
        }
        const Spectrum c = control ? cv.at(t.part, pt) * static_cast<float>(pt.weight) : Spectrum();
        for (int b = 0; b < nb; ++b) {
          const double y = static_cast<double>(L[b]) - c[b];
          acc[2 * b] += y;
          acc[2 * b + 1] += y * y;
        }
        if (out.keep_samples) {
          const std::uint64_t k = t.first_sample + (j - t.j0);
          const double xp = (pt.x_body.dot(cam.u) - cam.u0) / cam.pixel_m, yp = (cam.v0 - pt.x_body.dot(cam.v)) / cam.pixel_m;
          const int ix = std::clamp(static_cast<int>(std::floor(xp)), 0, cam.width - 1);
          const int iy = std::clamp(static_cast<int>(std::floor(yp)), 0, cam.height - 1);
          out.pixel[k] = static_cast<std::uint32_t>(iy * cam.width + ix);
          for (int b = 0; b < nb; ++b) out.value[k * static_cast<std::uint64_t>(nb) + static_cast<std::uint64_t>(b)] = L[b];
        }
      }
      task_rays[ti] = rays;
    }
  });
  out.sum.assign(static_cast<size_t>(np) * kStreams * nb, 0.0);
  out.sum2.assign(static_cast<size_t>(np) * nb, 0.0);
  for (size_t ti = 0; ti < tasks.size(); ++ti) {  // fixed order: bit-identical for any thread count
    const Task& t = tasks[ti];
    for (int b = 0; b < nb; ++b) {
      out.sum[(static_cast<size_t>(t.part) * kStreams + static_cast<size_t>(t.rep)) * nb + b] +=
          task_sum[(ti * nb + b) * 2];
      out.sum2[static_cast<size_t>(t.part) * nb + b] += task_sum[(ti * nb + b) * 2 + 1];
    }
    out.rays += task_rays[ti];
  }
}

void PathTracer::set_facet_importance(const EpochContext& ctx, const OrthoCamera& cam, const Vec3& obs_dir,
                                      const Vec3& sun_dir, ProjectedArea& area, DirectControlVariate& cv) const {
  // L̂ of a triangle: its unshadowed direct light toward the observer, f · cos θ_i at the Sun's
  // centre for its flat normal, or the mean over its three vertex normals; wrinkled: averaged
  // over the slope law (a fixed lattice). Only a guess (sampling stays unbiased for any L̂),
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
      // the glints' light on it (its smooth term at normal incidence, times their guessed
      // irradiance), lit by the Sun or not
      double glint_guess = 0.0;
      if (ctx.glints.size() > 0) {
        const Spectrum f = mat.bxdf->f_smooth(ShadingFrame::from_normal(ng).to_local(obs_dir), Vec3(0, 0, 1));
        if (!f.is_black()) {  // (an all-specular MLI facet has none: skip the faces)
          const double e = ctx.glints.irradiance_guess(centroid(p, pt, i), ng);
          for (int b = 0; b < n_bands_; ++b) glint_guess = std::max(glint_guess, static_cast<double>(f[b]) * e);
        }
      }
      if (ng.dot(sun_dir) <= -sin_sun) {
        l_hat[static_cast<size_t>(p)][i] = glint_guess;
        continue;
      }
      const bool wrinkled = mat.roughness && mat.roughness->rms_slope > 0.0 && wrinkle_mode_ == WrinkleMode::statistical;
      auto value = [&](const Vec3& n_part) {
        Guess g;
        const Vec3 n = rot * n_part;
        if (n.dot(obs_dir) <= 0.0) return g;
        const ShadingFrame fr = ShadingFrame::from_normal_tangent(n, rot.col(0));
        const Vec3 wi = fr.to_local(sun_dir), wo = fr.to_local(obs_dir);
        Spectrum f;
        if (wi.z() > 0.0) g.smooth = mat.bxdf->f_smooth(wo, wi) * static_cast<float>(wi.z());
        if (wrinkled) {
          Interaction it;
          const ShadingFrame fp = ShadingFrame::from_normal_tangent(n_part, Vec3::UnitX());
          it.wo = obs_dir;
          it.bxdf = mat.bxdf.get();
          it.wrinkles = &*mat.roughness;
          it.lobe_exponent = mat.lobe_exponent;
          it.isotropic = mat.isotropic;
          it.wrinkle_axes = {rot * fp.x, rot * fp.y, n};
          it.wrinkle_shift = {0.1, 0.5};
          it.tangent = rot.col(0);
          f = wrinkle_averaged_brdf_cos(it, sun_dir, sun_dir, 5, 3);  // a guess: 5 normals do
        } else if (wi.z() > 0.0) {
          f = mat.bxdf->f(wo, wi) * static_cast<float>(wi.z());
        }
        for (int b = 0; b < n_bands_; ++b) g.importance = std::max(g.importance, static_cast<double>(f[b]));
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
      l_hat_i += glint_guess;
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
  {
    struct Lit { double power; Vec3 axis; const MirrorPlane* m; };
    std::vector<Lit> lit;
    for (const MirrorPlane& m : mirror_planes_) {
      const Vec3 n = posed.rotation(m.part) * m.normal_part;
      const double c = n.dot(sun_dir);
      // A ray along d meets the face and goes on to the Sun if d reflected about n is the
      // Sun's direction: d = s − 2 (s·n) n.
      if (c > 0.0) lit.push_back({m.area_m2 * c, sun_dir - 2.0 * c * n, &m});
    }
    std::stable_sort(lit.begin(), lit.end(), [](const Lit& x, const Lit& y) { return x.power > y.power; });
    for (size_t i = 0; i < lit.size() && i < static_cast<size_t>(kMaxMirrors); ++i)
      ctx.mirrors[static_cast<size_t>(ctx.n_mirrors++)] = {ConeSampler(lit[i].axis, std::cos(lit[i].m->cone_half_angle_rad)),
                                                           posed.body_from_part(lit[i].m->part) * lit[i].m->centre_part,
                                                           lit[i].m->radius_m};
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
    render_area_pass(ctx, cam, area, cv, sample_key, pass, pass_data);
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

void PathTracer::export_area_images(const AreaPass& ap, const ProjectedArea& area, const OrthoCamera& cam,
                                    FrameImages& out) const {
  // Each sample splats its share of the estimate into the pixel its point projects to; a
  // pixel's variance comes from the spread of its per-stream estimates within each stratum, as
  // the intensity's does (block_stats).
  const int nb = n_bands_, np = area.parts();
  const auto npix = static_cast<size_t>(cam.width) * cam.height;
  const double a_pix = cam.pixel_m * cam.pixel_m;
  std::vector<double> t(npix * kStreams * nb, 0.0);  // [pixel][stream][band]
  out.samples.assign(npix, 0);
  std::uint64_t k = 0;
  for (int p = 0; p < np; ++p) {
    const auto n = ap.n[static_cast<size_t>(p)];
    const double w = n > 0 ? area.area_m2(p) / n / a_pix : 0.0;  // one stream's estimate of the pixel mean, × kBlocks
    for (int r = 0; r < kStreams; ++r)
      for (std::uint32_t j = 0; j < n; ++j, ++k) {
        const std::uint32_t pix = ap.pixel[k];
        ++out.samples[pix];
        for (int b = 0; b < nb; ++b)
          t[(static_cast<size_t>(pix) * kStreams + r) * nb + b] += w * ap.value[k * static_cast<std::uint64_t>(nb) + b];
      }
  }
  out.width = cam.width;
  out.height = cam.height;
  out.pixel_size_m = cam.pixel_m;
  out.bands = settings_.bands;
  out.radiance.assign(static_cast<size_t>(nb), std::vector<float>(npix));
  out.variance.assign(static_cast<size_t>(nb), std::vector<float>(npix));
  for (int b = 0; b < nb; ++b)
    for (size_t pix = 0; pix < npix; ++pix) {
      const BlockStats st = block_stats(&t[pix * kStreams * nb + b], nb, 1.0 / kBlocks);
      out.radiance[static_cast<size_t>(b)][pix] = static_cast<float>(st.mean);
      out.variance[static_cast<size_t>(b)][pix] = static_cast<float>(st.var);
    }
}

std::unique_ptr<RenderEngine> make_path_tracer(const Model& model, const MaterialLibrary& materials,
                                               const RenderSettings& settings) {
  validate_render_settings(settings);
  return std::make_unique<PathTracer>(model, materials, settings);
}

}  // namespace glint::render
