// Raster engine throughput beside the path tracer's, on the same scenes and 2 cores:
//   - raster epochs/s at 256×256 (light-curve mode: G-buffer + shadow map + CPU shading),
//     epochs rendered in parallel as the pipeline does (one GL context per thread);
//   - path-tracer epochs/s at 1% noise (adaptive, pilot 4, resolution 64, max_depth 4), same scheduling;
//   - one debug view end to end (engine built, context warm or cold, view drawn, PNG written).
// Prints medians of 3 runs.  Usage: bench_raster [epochs=24]
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_flags.hpp"
#include "renderer/film/image_io.hpp"
#include "renderer/integrator/make_render_engine.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/raster/raster_engine.hpp"
#include "renderer/scene/model_source.hpp"

using namespace glint::render;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<ViewGeometry> views(int n) {
  std::vector<ViewGeometry> v;
  for (int k = 0; k < n; ++k) {
    const double a = 0.31 * k, b = 0.17 * k + 0.4;
    v.push_back({Eigen::Vector3d(std::cos(a), std::sin(a), 0.4).normalized(),
                 Eigen::Vector3d(std::cos(a + b), std::sin(a + b), 0.6).normalized(), std::nullopt});
  }
  return v;
}

double epochs_per_s(const RenderEngine& e, const Pose& pose, const std::vector<ViewGeometry>& v) {
  std::vector<double> runs;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = Clock::now();
    tbb::parallel_for(size_t{0}, v.size(), [&](size_t i) { e.render(pose, v[i], i, nullptr); });
    runs.push_back(static_cast<double>(v.size()) / seconds_since(t0));
  }
  std::sort(runs.begin(), runs.end());
  return runs[1];
}

}  // namespace

static int run(int argc, char** argv) {
  const int n = argc > 1 ? glint::bench::int_flag("count", argv[1]) : 24;
  const MaterialLibrary lib = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  std::printf("%-10s %22s %28s\n", "model", "raster 256² epochs/s", "pathtrace 1% noise epochs/s");
  for (const char* name : {"goes8", "boxwing", "builtin:sphere"}) {
    const Model m = resolve_model(GLINT_ASSETS_DIR, name);
    const Pose pose = pose_model(m);
    RenderSettings rs;
    rs.resolution = 256;
    const auto raster = make_render_engine("raster", m, lib, rs);
    raster->render(pose, views(1)[0], 0, nullptr);  // warm this thread's context
    RenderSettings ps;
    ps.resolution = 64;
    ps.spp = 4;
    ps.target_rel_noise = 0.01;
    ps.max_spp = 4096;
    const auto pt = make_render_engine("pathtrace", m, lib, ps);
    const auto v = views(n);
    std::printf("%-14s %18.1f %28.1f\n", name, epochs_per_s(*raster, pose, v), epochs_per_s(*pt, pose, v));
  }
  // One debug view end to end, as `glint render --view overlay` does after loading the model.
  const Model goes = resolve_model(GLINT_ASSETS_DIR, "goes8");
  std::vector<double> t;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = Clock::now();
    RenderSettings s;
    s.resolution = 512;
    const auto e = make_raster_engine(goes, lib, s);
    const RgbImage img = e->draw_view(DebugView::overlay, pose_model(goes), views(1)[0], {});
    write_png_rgb("/tmp/bench_raster_overlay.png", img.width, img.height, img.rgb);
    t.push_back(seconds_since(t0));
  }
  std::sort(t.begin(), t.end());
  std::printf("debug view (GOES 8 overlay, 512 px, warm context): %.1f ms\n", 1e3 * t[1]);
  return 0;
}

int main(int argc, char** argv) {
  return glint::bench::guarded_main(argv[0], [&] { return run(argc, argv); });
}
