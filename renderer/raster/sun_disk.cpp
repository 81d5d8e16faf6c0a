#include "renderer/raster/sun_disk.hpp"

#include <algorithm>
#include <cmath>

#include "renderer/integrator/path_tracer.hpp"  // kSunAngularRadiusRad: the same disk as the path tracer

namespace glint::render::raster {

namespace {

constexpr double kGoldenAngle = 2.399963229728653;  // π (3 − √5)

// Unit directions of the rule around +z and their (unnormalised, equal) solid-angle weights.
std::vector<Vec3> local_points(int n) {
  if (n == 1) return {Vec3::UnitZ()};
  const double cos_a = std::cos(kSunAngularRadiusRad);
  std::vector<Vec3> pts;
  pts.reserve(static_cast<size_t>(n));
  // Pairs of opposite points (φ, φ + π): the rule is centrally symmetric, so it integrates
  // any linear variation across the disk exactly and its centroid is the Sun's centre.
  const int pairs = (n + 1) / 2;
  for (int k = 0; k < pairs; ++k) {
    const double cos_d = 1.0 - (k + 0.5) / pairs * (1.0 - cos_a);  // equal solid angle per pair
    const double sin_d = std::sqrt(std::max(0.0, 1.0 - cos_d * cos_d));
    const double phi = kGoldenAngle * k;
    pts.emplace_back(sin_d * std::cos(phi), sin_d * std::sin(phi), cos_d);
    pts.emplace_back(-sin_d * std::cos(phi), -sin_d * std::sin(phi), cos_d);
  }
  return pts;
}

}  // namespace

SunDiskRule sun_disk_rule(const Vec3& sun, int n) {
  SunDiskRule r;
  const std::vector<Vec3> local = local_points(std::max(1, n));
  const ShadingFrame frame = ShadingFrame::from_normal(sun);
  double sum_cos = 0.0;
  for (const Vec3& p : local) sum_cos += p.z();
  for (const Vec3& p : local) {
    r.dirs.push_back(local.size() == 1 ? sun : frame.from_local(p).normalized());
    r.weights.push_back(1.0 / sum_cos);
  }
  return r;
}

namespace {

// f·cos θi (per band) averaged over the disk with `rule`, the view at `wo` (local frame).
void disk_average(const BxDF& bxdf, int n_bands, const SunDiskRule& rule, const Vec3& wo,
                  std::array<double, kMaxBands>& out) {
  out.fill(0.0);
  for (size_t k = 0; k < rule.dirs.size(); ++k) {
    const Vec3& wi = rule.dirs[k];
    if (wi.z() <= 0.0) continue;
    const Spectrum f = bxdf.f(wo, wi);
    for (int b = 0; b < n_bands; ++b) out[static_cast<size_t>(b)] += rule.weights[k] * f[b] * wi.z();
  }
}

struct Config {
  Vec3 sun, wo;
};

// The Sun at `incidence` from the normal and the observer at the Sun's mirror direction moved by
// `offset` [rad]: in the plane of incidence (changes θo: the max(cos θi, cos θo) kink moves
// off the centre) or across it (θo = θi: the kink stays on the centre).
Config config(double incidence_rad, double offset_rad, bool across) {
  const Vec3 sun(std::sin(incidence_rad), 0.0, std::cos(incidence_rad));
  if (!across) {
    const double to = incidence_rad + offset_rad;
    return {sun, Vec3(-std::sin(to), 0.0, std::cos(to))};
  }
  const Vec3 mirror(-sun.x(), 0.0, sun.z());
  // rotate the mirror direction about the normal by the azimuth that moves it by offset_rad
  const double s = std::sin(incidence_rad);
  const double dphi = s > 1e-9 ? 2.0 * std::asin(std::min(1.0, std::sin(0.5 * offset_rad) / s)) : 0.0;
  const Vec3 wo(mirror.x() * std::cos(dphi), mirror.x() * std::sin(dphi), mirror.z());
  return {sun, s > 1e-9 ? wo : Vec3(std::sin(offset_rad), 0.0, std::cos(offset_rad))};
}

double max_error(const BxDF& bxdf, int n_bands, const Config& c, int points, const std::array<double, kMaxBands>& ref,
                 const std::array<double, kMaxBands>& peak) {
  std::array<double, kMaxBands> got{};
  disk_average(bxdf, n_bands, sun_disk_rule(c.sun, points), c.wo, got);
  double e = 0.0;
  for (int b = 0; b < n_bands; ++b) {
    const auto i = static_cast<size_t>(b);
    if (peak[i] > 0.0) e = std::max(e, std::abs(got[i] - ref[i]) / peak[i]);
  }
  return e;
}

}  // namespace

DiskRuleChoice disk_rule_for(const BxDF& bxdf, int n_bands) {
  constexpr double a = kSunAngularRadiusRad;
  // mirror-direction offsets from the Sun's centre, in disk radii
  const std::vector<double> near{0.0, 0.5, 1.0, 1.5, 2.5};
  const std::vector<double> ladder{0.0, 0.5, 1.0, 1.5, 2.5, 4, 6, 10, 16, 25, 40, 60, 100, 160, 250, 400};
  std::vector<Config> configs;
  for (double incidence_deg : {0.0, 45.0, 70.0})
    for (bool across : {false, true})
      for (double o : ladder) configs.push_back(config(incidence_deg * kPi / 180.0, o * a, across));
  // The 512-point reference near the mirror direction (where the peak is, and the rule is
  // chosen); farther out the chosen rule is the reference of the cut (cheaper: engine build time).
  auto offset_of = [&](size_t c) { return ladder[c % ladder.size()]; };
  auto is_near = [&](size_t c) { return std::find(near.begin(), near.end(), offset_of(c)) != near.end(); };
  std::vector<std::array<double, kMaxBands>> ref(configs.size());
  std::array<double, kMaxBands> peak{};
  for (size_t c = 0; c < configs.size(); ++c) {
    if (!is_near(c)) continue;
    disk_average(bxdf, n_bands, sun_disk_rule(configs[c].sun, 512), configs[c].wo, ref[c]);
    for (int b = 0; b < n_bands; ++b) peak[static_cast<size_t>(b)] = std::max(peak[static_cast<size_t>(b)], ref[c][static_cast<size_t>(b)]);
  }
  DiskRuleChoice choice{kDiskRuleSizes.back(), kPi};
  for (int n : kDiskRuleSizes) {  // the smallest rule good enough near the mirror direction
    bool ok = true;
    for (size_t c = 0; c < configs.size() && ok; ++c)
      if (is_near(c)) ok = max_error(bxdf, n_bands, configs[c], n, ref[c], peak) <= kDiskRuleTolerance;
    if (ok) {
      choice.points = n;
      break;
    }
  }
  if (choice.points == 1) return {1, 0.0};
  for (size_t c = 0; c < configs.size(); ++c)
    if (!is_near(c)) disk_average(bxdf, n_bands, sun_disk_rule(configs[c].sun, choice.points), configs[c].wo, ref[c]);
  // Beyond which offset the point Sun is as good: the largest ladder offset where it is not, one step on.
  double cut = 0.0;
  for (size_t c = 0; c < configs.size(); ++c)
    if (max_error(bxdf, n_bands, configs[c], 1, ref[c], peak) > kDiskRuleTolerance) {
      const size_t k = c % ladder.size();
      cut = std::max(cut, k + 1 < ladder.size() ? ladder[k + 1] : 2.0 * ladder.back());
    }
  choice.cut_rad = std::min(kPi, cut * a);
  return choice;
}

}  // namespace glint::render::raster
