// Renderer benchmark: raw Embree throughput with random incoherent rays on the scene (the
// physical limit), the integrator's paths/s and rays/s, the time to reach 1% (1σ) on the total
// V-band intensity at phase 30° (adaptive mode), and peak memory. Prints figures only.
//   bench_render [MODEL] [THREADS]   (MODEL: a model name or builtin:NAME; default goes8)
#include <sys/resource.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_flags.hpp"
#include "renderer/integrator/path_tracer.hpp"
#include "renderer/integrator/visible_regions.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/sampling/hash.hpp"
#include "renderer/scene/model_source.hpp"

using namespace glint::render;
using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
double u01(std::uint64_t i, std::uint64_t d) { return (hash_combine(i, d) >> 11) * (1.0 / 9007199254740992.0); }

// Random rays: origin uniform on the bounding sphere, direction toward a uniform point in the
// bounding box (so most rays hit, as in a path tracer); incoherent by construction.
void raw_embree(const PathTracer& pt, const Pose& pose, int threads) {
  const PosedScene ps = pt.scene().pose(pose);
  RTCBounds b;
  rtcGetSceneBounds(ps.get(), &b);
  const Eigen::Vector3d lo(b.lower_x, b.lower_y, b.lower_z), hi(b.upper_x, b.upper_y, b.upper_z);
  const Eigen::Vector3d c = 0.5 * (lo + hi);
  const double r = 0.5 * (hi - lo).norm() * 1.01;
  const std::uint64_t n = 2'000'000;
  for (int kind = 0; kind < 2; ++kind) {
    std::atomic<std::uint64_t> hits{0};
    const auto t0 = Clock::now();
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, n, 4096), [&](const tbb::blocked_range<std::uint64_t>& rg) {
      std::uint64_t h = 0;
      for (std::uint64_t i = rg.begin(); i != rg.end(); ++i) {
        const double z = 2 * u01(i, 0) - 1, phi = 2 * M_PI * u01(i, 1), s = std::sqrt(1 - z * z);
        const Eigen::Vector3d o = c + r * Eigen::Vector3d(s * std::cos(phi), s * std::sin(phi), z);
        const Eigen::Vector3d t(lo.x() + (hi.x() - lo.x()) * u01(i, 2), lo.y() + (hi.y() - lo.y()) * u01(i, 3),
                                lo.z() + (hi.z() - lo.z()) * u01(i, 4));
        const Eigen::Vector3d d = (t - o).normalized();
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh;
        rh.ray.org_x = float(o.x()), rh.ray.org_y = float(o.y()), rh.ray.org_z = float(o.z());
        rh.ray.dir_x = float(d.x()), rh.ray.dir_y = float(d.y()), rh.ray.dir_z = float(d.z());
        rh.ray.tnear = 0, rh.ray.tfar = 1e30f, rh.ray.time = 0, rh.ray.mask = ~0u, rh.ray.id = 0, rh.ray.flags = 0;
        if (kind == 0) {
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(ps.get(), &ctx, &rh);
          h += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        } else {
          rtcOccluded1(ps.get(), &ctx, &rh.ray);
          h += rh.ray.tfar < 0;
        }
      }
      hits += h;
    });
    const double dt = seconds_since(t0);
    std::printf("raw embree %-14s %d threads: %.2f Mrays/s (%.0f%% hit)\n",
                kind == 0 ? "rtcIntersect1" : "rtcOccluded1", threads, n / dt / 1e6, 100.0 * hits / n);
  }
}

ViewGeometry phase_view(double phase_deg) {
  const Eigen::Vector3d sun = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d axis = sun.cross(Eigen::Vector3d::UnitZ()).normalized();
  return {sun, Eigen::AngleAxisd(phase_deg * M_PI / 180, axis) * sun, std::nullopt};
}
}  // namespace

static int run(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "goes8";
  const int threads = argc > 2 ? glint::bench::int_flag("threads", argv[2]) : 2;
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  const auto t_load = Clock::now();
  Model model;
  try {
    model = resolve_model(GLINT_ASSETS_DIR, name, "model");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\nusage: bench_render [MODEL] [THREADS]\n", e.what());
    return 2;
  }
  const auto lib = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  size_t tris = 0;
  for (const auto& p : model.parts) tris += p.mesh.triangles.size();
  RenderSettings s;
  s.bands = {"V"};
  s.spp = 8;
  s.resolution = 128;
  s.max_depth = 4;
  const PathTracer fixed(model, lib, s);
  std::printf("model %s: %zu parts, %zu triangles; load + BVH build %.1f ms; scene memory %.2f MB\n", name.c_str(),
              model.parts.size(), tris, 1e3 * seconds_since(t_load), fixed.scene().memory_bytes() / 1e6);
  const Pose pose = pose_model(model);

  raw_embree(fixed, pose, threads);

  {  // integrator throughput at fixed spp
    const auto t0 = Clock::now();
    std::uint64_t rays = 0, paths = 0;
    int n = 0;
    while (seconds_since(t0) < 3.0) {
      const auto r = fixed.render(pose, phase_view(30), static_cast<std::uint64_t>(n++), nullptr);
      rays += r.rays;
      paths += r.bands[0].samples;
    }
    const double dt = seconds_since(t0);
    std::printf("integrator %dx%d spp %d depth %d: %.2f Mpaths/s, %.2f Mrays/s (%.2f rays/path), %.1f ms/epoch\n",
                s.resolution, s.resolution, s.spp, s.max_depth, paths / dt / 1e6, rays / dt / 1e6,
                double(rays) / paths, 1e3 * dt / n);
  }

  {  // fixed cost of an epoch: instance scene, camera fit, buffers (1 pixel, 2 samples)
    RenderSettings o = s;
    o.resolution = 1;
    o.spp = 2;
    const PathTracer tiny(model, lib, o);
    const int n = 2000;
    const auto t0 = Clock::now();
    for (int e = 0; e < n; ++e) tiny.render(pose, phase_view(30), static_cast<std::uint64_t>(e), nullptr);
    std::printf("per-epoch overhead (1 pixel, 2 samples): %.1f us\n", 1e6 * seconds_since(t0) / n);
  }

  {  // of which: the exact cut of each triangle's seen and lit pieces (visible_regions.hpp)
    const auto parts = part_triangles(model);
    const PosedScene posed = fixed.scene().pose(pose);
    const ViewGeometry v = phase_view(30);
    const int n = 200;
    size_t cut = 0, inexact = 0;
    const auto t0 = Clock::now();
    for (int e = 0; e < n; ++e) {
      const VisibleRegions r(parts, posed, v.obs_dir_body, v.sun_dir_body, 1e-4);
      if (e == 0)
        for (size_t p = 0; p < parts.size(); ++p)
          for (size_t i = 0; i < parts[p].prim.size(); ++i) {
            cut += r.triangle(static_cast<int>(p), i).count > 0;
            inexact += !r.triangle(static_cast<int>(p), i).exact;
          }
    }
    std::printf("visible-region cut (phase 30): %.1f us/epoch; %zu triangles in pieces, %zu left inexact\n",
                1e6 * seconds_since(t0) / n, cut, inexact);
  }

  // time to 1% (1σ) on the total V intensity at phase 30°, over a few resolutions
  for (auto [res, pilot] : {std::pair{32, 8}, std::pair{48, 4}, std::pair{48, 8}, std::pair{64, 2}, std::pair{64, 4},
                            std::pair{96, 2}}) {
    RenderSettings a = s;
    a.resolution = res;
    a.spp = pilot;
    a.target_rel_noise = 0.01;
    a.max_spp = 4096;
    const PathTracer adaptive(model, lib, a);
    const int epochs = 20;
    double rel = 0, rel_sum = 0, spp = 0, intensity = 0;
    const auto t0 = Clock::now();
    for (int e = 0; e < epochs; ++e) {
      const auto r = adaptive.render(pose, phase_view(30), static_cast<std::uint64_t>(e), nullptr);
      rel = std::max(rel, r.bands[0].sigma_m2 / r.bands[0].intensity_m2);
      rel_sum += r.bands[0].sigma_m2 / r.bands[0].intensity_m2;
      spp += r.spp;
      intensity += r.bands[0].intensity_m2;
    }
    const double ms = 1e3 * seconds_since(t0) / epochs;
    std::printf("time to 1%% at phase 30, res %3d pilot %d spp: %.2f ms/epoch (%.0f epochs/s), final mean spp %.0f, "
                "rel σ mean %.4f max %.4f, mean I %.5g m²\n",
                res, pilot, ms, 1e3 / ms, spp / epochs, rel_sum / epochs, rel, intensity / epochs);
  }
  // How the pipeline runs: epochs in parallel (each render also tiles; nested TBB). Pilot 4 is
  // the setting whose final σ actually averages ≤ 1 %; pilot 2 misses more rare glints.
  for (int pilot : {2, 4}) {
    RenderSettings a = s;
    a.resolution = 64;
    a.spp = pilot;
    a.target_rel_noise = 0.01;
    a.max_spp = 4096;
    const PathTracer adaptive(model, lib, a);
    const int epochs = 40;
    std::vector<double> rel(epochs);
    const auto t0 = Clock::now();
    tbb::parallel_for(0, epochs, [&](int e) {
      const auto r = adaptive.render(pose, phase_view(30), static_cast<std::uint64_t>(e), nullptr);
      rel[static_cast<size_t>(e)] = r.bands[0].sigma_m2 / r.bands[0].intensity_m2;
    });
    const double ms = 1e3 * seconds_since(t0) / epochs;
    double mean_rel = 0;
    for (double r : rel) mean_rel += r / epochs;
    std::printf("epochs in parallel (res 64, pilot %d, 1%%): %.2f ms/epoch (%.0f epochs/s), rel σ mean %.4f\n", pilot, ms,
                1e3 / ms, mean_rel);
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak resident memory: %.1f MB\n", ru.ru_maxrss / 1024.0);
  return 0;
}

int main(int argc, char** argv) {
  return glint::bench::guarded_main(argv[0], [&] { return run(argc, argv); });
}
