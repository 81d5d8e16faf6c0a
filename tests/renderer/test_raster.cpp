// The raster engine against the path tracer at max_depth 1 (direct sunlight, one bounce): the
// same BRDFs, framing, pixels and Sun disk (the raster's by a fixed quadrature), but a shadow
// map instead of shadow rays and a fixed 2×2 sub-pixel grid instead of jittered samples. The path tracer's 1σ is kept ≤ 0.25% so that the 1% (convex) and
// 3% (GOES 8, self-shadowing) tolerances measure the raster approximation, not noise.
#include <catch2/catch.hpp>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "dynamics/core/error.hpp"
#include "renderer/integrator/make_render_engine.hpp"
#include "renderer/integrator/path_tracer.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/raster/raster_engine.hpp"
#include "renderer/scene/model_source.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using glint::render::test::dir_deg;

namespace {

const MaterialLibrary& library() {
  static const MaterialLibrary lib = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  return lib;
}

RenderSettings settings(int resolution) {
  RenderSettings s;
  s.bands = {"V", "R"};
  s.resolution = resolution;
  s.seed = 7;
  s.max_depth = 1;
  s.spp = 16;
  s.target_rel_noise = 0.0025;
  s.max_spp = 16384;
  return s;
}

struct Pair {
  double raster, path, path_sigma;
};

Pair compare(const Model& m, const Pose& pose, const Eigen::Vector3d& sun, const Eigen::Vector3d& obs, int res) {
  const RenderSettings s = settings(res);
  const ViewGeometry view{sun.normalized(), obs.normalized(), std::nullopt};
  const RenderResult r = make_render_engine("raster", m, library(), s)->render(pose, view, 0, nullptr);
  // the raster shades the explicit wrinkle pattern per pixel: compare with the same wrinkles
  const RenderResult p = PathTracer(m, library(), s, WrinkleMode::explicit_field).render(pose, view, 0, nullptr);
  return {r.bands[0].intensity_m2, p.bands[0].intensity_m2, p.bands[0].sigma_m2};
}

}  // namespace

TEST_CASE("raster matches the path tracer at max_depth 1 on convex primitives within 1%", "[raster]") {
  struct Case {
    const char* name;
    Model model;
  };
  const std::vector<Case> cases{{"lambert sphere", make_sphere(1.0, 5, "lambert50")},
                                {"painted sphere", make_sphere(1.0, 5, "white_paint")},
                                {"painted cube", make_cube(1.0, "white_paint")},
                                {"lambert cube", make_cube(1.0, "lambert50")},
                                {"painted plate", make_plate(1.0, "white_paint")}};
  // (Sun, observer) pairs: phase angles 0–140°, off-axis views of faces and edges
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> views{
      {dir_deg(10, 20), dir_deg(10, 20)},  {dir_deg(0, 0), dir_deg(45, 0)},    {dir_deg(30, 40), dir_deg(60, 200)},
      {dir_deg(50, 10), dir_deg(20, 130)}, {dir_deg(70, 300), dir_deg(35, 80)}, {dir_deg(20, 100), dir_deg(80, 260)}};
  double worst = 0.0;
  for (const auto& c : cases)
    for (const auto& [sun, obs] : views) {
      const Pair p = compare(c.model, pose_model(c.model), sun, obs, 128);
      if (!(p.path > 1e-4)) continue;  // nothing lit in view
      const double rel = (p.raster - p.path) / p.path;
      worst = std::max(worst, std::abs(rel));
      INFO(c.name << " sun " << sun.transpose() << " obs " << obs.transpose() << ": raster " << p.raster << " path "
                  << p.path << " ± " << p.path_sigma);
      CHECK(std::abs(rel) < 0.01);
    }
  WARN("convex primitives: worst |raster − path| / path = " << worst);
}

TEST_CASE("raster averages narrow lobes over the Sun's disk: glossy and mirror plates within 1% of the path tracer",
          "[raster]") {
  // A flat plate has one normal, so no sub-pixel aliasing: what is left is the Sun's treatment.
  // The observer is at the mirror direction of the Sun's centre and 0.15°–0.6° off it (the
  // disk's radius is 0.27°): a point Sun overestimates the peak of a narrow lobe and
  // underestimates its flank (measured with the point Sun: mirror +16.9% at the peak, −2.1%
  // at 0.6°, solar cells +0.8%; with the disk: worst 0.54%; docs/raster.md).
  double worst = 0.0;
  for (const char* material : {"solar_cell", "aluminium_tape", "mirror"}) {
    const Model plate = make_plate(1.0, material);
    for (double off_deg : {0.0, 0.15, 0.3, 0.6}) {
      const Eigen::Vector3d sun = dir_deg(30, 0), obs = dir_deg(30 + off_deg, 180);
      const Pair p = compare(plate, pose_model(plate), sun, obs, 128);
      if (!(p.path > 1e-3)) continue;  // the mirror's far flank: nothing to compare
      const double rel = (p.raster - p.path) / p.path;
      worst = std::max(worst, std::abs(rel));
      INFO(material << " observer " << off_deg << "° off the mirror direction: raster " << p.raster << " path " << p.path
                    << " ± " << p.path_sigma);
      CHECK(std::abs(rel) < 0.01);
    }
  }
  WARN("glossy and mirror plates: worst |raster − path| / path = " << worst);
}

TEST_CASE("raster matches the path tracer at max_depth 1 on GOES 8 (self-shadowing) within 3%", "[raster]") {
  const Model m = resolve_model(GLINT_ASSETS_DIR, "goes8");
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> views{
      {Eigen::Vector3d(0.3, -0.5, 0.8), Eigen::Vector3d(0.1, -0.2, 1)},
      {dir_deg(60, 30), dir_deg(40, 100)},
      {dir_deg(100, 200), dir_deg(70, 160)},
      {dir_deg(80, 0), dir_deg(50, 60)}};
  // Not in the list: near edge-on views of the solar array (e.g. Sun (80°, 0°), observer
  // (80°, 40°)), where the lit area is a sliver narrower than a pixel and the raster's fixed
  // 2×2 sub-pixel grid aliases it (±35% at resolution 128, converging with resolution) while
  // the path tracer's jittered samples integrate it; docs/raster.md.
  double worst = 0.0;
  for (const auto& [sun, obs] : views) {
    const Pose pose = pose_model(m);
    const Pair p = compare(m, pose, sun, obs, 256);
    const double rel = (p.raster - p.path) / p.path;
    worst = std::max(worst, std::abs(rel));
    INFO("GOES 8 sun " << sun.transpose() << " obs " << obs.transpose() << ": raster " << p.raster << " path " << p.path
                       << " ± " << p.path_sigma);
    CHECK(std::abs(rel) < 0.03);
  }
  WARN("GOES 8: worst |raster − path| / path = " << worst);
  // Zero phase onto the wrinkled, glossy bus MLI (Sun = observer = (45°, 90°)): the intensity
  // is dominated by wrinkle glints a few centimetres across, which the raster's fixed 2×2
  // sub-pixel grid aliases (measured −26% at resolution 128, −9.1% at 256, +5% at 512; the path
  // tracer's jittered samples integrate them). Checked against a looser, documented bound.
  const Pair z = compare(m, pose_model(m), dir_deg(45, 90), dir_deg(45, 90), 256);
  INFO("GOES 8 zero phase: raster " << z.raster << " path " << z.path);
  WARN("GOES 8 zero phase: (raster − path) / path = " << (z.raster - z.path) / z.path);
  CHECK(std::abs(z.raster - z.path) < 0.15 * z.path);
}

TEST_CASE("raster results are identical for 1 and 2 threads and for concurrent calls", "[raster]") {
  const Model m = resolve_model(GLINT_ASSETS_DIR, "goes8");
  RenderSettings s = settings(96);
  const auto engine = make_render_engine("raster", m, library(), s);
  const Pose pose = pose_model(m);
  std::vector<ViewGeometry> views;
  for (int k = 0; k < 8; ++k) views.push_back({dir_deg(20 + 10 * k, 37 * k), dir_deg(30 + 5 * k, 90 + 20 * k), std::nullopt});
  auto run_all = [&](int threads) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
    std::vector<double> out(views.size());
    tbb::parallel_for(size_t{0}, views.size(), [&](size_t i) { out[i] = engine->render(pose, views[i], i, nullptr).bands[0].intensity_m2; });
    return out;
  };
  const std::vector<double> one = run_all(1), two = run_all(2);
  for (size_t i = 0; i < views.size(); ++i) {
    CHECK(one[i] == two[i]);  // bit for bit
    CHECK(one[i] > 0.0);
  }
}

TEST_CASE("raster engine: bad input is an InputError naming the field", "[raster][input]") {
  const Model sphere = make_sphere(1.0, 3, "lambert50");
  RenderSettings s = settings(32);
  auto where = [&](auto&& f) -> std::string {
    try {
      f();
    } catch (const glint::InputError& e) {
      return e.where();
    }
    return "no error";
  };
  CHECK(where([&] { parse_debug_view("xray"); }) == "--view");
  CHECK(where([&] { make_render_engine("raster9", sphere, library(), s); }) == "render.engine");
  RenderSettings e = s;
  e.earthshine = true;
  CHECK(where([&] { make_render_engine("raster", sphere, library(), e); }) == "earthshine");
  RenderSettings z = s;
  z.resolution = 0;
  CHECK(where([&] { make_render_engine("raster", sphere, library(), z); }) == "resolution");
  z.resolution = 1 << 20;
  CHECK(where([&] { make_render_engine("raster", sphere, library(), z); }) == "resolution");
  const auto engine = make_render_engine("raster", sphere, library(), s);
  CHECK(where([&] { engine->render(pose_model(sphere), {Eigen::Vector3d::Zero(), dir_deg(0, 0), std::nullopt}, 0, nullptr); }) ==
        "view.sun_dir_body");
  // the path tracer's own settings do not concern the raster engine (odd spp is fine here)
  RenderSettings odd = s;
  odd.spp = 3;
  CHECK_NOTHROW(make_render_engine("raster", sphere, library(), odd));
}

TEST_CASE("raster frames the same pixels as the path tracer, images top-down", "[raster]") {
  // A plate lit from +z seen from +z: the frame is fitted from the model and pose alone, so both
  // engines report the same size and area; the plate fills the frame and every pixel is lit.
  const Model plate = make_plate(1.0, "lambert50");
  RenderSettings s = settings(16);
  const ViewGeometry view{dir_deg(0, 0), dir_deg(0, 0), std::nullopt};
  FrameImages ri, pi;
  const RenderResult r = make_render_engine("raster", plate, library(), s)->render(pose_model(plate), view, 0, &ri);
  s.target_rel_noise = 0;
  const RenderResult p = make_render_engine("pathtrace", plate, library(), s)->render(pose_model(plate), view, 0, &pi);
  CHECK(r.width == p.width);
  CHECK(r.height == p.height);
  CHECK(r.frame_area_m2 == p.frame_area_m2);
  // Lambert ρ = 0.5 face-on: radiance ρ/π per unit irradiance in every pixel
  for (float v : ri.radiance[0]) CHECK(v == Approx(0.5 / M_PI).epsilon(1e-5));
  CHECK(r.bands[0].intensity_m2 == Approx(0.5 / M_PI).epsilon(1e-3));  // 1 m² × ρ/π
}

// ---- golden images of the debug views ------------------------------------------------------
// tests/golden/raster/<model>_<view>.ppm (binary PPM: no image library needed to read them).
// A pixel differs if any channel is off by more than 40; the view fails if more than 1.5% of
// the pixels differ (llvmpipe versions and text antialiasing move a few edge pixels), and then
// the rendered image and a difference image go to golden_failures/raster/.
// Regenerate: GLINT_REGENERATE_GOLDEN=1 ./build/tests/test_renderer "[raster-golden]"
namespace {

void write_ppm(const std::string& path, const RgbImage& img) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream f(path, std::ios::binary);
  f << "P6\n" << img.width << " " << img.height << "\n255\n";
  f.write(reinterpret_cast<const char*>(img.rgb.data()), static_cast<std::streamsize>(img.rgb.size()));
}

bool read_ppm(const std::string& path, RgbImage& img) {
  std::ifstream f(path, std::ios::binary);
  std::string magic;
  int maxv = 0;
  if (!(f >> magic >> img.width >> img.height >> maxv) || magic != "P6" || maxv != 255) return false;
  f.get();
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  f.read(reinterpret_cast<char*>(img.rgb.data()), static_cast<std::streamsize>(img.rgb.size()));
  return static_cast<bool>(f);
}

}  // namespace

TEST_CASE("golden images of every debug view of GOES 8 and the box-wing model", "[raster][raster-golden]") {
  const bool regenerate = std::getenv("GLINT_REGENERATE_GOLDEN") != nullptr;
  struct Shot {
    const char* model;
    Eigen::Vector3d sun, obs;
  };
  const std::vector<Shot> shots{{"goes8", Eigen::Vector3d(0.3, -0.5, 0.8), Eigen::Vector3d(0.4, -0.9, 0.3)},
                                {"boxwing", Eigen::Vector3d(0.5, 0.5, 0.7), Eigen::Vector3d(-0.2, 0.4, 1.0)}};
  for (const Shot& shot : shots) {
    const Model m = resolve_model(GLINT_ASSETS_DIR, shot.model);
    RenderSettings s;
    s.bands = {"V"};
    s.resolution = 160;
    const auto engine = make_raster_engine(m, library(), s);
    const Pose pose = pose_model(m);
    const ViewGeometry view{shot.sun.normalized(), shot.obs.normalized(), std::nullopt};
    OverlayInfo info;
    info.text = {std::string(shot.model) + " golden"};
    info.h_body = Eigen::Vector3d(0.2, 0.3, 1.0).normalized();
    for (const std::string& name : debug_view_names()) {
      const RgbImage got = engine->draw_view(parse_debug_view(name), pose, view, info);
      const std::string file = std::string(GLINT_TEST_DIR) + "/golden/raster/" + shot.model + "_" + name + ".ppm";
      if (regenerate) {
        write_ppm(file, got);
        continue;
      }
      RgbImage ref;
      INFO(file << " (regenerate: GLINT_REGENERATE_GOLDEN=1 test_renderer \"[raster-golden]\")");
      REQUIRE(read_ppm(file, ref));
      REQUIRE(ref.width == got.width);
      REQUIRE(ref.height == got.height);
      RgbImage diff = got;
      size_t bad = 0;
      for (size_t i = 0; i < got.rgb.size(); i += 3) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(got.rgb[i + c]) - int(ref.rgb[i + c])));
        bad += d > 40 ? 1 : 0;
        for (int c = 0; c < 3; ++c) diff.rgb[i + c] = static_cast<unsigned char>(std::min(255, 4 * d));
      }
      const double frac = static_cast<double>(bad) / (got.rgb.size() / 3);
      INFO(name << ": " << 100 * frac << "% of pixels differ");
      if (frac > 0.015) {
        const std::string out = "golden_failures/raster/" + std::string(shot.model) + "_" + name;
        write_ppm(out + ".got.ppm", got);
        write_ppm(out + ".diff.ppm", diff);
      }
      CHECK(frac <= 0.015);
    }
  }
}
