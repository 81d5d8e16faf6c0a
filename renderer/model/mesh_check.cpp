#include "renderer/model/mesh_check.hpp"

#include <array>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace glint::render {

namespace {

// Iterative find with path halving and union by size: depth stays O(log n), so a
// strip-ordered mesh of millions of triangles cannot overflow the stack (issue #11, item 2).
struct UnionFind {
  std::vector<int> p, size;
  explicit UnionFind(size_t n) : p(n), size(n, 1) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) {
    while (p[x] != x) {
      p[x] = p[p[x]];
      x = p[x];
    }
    return x;
  }
  void join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size[a] < size[b]) std::swap(a, b);
    p[b] = a;
    size[a] += size[b];
  }
};

}  // namespace

MeshCheck check_mesh(const Mesh& mesh) {
  MeshCheck c;
  c.min_area_m2 = 1e300;
  const size_t nt = mesh.triangles.size();
  // Topology on positions: vertices split for shading normals count as one.
  std::vector<std::uint32_t> canon(mesh.positions.size());
  {
    std::map<std::array<float, 3>, std::uint32_t> first;
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const auto& p = mesh.positions[i];
      canon[i] = first.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, std::uint32_t(i)).first->second;
    }
  }
  std::unordered_map<std::uint64_t, int> directed;  // (a,b) -> count
  directed.reserve(nt * 3);
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  std::vector<double> volume_of_triangle(nt);
  UnionFind uf(mesh.positions.size());
  for (size_t t = 0; t < nt; ++t) {
    const std::array<std::uint32_t, 3> tri{canon[mesh.triangles[t][0]], canon[mesh.triangles[t][1]], canon[mesh.triangles[t][2]]};
    Eigen::Vector3d a = mesh.positions[tri[0]].cast<double>(), b = mesh.positions[tri[1]].cast<double>(),
                    d = mesh.positions[tri[2]].cast<double>();
    double area = 0.5 * (b - a).cross(d - a).norm();
    c.min_area_m2 = std::min(c.min_area_m2, area);
    bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    if ((area < kMinTriangleArea_m2 || repeated) && c.degenerate_triangle < 0) c.degenerate_triangle = int(t);
    volume_of_triangle[t] = a.dot(b.cross(d)) / 6.0;
    for (int e = 0; e < 3; ++e) {
      ++directed[key(tri[e], tri[(e + 1) % 3])];
      uf.join(int(tri[e]), int(tri[(e + 1) % 3]));
    }
  }
  for (const auto& [k, n] : directed) {
    auto rev = directed.find((k << 32) | (k >> 32));
    if (n != 1 || rev == directed.end() || rev->second != 1) c.unmatched_edges += n;
  }
  // Per component: signed volume, and whether the component itself is closed.
  std::unordered_map<int, double> vol;
  std::unordered_map<int, bool> open;
  for (size_t t = 0; t < nt; ++t) {
    const std::array<std::uint32_t, 3> tri{canon[mesh.triangles[t][0]], canon[mesh.triangles[t][1]], canon[mesh.triangles[t][2]]};
    int r = uf.find(int(tri[0]));
    vol[r] += volume_of_triangle[t];
    c.signed_volume_m3 += volume_of_triangle[t];
    for (int e = 0; e < 3; ++e) {
      auto rev = directed.find(key(tri[(e + 1) % 3], tri[e]));
      if (rev == directed.end() || rev->second != 1) open[r] = true;
    }
  }
  c.components = int(vol.size());
  for (const auto& [r, v] : vol)
    if (!open[r] && v <= 0.0) ++c.inward_components;
  return c;
}

}  // namespace glint::render
