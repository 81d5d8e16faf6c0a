// Variance harness (issue #12): is the renderer's reported 1σ honest, and how fast does the
// *true* error fall? For a set of geometries — seeded random Sun/observer pairs over all phase
// angles on GOES 8, and the glint geometries of every model (specular reflection from the
// largest face of each part, with and without wrinkles, off-specular, grazing, high phase) —
// it renders many seeds of the judged settings and compares them with an unbiased reference:
// the mean of R fixed-spp renders at a higher resolution and spp with seeds disjoint from the
// judged ones (its standard error from their scatter). Fixed-spp Monte Carlo is unbiased
// whatever its noise, so the reference does not depend on the σ estimate or the adaptive
// allocation being judged. References are cached in a CSV (keyed by geometry and settings).
//
// Per geometry and judged mode it prints: true rms relative error (reference noise removed),
// the rms reported relative σ, their ratio (calibration: 1 is honest, > 1 under-reports),
// mean render time, and for fixed spp the time to reach a true 1% (t × (err/1%)²). Then the
// distribution over geometries. Figures only, nothing asserted.
//
//   bench_variance [--cache FILE] [--seeds N] [--ref-seeds R] [--threads T] [--only SUBSTR]
//                  [--depth D] [--random N] [--materials real|smooth|lambert] [--quick] [--csv]
//                  [--modes fixed|adaptive|both] [--wrinkles statistical|explicit]
//                  [--only-material NAME] [--geometry MODEL:sx,sy,sz:ox,oy,oz]... [--pilot SPP]
//                  [--trace-paths]
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_flags.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/integrator/path_trace.hpp"
#include "renderer/integrator/path_tracer.hpp"
#include "renderer/sampling/hash.hpp"
#include "renderer/scene/model_source.hpp"

using namespace glint::render;
using Clock = std::chrono::steady_clock;
using V3 = Eigen::Vector3d;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Geometry {
  std::string name;   // unique, also the cache key
  std::string model;  // model name for resolve_model
  std::string materials = "real";  // real | smooth (wrinkles removed) | lambert (all Lambertian 0.5)
  V3 sun, obs;        // unit, body frame
  bool goes8 = false; // counts toward the GOES 8 targets
};

struct Mode {
  std::string name;
  RenderSettings s;
  bool adaptive() const { return s.target_rel_noise > 0; }
};

double u01(std::uint64_t i, std::uint64_t d) { return (hash_combine(i, d) >> 11) * (1.0 / 9007199254740992.0); }
V3 uniform_dir(std::uint64_t i, std::uint64_t d) {
  const double z = 2 * u01(i, d) - 1, phi = 2 * M_PI * u01(i, d + 1), s = std::sqrt(1 - z * z);
  return {s * std::cos(phi), s * std::sin(phi), z};
}
double phase_deg(const Geometry& g) { return std::acos(std::clamp(g.sun.dot(g.obs), -1.0, 1.0)) / kDeg; }

bool g_trace_paths = false;  // --trace-paths: split the fixed mode's light by path class (path_trace.hpp)
std::string g_only_material;  // --only-material: every other material black (where the variance is)

MaterialLibrary library(const std::string& kind, const MaterialLibrary& real) {
  MaterialLibrary lib;
  for (const auto& n : real.names()) {
    Material m = real.get(n);
    if (!g_only_material.empty() && n != g_only_material) {
      lib.add(Material::lambert(n, 0.0));
      continue;
    }
    if (kind == "smooth") m.roughness.reset();
    if (kind == "lambert") m = Material::lambert(n, 0.5);
    lib.add(m);
  }
  return lib;
}

// Per part: the body-frame normal of its largest planar face (triangles grouped by normal).
std::vector<std::pair<std::string, V3>> largest_faces(const Model& model, const Pose& pose) {
  std::vector<std::pair<std::string, V3>> out;
  for (size_t p = 0; p < model.parts.size(); ++p) {
    const Mesh& m = model.parts[p].mesh;
    std::map<std::array<long, 3>, std::pair<double, V3>> groups;
    for (const auto& t : m.triangles) {
      const V3 a = m.positions[t[0]].cast<double>(), b = m.positions[t[1]].cast<double>(),
               c = m.positions[t[2]].cast<double>();
      const V3 cr = (b - a).cross(c - a);
      const double area = 0.5 * cr.norm();
      if (!(area > 0)) continue;
      const V3 n = cr.normalized();
      const std::array<long, 3> key{std::lround(n.x() * 200), std::lround(n.y() * 200), std::lround(n.z() * 200)};
      auto& g = groups[key];
      g.first += area;
      g.second = n;
    }
    double best = 0;
    V3 n = V3::UnitZ();
    for (const auto& [k, g] : groups)
      if (g.first > best) best = g.first, n = g.second;
    if (best > 0) out.push_back({model.parts[p].name, (pose.body_from_part[p].linear() * n).normalized()});
  }
  return out;
}

// Sun at incidence θ from n (tilted about a fixed axis ⟂ n); observer at the mirror direction,
// optionally rotated off-specular by `off_deg` in the plane of incidence.
std::pair<V3, V3> specular(const V3& n, double theta_deg, double off_deg) {
  V3 t = n.cross(V3(0.31, 0.52, 0.79).normalized());
  if (t.norm() < 1e-3) t = n.cross(V3::UnitX());
  t.normalize();
  const V3 s = Eigen::AngleAxisd(theta_deg * kDeg, t) * n;
  const V3 o = 2 * n.dot(s) * n - s;
  return {s, Eigen::AngleAxisd(off_deg * kDeg, t) * o};
}

std::vector<Geometry> geometries(const MaterialLibrary& lib, int n_random) {
  std::vector<Geometry> g;
  for (int i = 0; i < n_random; ++i) {  // random Sun/observer pairs: all phase angles
    Geometry r{"goes8 random " + std::to_string(i), "goes8", "real", uniform_dir(77, 4 * i), uniform_dir(78, 4 * i + 2), true};
    g.push_back(r);
  }
  for (const std::string model : {"goes8", "boxwing", "envisat", "rocket_stage"}) {
    const Model m = resolve_model(GLINT_ASSETS_DIR, model, "model");
    (void)lib;
    for (const auto& [part, n] : largest_faces(m, pose_model(m))) {
      const std::string base = model + " " + part;
      const bool goes = model == "goes8";
      auto add = [&](const std::string& what, double th, double off, const std::string& mats) {
        const auto [s, o] = specular(n, th, off);
        g.push_back({base + " " + what, model, mats, s, o, goes});
      };
      add("specular 30", 30, 0, "real");
      if (goes) {
        add("specular 30 smooth", 30, 0, "smooth");
        add("off-specular 3deg", 30, 3, "real");
        add("grazing 80", 80, 0, "real");
        add("high phase 150", 75, 0, "real");
      }
    }
  }
  for (int i = 0; i < 4; ++i)  // all-Lambertian GOES mesh (the Mitsuba comparison)
    g.push_back({"goes8 lambert random " + std::to_string(i), "goes8", "lambert", uniform_dir(79, 4 * i),
                 uniform_dir(80, 4 * i + 2), false});
  return g;
}

struct Ref {
  double mean = 0, rel_se = 0;
};

std::string key_of(const Geometry& g, const RenderSettings& s, int seeds, WrinkleMode w) {
  char buf[560];
  std::snprintf(buf, sizeof buf, "%s|%s|%.9f,%.9f,%.9f|%.9f,%.9f,%.9f|res%d spp%d depth%d seeds%d", g.name.c_str(),
                g.materials.c_str(), g.sun.x(), g.sun.y(), g.sun.z(), g.obs.x(), g.obs.y(), g.obs.z(), s.resolution,
                s.spp, s.max_depth, seeds);
  return std::string(buf) + (w == WrinkleMode::statistical ? "|wrinkles statistical" : "") +
         (g_only_material.empty() ? "" : "|only " + g_only_material);
}

std::map<std::string, Ref> load_cache(const std::string& path) {
  std::map<std::string, Ref> c;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto t1 = line.rfind('\t'), t0 = line.rfind('\t', t1 - 1);
    if (t0 == std::string::npos || t1 == std::string::npos) continue;
    c[line.substr(0, t0)] = {std::stod(line.substr(t0 + 1, t1 - t0 - 1)), std::stod(line.substr(t1 + 1))};
  }
  return c;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double x = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(x);
  return i + 1 < v.size() ? v[i] + (x - i) * (v[i + 1] - v[i]) : v[i];
}

}  // namespace

static int run(int argc, char** argv) {
  std::string cache_path = "variance_reference.tsv", only, force_materials;
  int seeds = 24, ref_seeds = 8, threads = 2, n_random = 12;
  bool csv = false;
  int depth = 4, pilot_spp = 16;  // the adaptive pilot: the scenario default spp
  std::string which_modes = "both";
  std::vector<std::string> custom;
  WrinkleMode wrinkles = WrinkleMode::statistical;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--cache") cache_path = next();
    else if (a == "--seeds") seeds = glint::bench::int_flag(a, next());
    else if (a == "--ref-seeds") ref_seeds = glint::bench::int_flag(a, next());
    else if (a == "--threads") threads = glint::bench::int_flag(a, next());
    else if (a == "--only") only = next();
    else if (a == "--random") n_random = glint::bench::int_flag(a, next());
    else if (a == "--materials") force_materials = next();  // real | smooth | lambert for every geometry
    else if (a == "--depth") depth = glint::bench::int_flag(a, next());
    else if (a == "--quick") seeds = 12, ref_seeds = 6, n_random = 6;
    else if (a == "--csv") csv = true;
    else if (a == "--pilot") pilot_spp = glint::bench::int_flag(a, next());  // the adaptive mode's first pass (spp)
    else if (a == "--modes") which_modes = next();  // fixed | adaptive | both
    else if (a == "--only-material") g_only_material = next();
    else if (a == "--trace-paths") g_trace_paths = true;
    else if (a == "--geometry") custom.push_back(next());  // MODEL:sx,sy,sz:ox,oy,oz (body frame), named "custom N"
    else if (a == "--wrinkles") wrinkles = next() == "explicit" ? WrinkleMode::explicit_field : WrinkleMode::statistical;
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  const auto real = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  std::map<std::string, MaterialLibrary> libs{{"real", library("real", real)},
                                              {"smooth", library("smooth", real)},
                                              {"lambert", library("lambert", real)}};
  RenderSettings base;
  base.bands = {"V"};
  base.max_depth = depth;
  RenderSettings ref_s = base;
  ref_s.resolution = 128;
  ref_s.spp = 64;
  std::vector<Mode> modes;
  {
    Mode f{"fixed spp 16 res 64", base};
    f.s.spp = 16, f.s.resolution = 64;
    if (which_modes != "adaptive") modes.push_back(f);
    Mode a{"adaptive 1% pilot " + std::to_string(pilot_spp) + " res 64", base};
    a.s.spp = pilot_spp, a.s.resolution = 64, a.s.target_rel_noise = 0.01, a.s.max_spp = 4096;
    if (which_modes != "fixed") modes.push_back(a);
  }

  auto cache = load_cache(cache_path);
  std::ofstream cache_out(cache_path, std::ios::app);
  std::map<std::string, Model> models;

  struct Row {
    std::string geometry;
    bool goes8;
    std::string materials;
    double phase, ref_rel_se;
    std::vector<double> true_rel, reported_rel, ratio, ms, t1pct_ms, t1pct_cpu_ms;
  };
  std::vector<Row> rows;
  if (!csv)
    std::printf("%-38s %6s %9s %7s | per mode: true%% rep%% ratio ms [t1%% ms, t1%% cpu-ms/threads]\n", "geometry", "phase", "I_ref m2",
                "ref se%");
  else
    std::printf("geometry,materials,sun_dir_body,obs_dir_body,phase_deg,I_ref_m2,ref_rel_se,mode,true_rel,reported_rel,ratio,ms,time_to_1pct_ms\n");
  std::vector<Geometry> all = geometries(real, n_random);
  for (size_t c = 0; c < custom.size(); ++c) {
    const std::string& spec = custom[c];
    const auto c1 = spec.find(':'), c2 = spec.find(':', c1 + 1);
    auto parse = [](const std::string& t) {
      V3 v;
      std::sscanf(t.c_str(), "%lf,%lf,%lf", &v.x(), &v.y(), &v.z());
      return V3(v.normalized());
    };
    if (c1 == std::string::npos || c2 == std::string::npos) {
      std::fprintf(stderr, "--geometry expects MODEL:sx,sy,sz:ox,oy,oz\n");
      return 2;
    }
    all.push_back({"custom " + std::to_string(c), spec.substr(0, c1), "real", parse(spec.substr(c1 + 1, c2 - c1 - 1)),
                   parse(spec.substr(c2 + 1)), spec.substr(0, c1) == "goes8"});
  }
  for (Geometry g : all) {
    if (!only.empty() && g.name.find(only) == std::string::npos) continue;
    if (!force_materials.empty()) g.materials = force_materials;
    if (!models.count(g.model)) models.emplace(g.model, resolve_model(GLINT_ASSETS_DIR, g.model, "model"));
    const Model& model = models.at(g.model);
    const Pose pose = pose_model(model);
    const ViewGeometry view{g.sun, g.obs, std::nullopt};
    const MaterialLibrary& lib = libs.at(g.materials);
    const std::string key = key_of(g, ref_s, ref_seeds, wrinkles);
    if (!cache.count(key)) {
      const PathTracer pt(model, lib, ref_s, wrinkles);
      double s1 = 0, s2 = 0;
      for (int r = 0; r < ref_seeds; ++r) {
        const double I = pt.render(pose, view, static_cast<std::uint64_t>(1'000'000 + r), nullptr).bands[0].intensity_m2;
        s1 += I, s2 += I * I;
      }
      const double mean = s1 / ref_seeds;
      const double var_mean = std::max(0.0, (s2 / ref_seeds - mean * mean)) / (ref_seeds - 1);
      const Ref ref{mean, mean > 0 ? std::sqrt(var_mean) / mean : 0.0};
      cache[key] = ref;
      char b[64];
      std::snprintf(b, sizeof b, "%.17g\t%.17g", ref.mean, ref.rel_se);
      cache_out << key << '\t' << b << '\n';
      cache_out.flush();
    }
    const Ref ref = cache.at(key);
    if (!(ref.mean > 1e-9)) {
      if (!csv) std::printf("%-38s %6.1f   (dark: I_ref = %.3g, skipped)\n", g.name.c_str(), phase_deg(g), ref.mean);
      continue;
    }
    Row row{g.name, g.goes8, g.materials, phase_deg(g), ref.rel_se, {}, {}, {}, {}, {}, {}};
    if (!csv) std::printf("%-38s %6.1f %9.4g %7.2f |", g.name.c_str(), row.phase, ref.mean, 100 * ref.rel_se);
    for (const Mode& mode : modes) {
      const PathTracer pt(model, lib, mode.s, wrinkles);
      double se2 = 0, rep2 = 0;
      const auto t0 = Clock::now();
      const std::clock_t c0 = std::clock();
      path_trace::enable(g_trace_paths && !mode.adaptive());
      for (int k = 0; k < seeds; ++k) {  // epochs 0..seeds-1: independent scrambles
        const auto r = pt.render(pose, view, static_cast<std::uint64_t>(k), nullptr);
        const double e = r.bands[0].intensity_m2 / ref.mean - 1;
        se2 += e * e;
        rep2 += std::pow(r.bands[0].sigma_m2 / ref.mean, 2);
      }
      path_trace::enable(false);
      const double ms = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count() / seeds;
      // CPU time of all threads / threads: the wall time on an otherwise idle machine if the
      // threads were busy throughout (the shared machine inflates wall-clock times several-fold)
      const double cpu_ms = 1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / seeds / threads;
      const double true_rel = std::sqrt(std::max(0.0, se2 / seeds - ref.rel_se * ref.rel_se));
      const double rep_rel = std::sqrt(rep2 / seeds);
      const double ratio = rep_rel > 0 ? true_rel / rep_rel : INFINITY;
      const double t1 = mode.adaptive() ? NAN : ms * std::pow(true_rel / 0.01, 2);
      const double t1_cpu = mode.adaptive() ? NAN : cpu_ms * std::pow(true_rel / 0.01, 2);
      row.true_rel.push_back(true_rel), row.reported_rel.push_back(rep_rel), row.ratio.push_back(ratio);
      row.ms.push_back(ms), row.t1pct_ms.push_back(t1), row.t1pct_cpu_ms.push_back(t1_cpu);
      if (csv)
        std::printf("\"%s\",%s,\"%.5f,%.5f,%.5f\",\"%.5f,%.5f,%.5f\",%.2f,%.6g,%.5f,\"%s\",%.5f,%.5f,%.4f,%.3f,%.3f\n",
                    g.name.c_str(), g.materials.c_str(), g.sun.x(), g.sun.y(), g.sun.z(), g.obs.x(), g.obs.y(), g.obs.z(),
                    row.phase, ref.mean, ref.rel_se, mode.name.c_str(), true_rel, rep_rel, ratio, ms, t1);
      else if (mode.adaptive())
        std::printf(" %6.2f %6.2f %5.2f %6.1f |", 100 * true_rel, 100 * rep_rel, ratio, ms);
      else
        std::printf(" %6.2f %6.2f %5.2f %6.1f %7.1f %7.1f |", 100 * true_rel, 100 * rep_rel, ratio, ms, t1, t1_cpu);
    }
    if (!csv) std::printf("\n");
    if (g_trace_paths) {  // where this geometry's second moment is (fixed mode, all seeds)
      path_trace::print(stdout, 8);
      path_trace::reset();
    }
    std::fflush(stdout);
    rows.push_back(std::move(row));
  }

  // Distributions over geometries. A row whose reference is itself uncertain by more than
  // kMaxRefSe cannot be judged (its "true error" is mostly the reference's): left out, counted.
  constexpr double kMaxRefSe = 0.1;
  size_t unjudged = 0;
  for (const auto& r : rows) unjudged += r.ref_rel_se > kMaxRefSe;
  std::printf("\nsummary over %zu geometries (%d seeds each, reference %d seeds at res %d spp %d; %zu more left out: "
              "reference standard error > %.0f%%):\n",
              rows.size() - unjudged, seeds, ref_seeds, ref_s.resolution, ref_s.spp, unjudged, 100 * kMaxRefSe);
  for (size_t m = 0; m < modes.size(); ++m) {
    std::vector<double> ratio, goes_true, goes_t1, lambert_t1, goes_t1_cpu, lambert_t1_cpu;
    int in_band = 0, below_third = 0;
    for (const auto& r : rows) {
      if (r.ref_rel_se > kMaxRefSe) continue;
      ratio.push_back(r.ratio[m]);
      in_band += r.ratio[m] >= 0.6 && r.ratio[m] <= 1.6;
      below_third += r.ratio[m] > 3.0;  // reported σ below a third of the true error
      if (r.materials == "lambert") lambert_t1.push_back(r.t1pct_ms[m]), lambert_t1_cpu.push_back(r.t1pct_cpu_ms[m]);
      if (r.goes8 && r.materials == "real") {
        goes_true.push_back(r.true_rel[m]);
        goes_t1.push_back(r.t1pct_ms[m]);
        goes_t1_cpu.push_back(r.t1pct_cpu_ms[m]);
      }
    }
    int reach = 0;
    for (double t : goes_true) reach += t <= 0.012;
    std::printf("  %-28s true/reported: median %.2f, 5%% %.2f, 95%% %.2f, max %.2f; in [0.6,1.6]: %d/%zu; "
                "σ < true/3: %d\n",
                modes[m].name.c_str(), quantile(ratio, 0.5), quantile(ratio, 0.05), quantile(ratio, 0.95),
                *std::max_element(ratio.begin(), ratio.end()), in_band, ratio.size(), below_third);
    if (modes[m].adaptive())
      std::printf("  %-28s GOES 8 geometries with true error <= 1.2%%: %d/%zu\n", "", reach, goes_true.size());
    else
      std::printf("  %-28s GOES 8 time to true 1%%: median %.1f ms, 90%% %.1f ms; all-Lambertian GOES: median %.1f ms\n"
                  "  %-28s from CPU time / threads: median %.2f ms, 90%% %.1f ms; all-Lambertian GOES: median %.2f ms\n",
                  "", quantile(goes_t1, 0.5), quantile(goes_t1, 0.9), quantile(lambert_t1, 0.5), "",
                  quantile(goes_t1_cpu, 0.5), quantile(goes_t1_cpu, 0.9), quantile(lambert_t1_cpu, 0.5));
  }
  return 0;
}

int main(int argc, char** argv) {
  return glint::bench::guarded_main(argv[0], [&] { return run(argc, argv); });
}
