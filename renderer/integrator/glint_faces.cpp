#include "renderer/integrator/glint_faces.hpp"

#include "renderer/integrator/mirror_footprints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace glint::render {

std::vector<GlintFaceGroup> glint_face_groups(const std::vector<PartTriangles>& triangles,
                                              const std::vector<std::vector<int>>& material_of,
                                              const std::vector<bool>& glossy, const std::vector<double>& specular,
                                              const std::vector<double>& sigma) {
  std::vector<GlintFaceGroup> groups;
  // A triangle joins the first group (in creation order) of its part whose plane it lies in.
  // The candidates come from buckets of the groups' normals on a 0.01 grid: a normal within
  // the tolerance (|Δn| < 0.0045) lies in the same or a neighbouring bucket, so the result is
  // the linear search's, without its cost on a curved mesh of one plane per triangle (a
  // 20,480-triangle sphere: 2 × 10⁸ comparisons).
  std::unordered_map<std::uint64_t, std::vector<size_t>> buckets;
  auto cell = [](double x) { return static_cast<std::int64_t>(std::floor(x * 100.0)); };
  auto key = [](size_t part, std::int64_t a, std::int64_t b, std::int64_t c) {
    return (static_cast<std::uint64_t>(part) << 48) ^ (static_cast<std::uint64_t>(a + 200) << 32) ^
           (static_cast<std::uint64_t>(b + 200) << 16) ^ static_cast<std::uint64_t>(c + 200);
  };
  for (size_t p = 0; p < triangles.size(); ++p) {
    const PartTriangles& pt = triangles[p];
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      const int m = material_of[p][i];
      if (!glossy[static_cast<size_t>(m)]) continue;
      const Eigen::Vector3d n = pt.normal[i].cast<double>().normalized();
      const std::int64_t cx = cell(n.x()), cy = cell(n.y()), cz = cell(n.z());
      size_t found = groups.size();
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const auto b = buckets.find(key(p, cx + dx, cy + dy, cz + dz));
            if (b == buckets.end()) continue;
            for (size_t k : b->second) {
              const GlintFaceGroup& x = groups[k];
              if (k < found && x.normal_part.dot(n) > 0.99999 &&
                  std::abs(x.normal_part.dot(pt.p0[i].cast<double>() - x.p0[0])) < 1e-4)  // the same plane
                found = k;
            }
          }
      if (found == groups.size()) {
        groups.push_back({static_cast<int>(p), n, {}, {}, {}, 0.0, 0.0, 0.0, m, {}});
        buckets[key(p, cx, cy, cz)].push_back(found);
      }
      GlintFaceGroup* g = &groups[found];
      g->lobe_sigma_rad = std::max(g->lobe_sigma_rad, sigma[static_cast<size_t>(m)]);
      g->p0.push_back(pt.p0[i].cast<double>());
      g->e1.push_back(pt.e1[i].cast<double>());
      g->e2.push_back(pt.e2[i].cast<double>());
      g->area_m2 += pt.area_m2[i];
      g->specular_albedo = std::max(g->specular_albedo, specular[static_cast<size_t>(m)]);
    }
  }
  for (GlintFaceGroup& g : groups) {
    std::vector<Eigen::Vector3d> v;
    for (size_t i = 0; i < g.p0.size(); ++i) v.insert(v.end(), {g.p0[i], g.p0[i] + g.e1[i], g.p0[i] + g.e2[i]});
    g.outline = planar_outline(v, g.normal_part);
  }
  return groups;
}

void EpochGlintFaces::select(const std::vector<GlintFaceGroup>& groups, const PosedScene& posed,
                             const Eigen::Vector3d& sun_dir) {
  struct Lit { double power; size_t group; };
  std::vector<Lit> lit;
  for (size_t g = 0; g < groups.size(); ++g)
    if ((posed.rotation(groups[g].part) * groups[g].normal_part).dot(sun_dir) > 0.0)
      lit.push_back({groups[g].area_m2 * groups[g].specular_albedo, g});
  std::stable_sort(lit.begin(), lit.end(), [](const Lit& a, const Lit& b) { return a.power > b.power; });
  n_ = 0;
  for (size_t i = 0; i < lit.size() && n_ < kMax; ++i) {
    if (!(lit[i].power > 0.0)) break;
    add_face(groups[lit[i].group], posed, sun_dir);
  }
}

void EpochGlintFaces::select_one(const GlintFaceGroup& g, const PosedScene& posed, const Eigen::Vector3d& sun_dir) {
  n_ = 0;
  add_face(g, posed, sun_dir);
}

void EpochGlintFaces::add_face(const GlintFaceGroup& gr, const PosedScene& posed, const Eigen::Vector3d& sun_dir) {
  const Eigen::Isometry3d& tf = posed.body_from_part(gr.part);
  Face& f = faces_[static_cast<size_t>(n_++)];
  f.n = posed.rotation(gr.part) * gr.normal_part;
  f.p0.clear(), f.e1.clear(), f.e2.clear(), f.cdf.clear(), f.bary1.clear(), f.bary2.clear();
  double acc = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (size_t t = 0; t < gr.p0.size(); ++t) {
    f.p0.push_back(tf * gr.p0[t]);
    f.e1.push_back(tf.linear() * gr.e1[t]);
    f.e2.push_back(tf.linear() * gr.e2[t]);
    const Eigen::Vector3d& e1 = f.e1.back();
    const Eigen::Vector3d& e2 = f.e2.back();
    const double d00 = e1.dot(e1), d01 = e1.dot(e2), d11 = e2.dot(e2), den = d00 * d11 - d01 * d01;
    f.bary1.push_back((d11 * e1 - d01 * e2) / den);
    f.bary2.push_back((d00 * e2 - d01 * e1) / den);
    const double a = 0.5 * e1.cross(e2).norm();
    acc += a;
    centre += a * (f.p0.back() + (f.e1.back() + f.e2.back()) / 3.0);
    f.cdf.push_back(acc);
  }
  f.area_m2 = acc;
  f.centre = acc > 0.0 ? Eigen::Vector3d(centre / acc) : f.p0[0];
  double reach = 0.0;
  for (size_t t = 0; t < f.p0.size(); ++t)
    for (const Eigen::Vector3d& v : {f.p0[t], Eigen::Vector3d(f.p0[t] + f.e1[t]), Eigen::Vector3d(f.p0[t] + f.e2[t])})
      reach = std::max(reach, (v - f.centre).norm());
  f.reach2 = std::pow(reach * (1.0 + 1e-9) + 1e-9, 2);
  const double c = sun_dir.dot(f.n);
  f.mirror_dir = 2.0 * c * f.n - sun_dir;
  f.lit = gr.specular_albedo * c;
  f.sigma = gr.lobe_sigma_rad;
}

bool EpochGlintFaces::sample(const Eigen::Vector3d& x, double u0, double u1, double u2, Eigen::Vector3d& wi) const {
  const double s = u0 * n_;
  const int k = std::min(n_ - 1, static_cast<int>(s));
  const Face& f = faces_[static_cast<size_t>(k)];
  const double a = (s - k) * f.area_m2;
  const size_t t = std::min(f.cdf.size() - 1, static_cast<size_t>(std::upper_bound(f.cdf.begin(), f.cdf.end(), a) - f.cdf.begin()));
  // uniform point on the triangle (square-root warp)
  const double r = std::sqrt(u1);
  const Eigen::Vector3d q = f.p0[t] + r * (1.0 - u2) * f.e1[t] + r * u2 * f.e2[t];
  const Eigen::Vector3d d = q - x;
  const double len = d.norm();
  if (!(len > 0.0) || std::abs(f.n.dot(d)) < 1e-12 * len) return false;
  wi = d / len;
  return true;
}

double EpochGlintFaces::pdf(const Eigen::Vector3d& x, const Eigen::Vector3d& wi) const {
  if (n_ == 0) return 0.0;
  double sum = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Face& f = faces_[static_cast<size_t>(k)];
    const double cos_f = f.n.dot(wi);
    if (std::abs(cos_f) < 1e-12) continue;
    const double t = f.n.dot(f.p0[0] - x) / cos_f;  // the group is planar: one crossing at most
    if (!(t > 0.0)) continue;
    const Eigen::Vector3d y = x + t * wi;
    // most crossings of the face's plane are far from the face: one distance rules them out
    if ((y - f.centre).squaredNorm() > f.reach2) continue;
    for (size_t i = 0; i < f.p0.size(); ++i) {
      // barycentrics of y in triangle i (y is on the plane)
      const Eigen::Vector3d w = y - f.p0[i];
      const double b1 = f.bary1[i].dot(w);
      if (b1 < 0.0 || b1 > 1.0) continue;
      const double b2 = f.bary2[i].dot(w);
      if (b2 >= 0.0 && b1 + b2 <= 1.0) {
        sum += t * t / (f.area_m2 * std::abs(cos_f));
        break;  // triangles of a group do not overlap
      }
    }
  }
  return sum / n_;
}

double EpochGlintFaces::irradiance_guess(const Eigen::Vector3d& x, const Eigen::Vector3d& n) const {
  double e = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Face& f = faces_[static_cast<size_t>(k)];
    if (!(f.sigma > 0.0)) continue;
    const Eigen::Vector3d v = f.centre - x;  // toward the face
    const double d2 = v.squaredNorm();
    if (!(d2 > 0.0)) continue;
    const Eigen::Vector3d w = v / std::sqrt(d2);
    const double cos_x = n.dot(w), cos_o = -f.n.dot(w);  // x must face the face, and be in front of it
    if (cos_x <= 0.0 || cos_o <= 0.0) continue;
    const double theta = std::acos(std::clamp(-w.dot(f.mirror_dir), -1.0, 1.0));
    const double s2 = f.sigma * f.sigma;
    const double g = std::exp(-0.5 * theta * theta / s2) / (2.0 * kPi * s2);  // lobe density [1/sr]
    e += f.lit * cos_x * std::min(1.0, g * f.area_m2 * cos_o / d2);
  }
  return e;
}

}  // namespace glint::render
