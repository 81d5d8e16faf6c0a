#pragma once
// The path tracer's internals, shared by its translation units (path_tracer.cpp: set-up, paths
// and next-event estimation, render(); area_pass.cpp: the sampling passes and their images;
// facet_importance.cpp: the first pass's guesses and the control variate; wrinkled_shading.cpp:
// the statistical wrinkles' BRDF average). Not a public interface: include path_tracer.hpp.
#include <embree3/rtcore.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/glint_faces.hpp"
#include "renderer/integrator/mirror_guides.hpp"
#include "renderer/integrator/path_tracer.hpp"
#include "renderer/material/bxdf.hpp"
#include "renderer/material/frame.hpp"
#include "renderer/material/macro_roughness.hpp"
#include "renderer/sampling/cone_sampler.hpp"
#include "renderer/sampling/sampler.hpp"

namespace glint::render::path_tracer_detail {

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
// drawn at a 5-point Fibonacci lattice (generator 3), shifted by the point's own 2D sample
// (Cranley–Patterson): each lattice point is uniform, so the average is an unbiased estimate
// of the wrinkle-averaged BRDF (wrinkle_averaged_brdf_cos), and one shadow ray serves all 5.
// The lattice's noise shows only where the error is already small: on bench_variance's GOES 8
// rows, 32 normals instead of 8 left every row above 0.5% true error unchanged, and 5 instead
// of 8 raise the bright bus glints' error from 0.19% to 0.26% at most. The average is most of
// a wrinkled path's cost, so 5 normals reach a 1% target with 11% less CPU than 8 did
// (docs/surveys.md, session 29).
constexpr int kWrinkleNormals = 5, kWrinkleLatticeGen = 3;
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
// At a first vertex drawn on a mirror's footprint (mirror_footprints.hpp) the continuation aims
// at the mirror images with this share instead (and at the glint faces with kGlintGuideShare / 2):
// that is the light the point was drawn for.
constexpr double kFootprintMirrorShare = 0.75;
// At a first vertex drawn on the footprint of a face seen in a mirror, the continuation aims at
// that face with up to this share (and at the mirror images with kMirrorGuideShare / 2): a
// small bright source (a 0.003 m² corner of GOES's bus, glinting toward the sail base 15 m
// away) is met by the mirror's lobe a few times in ten thousand (mirror_footprint_sources.cpp).
constexpr double kFootprintSourceShare = 0.5;
// Lobe exponent from which an unwrinkled Ashikhmin–Shirley surface counts as a near-mirror.
constexpr double kMirrorLobe = 500.0;

/// What a first vertex drawn on a mirror footprint aims at (MirrorFootprints::kAim…).
struct FirstVertexAim {
  bool mirrors = false;                     // the point shows a mirror's beam
  const EpochGlintFaces* source = nullptr;  // the face a mirror shows there
  double source_share = 0.0;                // the continuation's share toward it
};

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

  /// The continuation's guided shares, and the faces its glint share aims at (null: `glints`).
  struct Shares {
    double cones, glints;
    const EpochGlintFaces* faces = nullptr;
  };
  /// The guided shares of the continuation from a point that can aim at the mirror images vm
  /// (the rest is BRDF sampling), `aim` what its footprint (if any) was drawn for. Any shares
  /// keep the estimate unbiased, as long as a vertex's continuation and its MIS weights use the
  /// same ones (Interaction::shares).
  Shares shares(const VertexMirrors& vm, const FirstVertexAim& aim = FirstVertexAim()) const {
    if (aim.source && aim.source->size() > 0 && aim.source_share > 0.0)
      return {vm.size() > 0 ? 0.5 * kMirrorGuideShare : 0.0, aim.source_share, aim.source};
    if (aim.mirrors && vm.size() > 0) return {kFootprintMirrorShare, glints.size() > 0 ? 0.5 * kGlintGuideShare : 0.0};
    return {vm.size() > 0 ? kMirrorGuideShare : 0.0, glints.size() > 0 ? kGlintGuideShare : 0.0};
  }
  const EpochGlintFaces& glint_faces(const Shares& sh) const { return sh.faces ? *sh.faces : glints; }
  // Solid-angle pdf of the continuation direction wi from x: the defensive mixture of BRDF
  // sampling (pdf_brdf), directions toward the mirror images (mirror_guides.hpp) and points on
  // the lit glossy faces (or a footprint's source). Unbiased for any lists (the BRDF part
  // covers every direction); the MIS weights against the Sun use this same pdf.
  double continuation_pdf(double pdf_brdf, const Vec3& wi, const Vec3& x, const VertexMirrors& vm, const Shares& sh) const {
    double pdf = (1.0 - sh.cones - sh.glints) * pdf_brdf;
    if (sh.cones > 0.0) pdf += sh.cones * vm.pdf(wi);
    if (sh.glints > 0.0) pdf += sh.glints * glint_faces(sh).pdf(x, wi);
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
  EpochContext::Shares shares{0.0, 0.0};  // the continuation's guided shares here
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

/// The statistical wrinkles' average BRDF × cos toward wi, over a lattice of `points` normals
/// (wrinkled_shading.cpp); sun_centre places the lattice's importance about the half-vector of
/// it.wo and sun_centre.
Spectrum wrinkle_averaged_brdf_cos(const Interaction& it, const Vec3& wi, const Vec3& sun_centre,
                                   int points = kWrinkleNormals, int generator = kWrinkleLatticeGen);
/// A fixed stand-in for the density of BRDF sampling at a wrinkled point (wrinkled_shading.cpp).
double wrinkled_brdf_pdf_proxy(const Interaction& it, const Vec3& wi);

}  // namespace glint::render::path_tracer_detail
