// Golden images: each scene of tests/golden/scenes.json is rendered with a different seed from
// its stored reference and compared statistically, never byte for byte:
//   - total intensity per band within 4σ (σ² = σ_test² + σ_ref²);
//   - 8×8-pixel blocks: z = ΔS/√(V_test + V_ref + floor²) from the stored variance images
//     (floor = 10⁻⁵ S + 10⁻⁷ of the image sum, float rounding); at most 5%
//     of the lit blocks with |z| > 3 and none with |z| > 8.
// On failure the rendered, reference and z images go to golden_failures/<scene>/ (EXR + PNG).
// GLINT_REGENERATE_GOLDEN=1 rewrites the references (reference_spp, the scene's seed).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "renderer/film/image_io.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/scene/model_source.hpp"

using namespace glint::render;
namespace fs = std::filesystem;

namespace {
struct Scene {
  std::string name, model;
  Eigen::Vector3d sun, obs;
  RenderSettings settings;
  int reference_spp;
};

// "glint": {"joint": J, "half_angle_deg": h} places Sun and observer ±h about the sun-side
// normal of joint J's child part (a mirror glint off, e.g., the solar array); else sun_dir/obs_dir.
Scene parse(const nlohmann::json& j) {
  Scene s;
  s.name = j.at("name");
  s.model = j.at("model");
  auto v = [](const nlohmann::json& a) { return Eigen::Vector3d(a[0], a[1], a[2]).normalized(); };
  if (j.contains("glint")) {
    const Model m = resolve_model(GLINT_ASSETS_DIR, s.model, "model");
    const Pose pose = pose_model(m);
    const std::string joint = j["glint"].at("joint");
    const double h = j["glint"].at("half_angle_deg").get<double>() * M_PI / 180;
    const Joint* jt = nullptr;
    for (const auto& x : m.joints)
      if (x.name == joint) jt = &x;
    REQUIRE(jt != nullptr);
    const Eigen::Vector3d n =
        (pose.body_from_part[static_cast<size_t>(jt->child_part)].linear() * jt->sun_side_normal_child).normalized();
    Eigen::Vector3d axis = n.cross(Eigen::Vector3d::UnitZ());
    if (axis.norm() < 1e-6) axis = n.cross(Eigen::Vector3d::UnitX());
    axis.normalize();
    s.sun = Eigen::AngleAxisd(h, axis) * n;
    s.obs = Eigen::AngleAxisd(-h, axis) * n;
  } else {
    s.sun = v(j.at("sun_dir"));
    s.obs = v(j.at("obs_dir"));
  }
  s.settings.bands = j.at("bands").get<std::vector<std::string>>();
  s.settings.spp = j.at("spp");
  s.settings.resolution = j.at("resolution");
  s.settings.max_depth = j.at("max_depth");
  s.settings.seed = j.at("seed");
  s.reference_spp = j.at("reference_spp");
  return s;
}

FrameImages render_scene(const Scene& sc, const MaterialLibrary& lib, int spp, std::uint64_t seed, RenderResult& r) {
  const Model model = resolve_model(GLINT_ASSETS_DIR, sc.model, "model");
  RenderSettings s = sc.settings;
  s.spp = spp;
  s.seed = seed;
  FrameImages img;
  r = make_path_tracer(model, lib, s)->render(pose_model(model), {sc.sun, sc.obs, std::nullopt}, 0, &img);
  return img;
}

void write_failure(const Scene& sc, const FrameImages& got, const FrameImages& ref, const std::vector<float>& z,
                   size_t band) {
  const fs::path dir = fs::path("golden_failures") / sc.name;
  fs::create_directories(dir);
  const std::string b = got.bands[band];
  write_exr((dir / ("rendered." + b + ".exr")).string(), got.width, got.height, got.radiance[band]);
  write_exr((dir / ("reference." + b + ".exr")).string(), ref.width, ref.height, ref.radiance[band]);
  write_exr((dir / ("z." + b + ".exr")).string(), got.width, got.height, z);
  FrameImages zf = got;
  zf.bands = {b};
  zf.radiance = {z};
  for (auto& v : zf.radiance[0]) v = std::abs(v);
  write_frame((dir / ("z." + b + ".png")).string(), zf, ImageOptions{8.0, true, false});
  FrameImages gf = got, rf = ref;
  gf.bands = rf.bands = {b};
  gf.radiance = {got.radiance[band]};
  rf.radiance = {ref.radiance[band]};
  write_frame((dir / ("rendered." + b + ".png")).string(), gf, {});
  write_frame((dir / ("reference." + b + ".png")).string(), rf, {});
  WARN("golden " << sc.name << " band " << b << ": images written to " << fs::absolute(dir).string());
}
}  // namespace

TEST_CASE("golden images match their references statistically", "[golden]") {
  const fs::path root = fs::path(GLINT_TEST_DIR) / "golden";
  std::ifstream in(root / "scenes.json");
  REQUIRE(in);
  const auto doc = nlohmann::json::parse(in);
  const auto lib = MaterialLibrary::load_directory(std::string(GLINT_ASSETS_DIR) + "/materials");
  const bool regenerate = std::getenv("GLINT_REGENERATE_GOLDEN") != nullptr;
  for (const auto& js : doc.at("scenes")) {
    const Scene sc = parse(js);
    SECTION(sc.name) {
      const fs::path dir = root / sc.name;
      if (regenerate) {
        RenderResult rr;
        const FrameImages ref = render_scene(sc, lib, sc.reference_spp, sc.settings.seed, rr);
        fs::create_directories(dir);
        nlohmann::json meta = js;
        for (size_t b = 0; b < ref.bands.size(); ++b) {
          write_exr((dir / ("reference." + ref.bands[b] + ".exr")).string(), ref.width, ref.height, ref.radiance[b]);
          write_exr((dir / ("reference." + ref.bands[b] + ".var.exr")).string(), ref.width, ref.height,
                    ref.variance[b]);
          meta["reference"][ref.bands[b]] = {{"intensity_m2", rr.bands[b].intensity_m2},
                                             {"intensity_sigma_m2", rr.bands[b].sigma_m2}};
        }
        std::ofstream(dir / "reference.json") << meta.dump(2) << "\n";
      }
      std::ifstream mj(dir / "reference.json");
      REQUIRE(mj);
      const auto meta = nlohmann::json::parse(mj);
      RenderResult r;
      const FrameImages got = render_scene(sc, lib, sc.settings.spp, sc.settings.seed + 1000, r);
      FrameImages ref = got;
      for (size_t b = 0; b < got.bands.size(); ++b) {
        int w = 0, h = 0;
        ref.radiance[b] = read_exr((dir / ("reference." + got.bands[b] + ".exr")).string(), w, h);
        ref.variance[b] = read_exr((dir / ("reference." + got.bands[b] + ".var.exr")).string(), w, h);
        REQUIRE(w == got.width);
        REQUIRE(h == got.height);
      }
      for (size_t b = 0; b < got.bands.size(); ++b) {
        const std::string band = got.bands[b];
        const double i_ref = meta.at("reference").at(band).at("intensity_m2");
        const double s_ref = meta.at("reference").at(band).at("intensity_sigma_m2");
        const double tol = 4.0 * std::hypot(r.bands[b].sigma_m2, s_ref) + 1e-12;
        // block z-scores
        const int B = 8, W = got.width, H = got.height;
        std::vector<float> zimg(got.radiance[b].size(), 0.0f);
        double image_sum = 0.0;
        for (float v : ref.radiance[b]) image_sum += v;
        int lit = 0, over3 = 0;
        double zmax = 0.0;
        for (int by = 0; by < H; by += B)
          for (int bx = 0; bx < W; bx += B) {
            double st = 0, sr = 0, vt = 0, vr = 0;
            for (int y = by; y < std::min(H, by + B); ++y)
              for (int x = bx; x < std::min(W, bx + B); ++x) {
                const size_t p = static_cast<size_t>(y) * W + x;
                st += got.radiance[b][p], sr += ref.radiance[b][p];
                vt += got.variance[b][p], vr += ref.variance[b][p];
              }
            // a variance floor at float rounding: noiseless blocks (uniformly lit faces) and far
            // lobe tails whose float variance underflows
            const double floor = 1e-5 * std::max(std::abs(st), std::abs(sr)) + 1e-7 * std::abs(image_sum);
            const double var = vt + vr + floor * floor;
            const double z = var > 0.0 ? (st - sr) / std::sqrt(var) : 0.0;
            if (st != 0.0 || sr != 0.0) {
              ++lit;
              over3 += std::abs(z) > 3.0;
              if (std::abs(z) > zmax && std::getenv("GLINT_GOLDEN_DEBUG"))
                std::fprintf(stderr, "%s block %d,%d: st=%g sr=%g vt=%g vr=%g z=%g\n", sc.name.c_str(), bx, by, st, sr,
                             vt, vr, z);
              zmax = std::max(zmax, std::abs(z));
            }
            for (int y = by; y < std::min(H, by + B); ++y)
              for (int x = bx; x < std::min(W, bx + B); ++x) zimg[static_cast<size_t>(y) * W + x] = static_cast<float>(z);
          }
        const bool ok_total = std::abs(r.bands[b].intensity_m2 - i_ref) <= tol;
        const bool ok_blocks = over3 <= std::max(1, lit / 20) && zmax <= 8.0;
        INFO(sc.name << " " << band << ": I=" << r.bands[b].intensity_m2 << " ref=" << i_ref << " tol(4σ)=" << tol
                     << " lit blocks=" << lit << " |z|>3: " << over3 << " max|z|=" << zmax);
        if (!(ok_total && ok_blocks)) write_failure(sc, got, ref, zimg, b);
        CHECK(ok_total);
        CHECK(ok_blocks);
      }
    }
  }
}
