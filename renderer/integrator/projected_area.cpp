#include "renderer/integrator/projected_area.hpp"

#include "renderer/integrator/visible_regions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace glint::render {

namespace {
std::uint32_t spread_bits10(std::uint32_t x) {  // 10 bits → every third bit of 30
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}
}  // namespace

std::vector<PartTriangles> part_triangles(const Model& model) {
  std::vector<PartTriangles> out(model.parts.size());
  for (size_t p = 0; p < model.parts.size(); ++p) {
    const Mesh& m = model.parts[p].mesh;
    PartTriangles& t = out[p];
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
    for (const auto& v : m.positions) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const Eigen::Vector3f scale = (hi - lo).cwiseMax(1e-12f).cwiseInverse() * 1023.0f;
    std::vector<std::pair<std::uint32_t, unsigned>> order;
    for (unsigned i = 0; i < m.triangles.size(); ++i) {
      const auto& tri = m.triangles[i];
      const Eigen::Vector3f c = ((m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0f - lo)
                                    .cwiseProduct(scale);
      const auto q = [](float x) { return static_cast<std::uint32_t>(std::clamp(x, 0.0f, 1023.0f)); };
      order.push_back({spread_bits10(q(c.x())) | spread_bits10(q(c.y())) << 1 | spread_bits10(q(c.z())) << 2, i});
    }
    std::stable_sort(order.begin(), order.end());
    for (const auto& [code, i] : order) {
      const auto& tri = m.triangles[i];
      t.prim.push_back(i);
      const Eigen::Vector3f a = m.positions[tri[0]], e1 = m.positions[tri[1]] - a, e2 = m.positions[tri[2]] - a;
      const Eigen::Vector3f c = e1.cross(e2);
      t.p0.push_back(a);
      t.e1.push_back(e1);
      t.e2.push_back(e2);
      t.area_m2.push_back(0.5f * c.norm());
      t.normal.push_back(c.normalized());
    }
    // in front of a plane by more than 1e-5 of the part's size (a mesh written with 6 decimals
    // puts the sail's coplanar vertices 5 µm off their planes; such an occluder could hide a
    // sliver of ~1e-6 of a triangle's area, which the cut then ignores)
    const float eps = 1e-5f * (hi - lo).norm();
    t.self_occluding = false;
    for (size_t i = 0; i < t.p0.size() && !t.self_occluding; ++i)
      for (const auto& v : m.positions)
        if (t.normal[i].dot(v - t.p0[i]) > eps) {
          t.self_occluding = true;
          break;
        }
  }
  return out;
}

ProjectedArea::ProjectedArea(const std::vector<PartTriangles>& parts, const PosedScene& posed,
                             const Eigen::Vector3d& obs_dir, const VisibleRegions& regions)
    : parts_(&parts), posed_(&posed), regions_(&regions), obs_part_(parts.size()), cdf_(parts.size()),
      sampling_cdf_(parts.size()), weight_(parts.size()), guess_(parts.size(), 0.0) {
  for (size_t p = 0; p < parts.size(); ++p) {
    obs_part_[p] = (posed.rotation(static_cast<int>(p)).transpose() * obs_dir).cast<float>();
    const PartTriangles& t = parts[p];
    std::vector<double>& c = cdf_[p];
    c.resize(t.area_m2.size());
    double acc = 0.0;
    for (size_t i = 0; i < t.area_m2.size(); ++i) {
      // (seen is ½ for a whole triangle: × 2 × ½ is exact, so uncut meshes keep their bits)
      acc += facing_area_m2(static_cast<int>(p), i) * 2.0 * regions.triangle(static_cast<int>(p), i).seen;
      c[i] = acc;
    }
  }
}

double ProjectedArea::facing_area_m2(int part, size_t i) const {
  const PartTriangles& t = (*parts_)[static_cast<size_t>(part)];
  return static_cast<double>(t.area_m2[i]) * std::max(0.0f, t.normal[i].dot(obs_part_[static_cast<size_t>(part)]));
}

double ProjectedArea::total_m2() const {
  double a = 0.0;
  for (int p = 0; p < parts(); ++p) a += area_m2(p);
  return a;
}

void ProjectedArea::set_importance(int part, const std::vector<double>& l_hat, double defensive) {
  const auto p = static_cast<size_t>(part);
  const std::vector<double>& c = cdf_[p];
  double guess = 0.0;
  for (size_t i = 0; i < c.size(); ++i) guess += (c[i] - (i ? c[i - 1] : 0.0)) * l_hat[i];
  guess_[p] = guess;
  sampling_cdf_[p].clear();
  weight_[p].clear();
  if (c.empty() || !(guess > 0.0) || !(c.back() > 0.0)) return;
  const double l_mean = guess / c.back(), floor = defensive * l_mean;
  std::vector<double>& s = sampling_cdf_[p];
  std::vector<double>& w = weight_[p];
  s.resize(c.size());
  w.resize(c.size());
  double acc = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    acc += (c[i] - (i ? c[i - 1] : 0.0)) * (l_hat[i] + floor);
    s[i] = acc;
  }
  // weight = (A⊥_i / A) / (q_i / Q) = Q / (A (L̂_i + floor))
  for (size_t i = 0; i < c.size(); ++i) w[i] = acc / (c.back() * (l_hat[i] + floor));
}

ProjectedArea::Point ProjectedArea::sample(int part, double u1, double u2) const {
  const bool importance = !sampling_cdf_[static_cast<size_t>(part)].empty();
  const std::vector<double>& c = importance ? sampling_cdf_[static_cast<size_t>(part)] : cdf_[static_cast<size_t>(part)];
  const double target = u1 * c.back();
  // first triangle whose cumulative area exceeds the target (never a zero-area one)
  const size_t i = std::min<size_t>(static_cast<size_t>(std::upper_bound(c.begin(), c.end(), target) - c.begin()),
                                    c.size() - 1);
  const double lo = i == 0 ? 0.0 : c[i - 1];
  const double r = std::clamp((target - lo) / (c[i] - lo), 0.0, 1.0);
  double b1, b2;
  bool lit, seen;
  regions_->sample(part, i, r, u2, b1, b2, lit, seen);
  const PartTriangles& t = (*parts_)[static_cast<size_t>(part)];
  const Eigen::Vector3d x_part = t.p0[i].cast<double>() + b1 * t.e1[i].cast<double>() + b2 * t.e2[i].cast<double>();
  return {posed_->body_from_part(part) * x_part, t.prim[i], static_cast<unsigned>(i), static_cast<float>(b1),
          static_cast<float>(b2), importance ? weight_[static_cast<size_t>(part)][i] : 1.0, lit, seen, false, {b1, b2}};
}

ProjectedArea::Point ProjectedArea::point_at(int part, size_t i, const Eigen::Vector2d& b) const {
  bool lit = false, exact = false;
  const bool on_piece = regions_->locate(part, i, b, lit, exact);
  const PartTriangles& t = (*parts_)[static_cast<size_t>(part)];
  const Eigen::Vector3d x_part = t.p0[i].cast<double>() + b.x() * t.e1[i].cast<double>() + b.y() * t.e2[i].cast<double>();
  return {posed_->body_from_part(part) * x_part, t.prim[i], static_cast<unsigned>(i), static_cast<float>(b.x()),
          static_cast<float>(b.y()), 1.0, lit, exact, !on_piece, b};
}

}  // namespace glint::render
