// Renders against closed forms (unit distance, unit solar irradiance): Lambertian sphere
// phase law, Lambertian plate, near-mirror sphere R²/4, and a V-groove's inter-reflection
// against an independent radiosity solution computed here by patch quadrature.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <cstdio>
#include <cstdlib>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/material/ashikhmin_shirley.hpp"
#include "closed_forms.hpp"
#include "scene_builders.hpp"

using namespace glint::render;
using namespace glint::render::test;

namespace {
MaterialLibrary test_library() {
  MaterialLibrary lib;
  lib.add(Material::lambert("lambert50", 0.5));
  lib.add(Material::lambert("lambert80", 0.8));
  lib.add(Material::ashikhmin_shirley("mirror", 0.0, 1.0, 1e4, 1e4));
  lib.add(Material::ashikhmin_shirley("tape", 0.0, 1.0, 1000, 1000));  // the aluminium tape's lobe
  lib.add(Material::ashikhmin_shirley("glossy", 0.0, 0.8, 50, 50));    // glossy, not a mirror
  return lib;
}

RenderSettings settings(int spp, int res, int depth = 4) { return v_band_settings(spp, res, depth); }

double lambert_sphere(double rho, double r, double alpha) {
  return 2.0 / 3.0 * rho * r * r * (std::sin(alpha) + (M_PI - alpha) * std::cos(alpha)) / M_PI;
}
}  // namespace

TEST_CASE("Lambertian sphere follows (2/3)ρR²[sin α + (π−α)cos α]/π within 0.5%", "[render]") {
  const auto lib = test_library();
  const Model sphere = make_sphere(1.0, 5, "lambert50");
  auto s = settings(8, 96);
  s.target_rel_noise = 0.0012;  // adaptive: the 0.5% check must not be dominated by noise
  s.max_spp = 256;
  const auto engine = make_path_tracer(sphere, lib, s);
  const Pose pose = pose_model(sphere);
  for (double alpha_deg : {0.0, 30.0, 60.0, 90.0, 120.0, 150.0}) {
    const double a = alpha_deg * M_PI / 180;
    ViewGeometry view{dir_deg(40, 10), Eigen::Vector3d::Zero(), std::nullopt};
    // observer rotated by α from the Sun about an axis ⟂ to the Sun
    const Eigen::Vector3d axis = view.sun_dir_body.cross(Eigen::Vector3d::UnitZ()).normalized();
    view.obs_dir_body = Eigen::AngleAxisd(a, axis) * view.sun_dir_body;
    const RenderResult r = engine->render(pose, view, 0, nullptr);
    const double ref = lambert_sphere(0.5, 1.0, a);
    const double got = r.bands[0].intensity_m2;
    INFO("alpha=" << alpha_deg << " I=" << got << " ref=" << ref << " rel err=" << (got - ref) / ref
                  << " sigma/I=" << r.bands[0].sigma_m2 / got << " spp=" << r.spp);
    CHECK(std::abs(got - ref) <= 0.005 * ref);
    CHECK(r.bands[0].sigma_m2 <= 0.002 * ref);  // the check above is not just noise
  }
}

TEST_CASE("Lambertian plate: I = ρ A cosθ_i cosθ_o / π within 0.5%", "[render]") {
  const auto lib = test_library();
  const Model plate = make_plate(1.0, "lambert50");
  const auto engine = make_path_tracer(plate, lib, settings(16, 64));
  const Pose pose = pose_model(plate);
  for (auto [ti, to, dphi] : {std::tuple{0.0, 0.0, 0.0}, std::tuple{30.0, 60.0, 90.0}, std::tuple{70.0, 20.0, 180.0},
                              std::tuple{45.0, 80.0, 30.0}}) {
    const ViewGeometry view{dir_deg(ti, 0), dir_deg(to, dphi), std::nullopt};
    const RenderResult r = engine->render(pose, view, 3, nullptr);
    const double ref = 0.5 * 1.0 * std::cos(ti * M_PI / 180) * std::cos(to * M_PI / 180) / M_PI;
    INFO("theta_i=" << ti << " theta_o=" << to << " I=" << r.bands[0].intensity_m2 << " ref=" << ref
                     << " sigma=" << r.bands[0].sigma_m2 << " " << r.width << "x" << r.height);
    CHECK(r.bands[0].intensity_m2 == Approx(ref).epsilon(0.005));
  }
  // seen from behind, a one-sided plate is black
  const RenderResult back = engine->render(pose, {dir_deg(20, 0), dir_deg(150, 0), std::nullopt}, 0, nullptr);
  CHECK(back.bands[0].intensity_m2 == 0.0);
}

TEST_CASE("near-mirror sphere: I = R²/4 within 1% for phase 20–120°", "[render]") {
  const auto lib = test_library();
  const Model sphere = make_sphere(2.0, 6, "mirror");
  // The glint is a spot ~1% of the frame wide, so this needs many samples (≈8 M paths each).
  const auto engine = make_path_tracer(sphere, lib, settings(128, 256, 1));
  const Pose pose = pose_model(sphere);
  const AshikhminShirley brdf(Spectrum(0.0f), Spectrum(1.0f), 1e4, 1e4);
  for (double alpha_deg : {20.0, 70.0, 120.0}) {
    const Eigen::Vector3d sun = dir_deg(30, 50);
    const Eigen::Vector3d axis = sun.cross(Eigen::Vector3d::UnitX()).normalized();
    const ViewGeometry view{sun, Eigen::AngleAxisd(alpha_deg * M_PI / 180, axis) * sun, std::nullopt};
    const RenderResult r = engine->render(pose, view, 1, nullptr);
    // R²/4 = 1 for R = 2, times the model's own directional albedo at the glint's incidence α/2
    // (Ashikhmin–Shirley loses ~tanθ/√n of the energy: 1.4% at θ = 60° for n = 10⁴).
    const double albedo = mirror_albedo(brdf, alpha_deg / 2 * M_PI / 180, 1e4);
    INFO("alpha=" << alpha_deg << " I=" << r.bands[0].intensity_m2 << " R²/4=1 model albedo=" << albedo
                  << " sigma=" << r.bands[0].sigma_m2);
    CHECK(r.bands[0].intensity_m2 == Approx(albedo).epsilon(0.01));
    if (alpha_deg <= 70.0) CHECK(r.bands[0].intensity_m2 == Approx(1.0).epsilon(0.01));
    CHECK(r.bands[0].sigma_m2 <= 0.005);
  }
}

namespace {
// Independent reference: radiosity on two 1×1 m Lambertian plates of a 90° groove, each cut
// into n×n patches. Inter-plate form factors by 3×3 Gauss quadrature on both patches, with
// recursive 2×2 splitting of pairs close to the crease where the kernel is near-singular.
struct Rect {
  double s0, s1, y0, y1;  // across-plate distance from the crease, and position along it [m]
};
const double kS2 = 1.0 / std::sqrt(2.0);
const Eigen::Vector3d nA(kS2, 0, kS2), nB(-kS2, 0, kS2), eA(-kS2, 0, kS2), eB(kS2, 0, kS2);

double pair_integral(const Rect& a, const Rect& b, int level) {  // ∫∫ kernel dA_a dA_b
  const double size = std::max(a.s1 - a.s0, a.y1 - a.y0);
  const Eigen::Vector3d ca = eA * 0.5 * (a.s0 + a.s1) + Eigen::Vector3d(0, 0.5 * (a.y0 + a.y1), 0);
  const Eigen::Vector3d cb = eB * 0.5 * (b.s0 + b.s1) + Eigen::Vector3d(0, 0.5 * (b.y0 + b.y1), 0);
  if ((ca - cb).norm() < 2.5 * size && level < 5) {
    double acc = 0.0;
    auto split = [](const Rect& r, int k) {
      const double sm = 0.5 * (r.s0 + r.s1), ym = 0.5 * (r.y0 + r.y1);
      return Rect{k & 1 ? sm : r.s0, k & 1 ? r.s1 : sm, k & 2 ? ym : r.y0, k & 2 ? r.y1 : ym};
    };
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) acc += pair_integral(split(a, i), split(b, j), level + 1);
    return acc;
  }
  const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const double area_a = (a.s1 - a.s0) * (a.y1 - a.y0), area_b = (b.s1 - b.s0) * (b.y1 - b.y0);
  double acc = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d p = eA * (a.s0 + (a.s1 - a.s0) * 0.5 * (1 + g[i])) +
                                Eigen::Vector3d(0, a.y0 + (a.y1 - a.y0) * 0.5 * (1 + g[j]), 0);
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          const Eigen::Vector3d q = eB * (b.s0 + (b.s1 - b.s0) * 0.5 * (1 + g[k])) +
                                    Eigen::Vector3d(0, b.y0 + (b.y1 - b.y0) * 0.5 * (1 + g[l]), 0);
          const Eigen::Vector3d r = q - p;
          const double r2 = r.squaredNorm();
          acc += gw[i] * gw[j] * gw[k] * gw[l] / 16.0 * std::max(0.0, nA.dot(r)) * std::max(0.0, -nB.dot(r)) /
                 (M_PI * r2 * r2);
        }
    }
  return acc * area_a * area_b;
}

/// Hottel's closed form for two perpendicular rectangles sharing an edge of length l, widths w
/// and h (from plate 1 of width w to plate 2 of width h).
double hottel_perpendicular(double w_, double h_, double l) {
  const double W = w_ / l, H = h_ / l, S = std::sqrt(W * W + H * H);
  const double a = (1 + W * W) * (1 + H * H) / (1 + W * W + H * H);
  const double b = W * W * (1 + W * W + H * H) / ((1 + W * W) * (W * W + H * H));
  const double c = H * H * (1 + H * H + W * W) / ((1 + H * H) * (H * H + W * W));
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - S * std::atan(1 / S) +
          0.25 * (std::log(a) + W * W * std::log(b) + H * H * std::log(c))) / (M_PI * W);
}

struct Radiosity {
  Eigen::MatrixXd F;  // F(i,j): from patch i of A to patch j of B
  int n;
};

Radiosity vgroove_form_factors(int n) {
  const int np = n * n;
  const double h = 1.0 / n;
  Radiosity r{Eigen::MatrixXd(np, np), n};
  for (int i = 0; i < np; ++i)
    for (int j = 0; j < np; ++j) {
      const Rect a{(i / n) * h, (i / n + 1) * h, (i % n) * h - 0.5, (i % n + 1) * h - 0.5};
      const Rect b{(j / n) * h, (j / n + 1) * h, (j % n) * h - 0.5, (j % n + 1) * h - 0.5};
      r.F(i, j) = pair_integral(a, b, 0) / (h * h);
    }
  return r;
}

double vgroove_intensity(const Radiosity& rad, double rho, const Eigen::Vector3d& sun, const Eigen::Vector3d& obs) {
  const int np = rad.n * rad.n;
  // B_A = ρ E_A + ρ F B_B, B_B = ρ E_B + ρ Fᵀ B_A (equal patch areas)
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(2 * np, 2 * np);
  M.block(0, np, np, np) = -rho * rad.F;
  M.block(np, 0, np, np) = -rho * rad.F.transpose();
  Eigen::VectorXd e(2 * np);
  e.head(np).setConstant(rho * std::max(0.0, nA.dot(sun)));
  e.tail(np).setConstant(rho * std::max(0.0, nB.dot(sun)));
  const Eigen::VectorXd B = M.partialPivLu().solve(e);
  const double da = 1.0 / np;
  return (B.head(np).sum() * std::max(0.0, nA.dot(obs)) + B.tail(np).sum() * std::max(0.0, nB.dot(obs))) * da / M_PI;
}
}  // namespace

TEST_CASE("V-groove inter-reflection matches a radiosity solution within 2%", "[render]") {
  const auto lib = test_library();
  const Model groove = make_vgroove(1.0, 1.0, "lambert80");
  auto s = settings(32, 64, 12);
  const auto engine = make_path_tracer(groove, lib, s);
  s.max_depth = 1;
  const auto direct_only = make_path_tracer(groove, lib, s);
  const Pose pose = pose_model(groove);
  const Radiosity rad = vgroove_form_factors(12);
  // the reference's own check: total form factor vs Hottel's closed form (0.20004)
  const double f_total = rad.F.sum() / (12 * 12);
  INFO("F_AB quadrature=" << f_total << " Hottel=" << hottel_perpendicular(1, 1, 1));
  REQUIRE(f_total == Approx(hottel_perpendicular(1, 1, 1)).epsilon(0.002));
  // Sun and observer in the groove's symmetry plane x = 0: no shadowing or occlusion.
  for (auto [beta, gamma] : {std::pair{0.0, 30.0}, std::pair{40.0, -20.0}}) {
    const Eigen::Vector3d sun(0, std::sin(beta * M_PI / 180), std::cos(beta * M_PI / 180));
    const Eigen::Vector3d obs(0, std::sin(gamma * M_PI / 180), std::cos(gamma * M_PI / 180));
    const double ref = vgroove_intensity(rad, 0.8, sun, obs);
    const double ref_direct = 0.8 * 2.0 * (sun.z() / std::sqrt(2.0)) * (obs.z() / std::sqrt(2.0)) / M_PI;
    const RenderResult r = engine->render(pose, {sun, obs, std::nullopt}, 0, nullptr);
    const RenderResult d = direct_only->render(pose, {sun, obs, std::nullopt}, 0, nullptr);
    const double got = r.bands[0].intensity_m2, got_direct = d.bands[0].intensity_m2;
    INFO("beta=" << beta << " gamma=" << gamma << " I=" << got << " radiosity=" << ref << " direct=" << got_direct
                 << " (closed form " << ref_direct << ") indirect share=" << (ref - ref_direct) / ref
                 << " indirect got=" << got - got_direct << " ref=" << ref - ref_direct);
    CHECK(got == Approx(ref).epsilon(0.02));
    CHECK(got_direct == Approx(ref_direct).epsilon(0.005));
    CHECK(got - got_direct == Approx(ref - ref_direct).epsilon(0.05));  // the multi-bounce part itself
  }
}

// Irradiance at distance D (Earth radii) on the axis of a Lambertian sphere of albedo a lit
// from straight behind the viewer: 1D quadrature over the disk (→ (2/3) a / D² for D ≫ 1).
double full_earth_irradiance(double a, double D) {
  const double tm = std::asin(1.0 / D);
  const int n = 20000;
  double acc = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / n * tm, dx = std::sin(t), dz = std::cos(t);
    const double b = dz * D, disc = b * b - (D * D - 1);
    if (disc < 0) continue;
    const double s = b - std::sqrt(disc);
    const double nz = dz * s - D;  // z of the unit normal at the hit (sphere centre at z = D)
    acc += a / M_PI * std::max(0.0, -nz) * std::cos(t) * dx * 2 * M_PI * (tm / n);
  }
  return acc;
}

TEST_CASE("Earthshine on a plate facing the full Earth matches a quadrature within 0.5%", "[render]") {
  const auto lib = test_library();
  const Model plate = make_plate(1.0, "lambert50");
  RenderSettings s = settings(8, 16, 1);
  s.earthshine = true;
  s.earth_albedo = 0.3;
  const auto engine = make_path_tracer(plate, lib, s);
  // Earth straight ahead of the plate's front (+z) at 100 Earth radii, the Sun straight behind
  // the plate: the plate's back is sunlit (absorbing), its front sees the full Earth.
  EarthshineGeometry earth{Eigen::Vector3d::UnitZ(), 100.0 * 6378137.0, 6378137.0};
  const Eigen::Vector3d obs = dir_deg(10, 0);
  const RenderResult r =
      engine->render(pose_model(plate), {-Eigen::Vector3d::UnitZ(), obs, earth}, 0, nullptr);
  const double e_earth = full_earth_irradiance(0.3, 100.0);
  CHECK(e_earth == Approx(2.0 / 3.0 * 0.3 * 1e-4).epsilon(0.01));  // the far-field limit, as a sanity check
  const double ref = 0.5 / M_PI * e_earth * 1.0 * obs.z();
  INFO("I=" << r.bands[0].intensity_m2 << " ref=" << ref << " sigma=" << r.bands[0].sigma_m2);
  CHECK(r.bands[0].intensity_m2 == Approx(ref).epsilon(0.005));
  // without Earthshine the front is dark
  s.earthshine = false;
  CHECK(make_path_tracer(plate, lib, s)
            ->render(pose_model(plate), {-Eigen::Vector3d::UnitZ(), obs, earth}, 0, nullptr)
            .bands[0]
            .intensity_m2 == 0.0);
}

// Sun → mirror → Lambertian face → observer: a mirror square A (z = 0, normal +z) and a
// Lambertian square B (x = 0, normal +x) meeting at a right angle. With the Sun at s = (sin a,
// 0, cos a) the mirror sends a parallel beam onto B's band z < cot a; seen from o = (cos b, 0,
// −sin b) (A's back hides B below z = tan b) and with paths of two interactions,
//   I = ρ/π · o_x · s_x · [(1 − tan b) + R (cot a − tan b)],
// R the mirror's directional albedo at incidence a. BRDF sampling at B finds the mirror's
// 0.6°-wide image of the Sun by chance; the continuation toward the Sun's mirror images
// (path_tracer_detail.hpp, EpochContext::mirrors) finds it on purpose, and must stay unbiased.
TEST_CASE("mirror-lit Lambertian face: the Sun's image in a mirror lights it as the closed form says", "[render]") {
  auto lib = test_library();
  const Model corner = right_angle_corner("mirror_corner", "mirror", "lambert80");  // A mirror, B Lambertian 0.8
  const double a = 60.0 * M_PI / 180, b = 15.0 * M_PI / 180;
  const Eigen::Vector3d sun(std::sin(a), 0, std::cos(a)), obs(std::cos(b), 0, -std::sin(b));
  const AshikhminShirley brdf(Spectrum(0.0f), Spectrum(1.0f), 1e4, 1e4);
  const double R = mirror_albedo(brdf, a, 1e4);
  const double ref = 0.8 / M_PI * obs.x() * sun.x() * ((1 - std::tan(b)) + R * (1 / std::tan(a) - std::tan(b)));
  const auto engine = make_path_tracer(corner, lib, settings(32, 128, 2));
  const RenderResult r = engine->render(pose_model(corner), {sun, obs, std::nullopt}, 0, nullptr);
  const double got = r.bands[0].intensity_m2, sigma = r.bands[0].sigma_m2;
  INFO("I=" << got << " ref=" << ref << " (mirror term " << 0.8 / M_PI * obs.x() * sun.x() * R * (1 / std::tan(a) - std::tan(b))
            << ") sigma=" << sigma << " rel err=" << (got - ref) / ref);
  CHECK(got == Approx(ref).epsilon(0.01));
  CHECK(sigma <= 0.006 * ref);
  // Direct light only: the geometry's part of the closed form alone.
  const auto direct = make_path_tracer(corner, lib, settings(16, 128, 1));
  const double ref1 = 0.8 / M_PI * obs.x() * sun.x() * (1 - std::tan(b));
  CHECK(direct->render(pose_model(corner), {sun, obs, std::nullopt}, 0, nullptr).bands[0].intensity_m2 ==
        Approx(ref1).epsilon(0.005));
}

// Sun → a small, distant mirror → a Lambertian floor → observer: the mirror A (0.5 m square,
// lobe exponent 1000, the aluminium tape's) hangs 10 m above the floor B (10 m square, z = 0,
// ρ = 0.8), turned so it sends the Sun (20° below B's horizon: B itself is unlit, and the
// sunlight passes outside B's edge) straight down at incidence 35°. All of the reflected
// power R(35°) · A_A · cos 35° lands on B, which shows it to an observer 50° off the vertical
// (who sees A's absorbing back, not in front of the lit patch), so with two interactions
//   I = ρ/π · o_z · R(35°) · A_A · cos 35°.
// From the floor the mirror's bounding sphere fills a 2° cap inside the Sun image's 11° cone:
// the guided directions come from that cap (mirror_guides.hpp), whose density must be right.
namespace {
struct MirrorOverFloor {
  Model scene;
  Eigen::Vector3d sun, obs;
  double cos_i, ref;
};
MirrorOverFloor mirror_over_floor() {
  MirrorOverFloor m;
  Model& scene = m.scene;
  scene.name = "mirror_over_floor";
  scene.materials = {"lambert80", "tape"};
  Part part;
  part.name = "floor_and_mirror";
  part.closed = false;
  add_quad(part, {-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}, 0);
  const double e = 20.0 * M_PI / 180;
  const Eigen::Vector3d sun(std::cos(e), 0, -std::sin(e)), down(0, 0, -1);
  m.sun = sun;
  const Eigen::Vector3d n = (sun + down).normalized(), e1(0, 1, 0), e2 = n.cross(e1);
  const Eigen::Vector3d c(0, 0, 10), u1 = 0.25 * e1, u2 = 0.25 * e2;
  const auto f = [](const Eigen::Vector3d& v) { return v.cast<float>().eval(); };
  add_quad(part, f(c - u1 - u2), f(c + u1 - u2), f(c + u1 + u2), f(c - u1 + u2), 1);  // normal e1 × e2 = n
  scene.parts.push_back(std::move(part));
  const double cos_i = n.dot(sun);
  m.obs = Eigen::Vector3d(0, std::sin(50.0 * M_PI / 180), std::cos(50.0 * M_PI / 180));
  const AshikhminShirley brdf(Spectrum(0.0f), Spectrum(1.0f), 1000, 1000);
  m.cos_i = cos_i;
  m.ref = 0.8 / M_PI * m.obs.z() * mirror_albedo(brdf, std::acos(cos_i), 1000) * 0.25 * cos_i;
  return m;
}
}  // namespace

TEST_CASE("a distant small mirror lights a floor as the closed form says", "[render][mirror]") {
  auto lib = test_library();
  const MirrorOverFloor m = mirror_over_floor();
  const Model& scene = m.scene;
  const Eigen::Vector3d &sun = m.sun, &obs = m.obs;
  const double ref = m.ref;
  REQUIRE(m.cos_i == Approx(std::cos(35.0 * M_PI / 180)));
  // the mean of 4 seeds, with its σ from theirs (over 30 seeds at spp 64: mean error +0.08%,
  // rms z 0.90)
  double sum = 0.0, var = 0.0;
  for (int seed = 1; seed <= 4; ++seed) {
    auto st = settings(128, 128, 2);
    st.seed = static_cast<std::uint64_t>(seed);
    const RenderResult r = make_path_tracer(scene, lib, st)->render(pose_model(scene), {sun, obs, std::nullopt}, 0, nullptr);
    sum += r.bands[0].intensity_m2, var += std::pow(r.bands[0].sigma_m2, 2);
  }
  const double got = sum / 4, sigma = std::sqrt(var) / 4;
  INFO("I=" << got << " ref=" << ref << " sigma=" << sigma << " rel err=" << (got - ref) / ref);
  CHECK(std::abs(got - ref) <= 4 * sigma);
  CHECK(sigma <= 0.005 * ref);
}

// The same scene, for the mirror's footprint (mirror_footprints.hpp): the mirror's beam, blurred
// by its lobe, lights a few m² of the 100 m² floor, and a share of the floor's points is drawn
// on that footprint. The estimate must stay on the closed form and each render's σ must stand
// for the scatter of independent renders. At this budget the scatter of one render is 1.9%
// with the footprint and 7.3% without it (24 seeds each); the bound below is half the latter.
TEST_CASE("the mirror's footprint on the floor: drawn on purpose, on the closed form, with honest σ", "[render][mirror]") {
  auto lib = test_library();
  const MirrorOverFloor m = mirror_over_floor();
  constexpr int kSeeds = 24;
  double sum = 0.0, sum2 = 0.0, z2 = 0.0, sigma2 = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    auto st = settings(8, 64, 2);
    st.seed = static_cast<std::uint64_t>(seed);
    const RenderResult r = make_path_tracer(m.scene, lib, st)->render(pose_model(m.scene), {m.sun, m.obs, std::nullopt}, 0, nullptr);
    const double x = r.bands[0].intensity_m2, s = r.bands[0].sigma_m2;
    sum += x, sum2 += x * x, sigma2 += s * s, z2 += std::pow((x - m.ref) / s, 2);
  }
  const double mean = sum / kSeeds, scatter = std::sqrt((sum2 - kSeeds * mean * mean) / (kSeeds - 1));
  const double sigma = std::sqrt(sigma2 / kSeeds), z_rms = std::sqrt(z2 / kSeeds);
  INFO("mean " << mean << " ref " << m.ref << " rel err " << (mean - m.ref) / m.ref << " scatter " << scatter / m.ref
             << " reported " << sigma / m.ref << " z_rms " << z_rms);
  CHECK(std::abs(mean - m.ref) <= 4 * scatter / std::sqrt(kSeeds));
  CHECK(z_rms == Approx(1.0).margin(0.5));  // 24 seeds: rms z of a true σ is within 1 ± 0.3 at 95%
  CHECK(scatter <= 0.035 * m.ref);
}

// Sun → a lit face → a mirror → observer, the other kind of footprint: the mirror M (6 m
// square, z = 0, normal +z, lobe 10⁴) is unlit (the Sun 10° below its horizon); a face G
// (0.5 m square: glossy, A–S R_s 0.8, lobe 50; or Lambertian, ρ 0.8) hangs 1 m above it,
// facing down 30° from the vertical toward the Sun, which lights it from beside M. The
// observer, 40° from the vertical, sees G's back (black, hiding a patch of M away from G's
// image) and, in M, G's front along w = o mirrored about +z. G's radiance toward M is the same
// from all of it (distant Sun and observer), so with two interactions
//   I = R_M(40°) · f_G(−w, s) (n_G · s) · A_G |n_G · w|,
// A_G |n_G · w| being G's image's projected area. The cover glass showing GOES's bus glint is
// the glossy case, the sail base showing the sunlit graphite boom the Lambertian one; the
// points drawn on G's footprint in M must keep it unbiased and cut the noise.
namespace {
struct FaceOverMirror {
  double got, sigma, ref;
};
FaceOverMirror face_over_mirror(const char* face_material) {
  auto lib = test_library();
  Model scene;
  scene.name = "face_over_mirror";
  scene.materials = {"mirror", face_material};
  Part mirror, face;
  mirror.name = "mirror";
  mirror.closed = false;
  add_quad(mirror, {-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0}, 0);
  const double deg = M_PI / 180;
  const Eigen::Vector3d n(std::sin(30 * deg), 0, -std::cos(30 * deg)), e1(0, 1, 0), e2 = n.cross(e1);
  const Eigen::Vector3d c(0, 0, 1), u1 = 0.25 * e1, u2 = 0.25 * e2;
  const auto f = [](const Eigen::Vector3d& v) { return v.cast<float>().eval(); };
  face.name = "face";
  face.closed = false;
  add_quad(face, f(c - u1 - u2), f(c + u1 - u2), f(c + u1 + u2), f(c - u1 + u2), 1);  // normal e1 × e2 = n
  scene.parts = {mirror, face};
  const Eigen::Vector3d sun(std::cos(10 * deg), 0, -std::sin(10 * deg)), obs(-std::sin(40 * deg), 0, std::cos(40 * deg));
  const Eigen::Vector3d w(-obs.x(), 0, obs.z());
  REQUIRE(n.dot(sun) > 0.0);
  REQUIRE(n.dot(obs) < 0.0);
  const AshikhminShirley m_brdf(Spectrum(0.0f), Spectrum(1.0f), 1e4, 1e4), g_brdf(Spectrum(0.0f), Spectrum(0.8f), 50, 50);
  const ShadingFrame fr = ShadingFrame::from_normal(n);
  const double f_g = std::string(face_material) == "glossy" ? g_brdf.f(fr.to_local(-w), fr.to_local(sun))[0] : 0.8 / M_PI;
  FaceOverMirror out{0.0, 0.0, mirror_albedo(m_brdf, 40 * deg, 1e4) * f_g * n.dot(sun) * 0.25 * std::abs(n.dot(w))};
  constexpr int kSeeds = 8;
  double var = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    auto st = settings(32, 128, 2);
    st.seed = static_cast<std::uint64_t>(seed);
    const RenderResult r = make_path_tracer(scene, lib, st)->render(pose_model(scene), {sun, obs, std::nullopt}, 0, nullptr);
    out.got += r.bands[0].intensity_m2 / kSeeds, var += std::pow(r.bands[0].sigma_m2, 2);
  }
  out.sigma = std::sqrt(var) / kSeeds;
  INFO("I=" << out.got << " ref=" << out.ref << " sigma=" << out.sigma << " rel err=" << (out.got - out.ref) / out.ref);
  return out;
}
}  // namespace

TEST_CASE("a glossy face seen in a mirror: its footprint keeps the closed form", "[render][mirror]") {
  const FaceOverMirror r = face_over_mirror("glossy");
  INFO("I=" << r.got << " ref=" << r.ref << " sigma=" << r.sigma << " rel err=" << (r.got - r.ref) / r.ref);
  // (+0.3%: the mirror lobe, 1.1° wide, averages f_G over its directions, which the closed
  // form leaves out; measured −0.26% ± 0.07% here, and −0.50% ± 0.66% without the footprint)
  CHECK(std::abs(r.got - r.ref) <= 4 * r.sigma + 0.003 * r.ref);
  CHECK(r.sigma <= 0.002 * r.ref);  // 0.07% with the footprint, 0.66% without it
}

TEST_CASE("a sunlit diffuse face seen in a mirror: its footprint keeps the closed form", "[render][mirror]") {
  const FaceOverMirror r = face_over_mirror("lambert80");
  INFO("I=" << r.got << " ref=" << r.ref << " sigma=" << r.sigma << " rel err=" << (r.got - r.ref) / r.ref);
  CHECK(std::abs(r.got - r.ref) <= 4 * r.sigma + 0.001 * r.ref);
  CHECK(r.sigma <= 0.002 * r.ref);  // 0.056% with the footprint, 0.40% without it (−0.04% and +0.08% off)
}
