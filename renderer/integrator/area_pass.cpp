#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "renderer/integrator/path_trace.hpp"
#include "renderer/integrator/path_tracer_detail.hpp"

namespace glint::render {

using namespace path_tracer_detail;

void PathTracer::render_area_pass(const EpochContext& ctx, const OrthoCamera& cam, const ProjectedArea& area,
                                  const DirectControlVariate& cv, const MirrorFootprints& footprints, SampleKey sample_key,
                                  int pass, AreaPass& out) const {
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
      const double beta = footprints.share(t.part);
      std::uint64_t rays = 0;
      for (std::uint32_t j = t.j0; j < t.j1; ++j) {
        const PixelSampler ps(key, j);
        const Sample2 u = ps.get2d(0);
        const double v = (block + u.x) * (1.0 / kBlocks);
        ProjectedArea::Point pt;
        bool on_footprint = false;
        FirstVertexAim aim;
        if (!(beta > 0.0)) {
          pt = area.sample(t.part, v, u.y);
        } else {  // the mixture with the mirror footprints (mirror_footprints.hpp)
          if (v < beta) {
            unsigned tri;
            Eigen::Vector2d b;
            const int a = footprints.sample(t.part, v / beta, u.y, tri, b, &aim.source_share);
            aim.mirrors = a == MirrorFootprints::kAimMirrors;
            if (a >= 0) aim.source = &footprints.source(a);
            pt = area.point_at(t.part, tri, b);
            on_footprint = true;
          } else {
            pt = area.sample(t.part, (v - beta) / (1.0 - beta), u.y);
          }
          pt.weight = 1.0 / ((1.0 - beta) / area.base_weight(t.part, pt.tri) +
                             beta * area.area_m2(t.part) * footprints.pdf(t.part, pt.tri, pt.bary));
        }
        // The sample counts only if its point is the first surface the observer sees there:
        // nothing nearer than it (less a tolerance for coplanar faces). Then the point itself
        // is the first hit, and an occlusion query (any hit, early out) does. On an exactly
        // cut triangle the point lies on a seen piece already, and the query is left out (what
        // it would still find: the float rounding of the cut's edges, ~1e-7 of the area).
        double t_expect = cam.depth_m - pt.x_body.dot(cam.w);
        bool seen = true;
        if (pt.hidden) seen = false;
        else if (!pt.seen) seen = seen_first(ctx.scene, cam, pt.x_body, t_expect), ++rays;
        const Vec3 org = pt.x_body + cam.w * t_expect;
        Spectrum L;
        if (seen) {
          const Hit h{t_expect, static_cast<unsigned>(t.part), pt.prim, pt.b1, pt.b2};
          path_trace::begin_sample();
          if (on_footprint) path_trace::technique('f');
          L = li_from_hit(ctx, org, dir, h, ps, rays, on_footprint ? &aim : nullptr) * static_cast<float>(pt.weight);
          path_trace::end_sample(pt.weight * area.area_m2(t.part) / (static_cast<double>(out.n[static_cast<size_t>(t.part)]) * kStreams));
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

}  // namespace glint::render
