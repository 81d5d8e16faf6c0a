// Glint's side of the Mitsuba 3 comparison (issue #12; bench/mitsuba/compare_lambert_goes.py
// runs both sides and prints them together). The scene: the GOES 8 mesh at its default pose
// with every material replaced by a Lambertian reflector of albedo 0.5, orthographic view,
// V band, depth 4 (Mitsuba max_depth 5), 2 threads.
//
//   bench_lambert_goes export DIR [--resolution R]
//       writes DIR/part_<i>.ply (body-frame triangles, vertex normals where the model has them)
//       and DIR/views.json (per view: Sun and observer directions, Glint's orthographic frame)
//   bench_lambert_goes [glint] [--seeds N] [--ref-seeds R] [--threads T] [--resolution R] [--spp a,b,..]
//                      [--depth D] [--views 0,3] [--targets t1,t2,.. [--pilot P]]
//       per view: an unbiased reference (mean of R renders at res 128 spp 256, seeds disjoint
//       from the judged ones), then per spp the true rms relative error over N seeds, the mean
//       render time and the time to a true 1% (t × (err/1%)², reference noise removed); with
//       --targets, the same for adaptive mode at each target relative σ from a P-spp pilot
//       (default 2; max_spp 4096), as the series "adaptive pilot P". JSON.
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_flags.hpp"
#include "renderer/integrator/camera.hpp"
#include "renderer/integrator/path_tracer.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/scene/model_source.hpp"

using namespace glint::render;
using V3 = Eigen::Vector3d;

namespace {

struct View {
  V3 sun, obs;
};

// Fixed views spread over phase angle (body frame, unit after normalisation).
std::vector<View> views() {
  return {{V3(0.3, -0.5, 0.8), V3(0.05, -0.09, 1)},   // phase ≈ 28°
          {V3(0.8, 0.5, 0.33), V3(0.58, 0.82, 0.04)},  // ≈ 25°
          {V3(1, 0.2, 0.1), V3(0.1, 1, 0.3)},          // ≈ 77°
          {V3(0.2, -1, 0.4), V3(0.9, 0.3, 0.5)},       // ≈ 97°
          {V3(0.68, -0.72, -0.15), V3(0.14, 0.48, 0.87)}};  // ≈ 112°
}

MaterialLibrary lambert_library(const Model& model) {
  MaterialLibrary lib;
  for (const auto& n : model.materials) lib.add(Material::lambert(n, 0.5));
  return lib;
}

std::string vec(const V3& v) {
  char b[128];
  std::snprintf(b, sizeof b, "[%.12g, %.12g, %.12g]", v.x(), v.y(), v.z());
  return b;
}

void write_ply(const std::string& path, const Mesh& mesh, const Eigen::Isometry3d& x) {
  std::ofstream out(path);
  const bool normals = !mesh.normals.empty();
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.positions.size() << "\nproperty float x\nproperty float y\n"
      << "property float z\n";
  if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
  out << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  char b[256];
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const V3 p = x * mesh.positions[i].cast<double>();
    std::snprintf(b, sizeof b, "%.9g %.9g %.9g", p.x(), p.y(), p.z());
    out << b;
    if (normals) {
      const V3 n = (x.linear() * mesh.normals[i].cast<double>()).normalized();
      std::snprintf(b, sizeof b, " %.9g %.9g %.9g", n.x(), n.y(), n.z());
      out << b;
    }
    out << '\n';
  }
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

int do_export(const std::string& dir, int resolution) {
  const Model model = resolve_model(GLINT_ASSETS_DIR, "goes8", "model");
  const Pose pose = pose_model(model);
  std::ostringstream js;
  js << "{\n  \"model\": \"goes8\", \"albedo\": 0.5, \"resolution\": " << resolution << ",\n  \"parts\": [";
  for (size_t p = 0; p < model.parts.size(); ++p) {
    const std::string name = "part_" + std::to_string(p) + ".ply";
    write_ply(dir + "/" + name, model.parts[p].mesh, pose.body_from_part[p]);
    js << (p ? ", " : "") << "{\"file\": \"" << name << "\", \"vertex_normals\": "
       << (model.parts[p].mesh.normals.empty() ? "false" : "true") << "}";
  }
  js << "],\n  \"views\": [\n";
  const auto vs = views();
  for (size_t i = 0; i < vs.size(); ++i) {
    const V3 s = vs[i].sun.normalized(), o = vs[i].obs.normalized();
    const OrthoCamera c = OrthoCamera::fit(model, pose, o, s, resolution);
    char b[256];
    std::snprintf(b, sizeof b, "\"u0\": %.12g, \"v0\": %.12g, \"pixel_m\": %.12g, \"depth_m\": %.12g, \"width\": %d, \"height\": %d",
                  c.u0, c.v0, c.pixel_m, c.depth_m, c.width, c.height);
    js << "    {\"sun_dir_body\": " << vec(s) << ", \"obs_dir_body\": " << vec(o) << ", \"phase_deg\": "
       << std::acos(std::clamp(s.dot(o), -1.0, 1.0)) * 180 / M_PI << ",\n     \"camera\": {\"u\": " << vec(c.u)
       << ", \"v\": " << vec(c.v) << ", \"w\": " << vec(c.w) << ", " << b << "}}" << (i + 1 < vs.size() ? ",\n" : "\n");
  }
  js << "  ]\n}\n";
  std::ofstream(dir + "/views.json") << js.str();
  std::printf("wrote %zu parts and %zu views to %s\n", model.parts.size(), vs.size(), dir.c_str());
  return 0;
}

struct Judged {
  int spp;
  double target;  // adaptive target relative σ, 0 for fixed spp
};

int do_glint(int seeds, int ref_seeds, int resolution, int depth, const std::set<size_t>& only_views,
             const std::vector<Judged>& judged) {
  const Model model = resolve_model(GLINT_ASSETS_DIR, "goes8", "model");
  const Pose pose = pose_model(model);
  const MaterialLibrary lib = lambert_library(model);
  RenderSettings base;
  base.bands = {"V"};
  base.max_depth = depth;
  std::printf("{\"renderer\": \"glint\", \"views\": [\n");
  const auto vs = views();
  bool first = true;
  for (size_t i = 0; i < vs.size(); ++i) {
    if (!only_views.empty() && !only_views.count(i)) continue;
    const ViewGeometry view{vs[i].sun.normalized(), vs[i].obs.normalized(), std::nullopt};
    RenderSettings rs = base;
    rs.resolution = 128, rs.spp = 256;
    const PathTracer ref_pt(model, lib, rs);
    double s1 = 0, s2 = 0;
    for (int r = 0; r < ref_seeds; ++r) {
      const double v = ref_pt.render(pose, view, static_cast<std::uint64_t>(1'000'000 + r), nullptr).bands[0].intensity_m2;
      s1 += v, s2 += v * v;
    }
    const double ref = s1 / ref_seeds;
    const double ref_rel_se = std::sqrt(std::max(0.0, s2 / ref_seeds - ref * ref) / (ref_seeds - 1)) / ref;
    std::printf("%s  {\"view\": %zu, \"reference_m2\": %.10g, \"reference_rel_se\": %.3g, \"runs\": [", first ? "" : ",\n", i,
                ref, ref_rel_se);
    first = false;
    for (size_t k = 0; k < judged.size(); ++k) {
      RenderSettings s = base;
      s.resolution = resolution, s.spp = judged[k].spp;
      if (judged[k].target > 0) s.target_rel_noise = judged[k].target, s.max_spp = 4096;
      const PathTracer pt(model, lib, s);
      double e2 = 0, t_s = 0;
      for (int j = 0; j < seeds; ++j) {
        const auto t0 = std::chrono::steady_clock::now();
        const double v = pt.render(pose, view, static_cast<std::uint64_t>(j), nullptr).bands[0].intensity_m2;
        t_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        e2 += std::pow(v / ref - 1, 2);
      }
      const double err = std::sqrt(std::max(0.0, e2 / seeds - ref_rel_se * ref_rel_se));
      const double ms = 1e3 * t_s / seeds;
      char series[64] = "";
      if (judged[k].target > 0)
        std::snprintf(series, sizeof series, "\"sampler\": \"adaptive pilot %d\", \"target\": %g, ", judged[k].spp,
                      judged[k].target);
      std::printf("%s{%s\"spp\": %d, \"true_rel_err\": %.5g, \"ms\": %.4g, \"time_to_1pct_ms\": %.4g}", k ? ", " : "",
                  series, judged[k].spp, err, ms, ms * std::pow(err / 0.01, 2));
    }
    std::printf("]}");
    std::fflush(stdout);
  }
  std::printf("\n]}\n");
  return 0;
}

}  // namespace

static int run(int argc, char** argv) {
  // no command: the Glint side with its defaults (so `glint.sh bench` runs it like any bench)
  const bool named = argc >= 2 && argv[1][0] != '-';
  const std::string cmd = named ? argv[1] : "glint";
  if (cmd != "export" && cmd != "glint") {
    std::fprintf(stderr, "usage: bench_lambert_goes export DIR [--resolution R] | glint [options]\n");
    return 2;
  }
  std::string dir;
  int i0 = named ? 2 : 1;
  if (cmd == "export") {
    if (argc < 3) return 2;
    dir = argv[2], i0 = 3;
  }
  int seeds = 24, ref_seeds = 8, threads = 2, resolution = 64, depth = 4;
  std::set<size_t> only_views;  // --views 0,3: these views only (their indices stay as in views())
  std::vector<int> spps{2, 4, 16};
  std::vector<double> targets;
  int pilot = 2;
  for (int i = i0; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string("0"); };
    if (a == "--seeds") seeds = glint::bench::int_flag(a, next());
    else if (a == "--ref-seeds") ref_seeds = glint::bench::int_flag(a, next());
    else if (a == "--threads") threads = glint::bench::int_flag(a, next());
    else if (a == "--resolution") resolution = glint::bench::int_flag(a, next());
    else if (a == "--depth") depth = glint::bench::int_flag(a, next());
    else if (a == "--views") {
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) only_views.insert(static_cast<size_t>(glint::bench::int_flag(a, t)));
    }
    else if (a == "--spp") {
      spps.clear();
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) spps.push_back(glint::bench::int_flag(a, t));
    } else if (a == "--targets") {
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) targets.push_back(glint::bench::real_flag(a, t));
    } else if (a == "--pilot") {
      pilot = glint::bench::int_flag(a, next());
    } else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  if (cmd == "export") return do_export(dir, resolution);
  std::vector<Judged> judged;
  for (int spp : spps) judged.push_back({spp, 0.0});
  for (double t : targets) judged.push_back({pilot, t});
  if (cmd == "glint") return do_glint(seeds, ref_seeds, resolution, depth, only_views, judged);
  std::fprintf(stderr, "unknown command %s\n", cmd.c_str());
  return 2;
}

int main(int argc, char** argv) {
  return glint::bench::guarded_main(argv[0], [&] { return run(argc, argv); });
}
