#pragma once
// Small convex polygons in a plane, for cutting a triangle into the pieces the observer sees
// and the Sun lights (visible_regions.hpp). Fixed capacity, no allocation: a triangle cut by a
// handful of occluders stays well under it, and a cut that would exceed it reports so, so the
// caller can keep the piece whole (a superset of the true region, which the renderer's
// visibility ray then trims: never a bias).
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace glint::render {

struct ConvexPolygon {
  static constexpr int kMaxVertices = 16;
  std::array<Eigen::Vector2d, kMaxVertices> v;
  int n = 0;

  ConvexPolygon() = default;
  // Copies carry the n vertices only, not the whole capacity (the cut copies polygons at every
  // clip; the vertices past n are never read).
  ConvexPolygon(const ConvexPolygon& o) : n(o.n) { std::copy_n(o.v.begin(), std::max(0, n), v.begin()); }
  ConvexPolygon& operator=(const ConvexPolygon& o) {
    n = o.n;
    std::copy_n(o.v.begin(), std::max(0, n), v.begin());
    return *this;
  }

  /// Signed area (counter-clockwise positive).
  double area() const {
    double a = 0.0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = v[static_cast<size_t>(i)];
      const Eigen::Vector2d& q = v[static_cast<size_t>((i + 1) % n)];
      a += p.x() * q.y() - p.y() * q.x();
    }
    return 0.5 * a;
  }
  /// Area-weighted centroid (area() ≠ 0).
  Eigen::Vector2d centroid() const {
    Eigen::Vector2d c(0.0, 0.0);
    double a = 0.0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = v[static_cast<size_t>(i)];
      const Eigen::Vector2d& q = v[static_cast<size_t>((i + 1) % n)];
      const double w = p.x() * q.y() - p.y() * q.x();
      a += w;
      c += w * (p + q);
    }
    return c / (3.0 * a);
  }
  void bounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
    lo = hi = v[0];
    for (int i = 1; i < n; ++i) lo = lo.cwiseMin(v[static_cast<size_t>(i)]), hi = hi.cwiseMax(v[static_cast<size_t>(i)]);
  }
};

/// The part of `in` on the left of the directed line a → b (or on it). False if the result
/// would exceed the capacity (`out` is then unspecified).
inline bool clip_left(const ConvexPolygon& in, const Eigen::Vector2d& a, const Eigen::Vector2d& b, ConvexPolygon& out) {
  const Eigen::Vector2d e = b - a;
  auto side = [&](const Eigen::Vector2d& p) { return e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()); };
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const Eigen::Vector2d& p = in.v[static_cast<size_t>(i)];
    const Eigen::Vector2d& q = in.v[static_cast<size_t>((i + 1) % in.n)];
    const double sp = side(p), sq = side(q);
    if (sp >= 0.0) {
      if (out.n == ConvexPolygon::kMaxVertices) return false;
      out.v[static_cast<size_t>(out.n++)] = p;
    }
    // a crossing only between strict sides: a vertex on the line is kept as itself (else it
    // would come out twice, and a zero-length edge reads as a separating axis)
    if ((sp > 0.0 && sq < 0.0) || (sp < 0.0 && sq > 0.0)) {
      if (out.n == ConvexPolygon::kMaxVertices) return false;
      out.v[static_cast<size_t>(out.n++)] = p + (sp / (sp - sq)) * (q - p);
    }
  }
  return true;
}

/// Cuts convex `r` by convex counter-clockwise `p`: appends the pieces of r outside p to
/// `outside` (convex, disjoint, dropped below `min_area`) and returns r ∩ p in `inside`
/// (n = 0 if empty). False if a cut would exceed the capacity: then nothing is appended.
inline bool subtract_convex(const ConvexPolygon& r, const ConvexPolygon& p, double min_area,
                            std::vector<ConvexPolygon>& outside, ConvexPolygon& inside) {
  const size_t first = outside.size();
  // Separating-axis shortcuts: r wholly outside one of p's edges (no overlap), or inside all
  // of them (r ⊂ p), need no clipping.
  bool inside_all = true;
  for (int k = 0; k < p.n; ++k) {
    const Eigen::Vector2d& a = p.v[static_cast<size_t>(k)];
    const Eigen::Vector2d e = p.v[static_cast<size_t>((k + 1) % p.n)] - a;
    if (e.x() == 0.0 && e.y() == 0.0) continue;  // (a repeated vertex)
    int left = 0;
    for (int i = 0; i < r.n; ++i) {
      const Eigen::Vector2d d = r.v[static_cast<size_t>(i)] - a;
      left += e.x() * d.y() - e.y() * d.x() > 0.0;
    }
    if (left == 0) {
      outside.push_back(r);
      inside.n = 0;
      return true;
    }
    inside_all = inside_all && left == r.n;
  }
  if (inside_all) {
    inside = r;
    return true;
  }
  ConvexPolygon rest = r, piece, next;
  for (int k = 0; k < p.n; ++k) {
    const Eigen::Vector2d& a = p.v[static_cast<size_t>(k)];
    const Eigen::Vector2d& b = p.v[static_cast<size_t>((k + 1) % p.n)];
    // right of edge k is outside p: that much of what is left is kept
    if (!clip_left(rest, b, a, piece) || !clip_left(rest, a, b, next)) {
      outside.resize(first);
      return false;
    }
    if (piece.n >= 3 && piece.area() > min_area) outside.push_back(piece);
    rest = next;
    if (rest.n < 3 || !(rest.area() > min_area)) {
      inside.n = 0;
      return true;
    }
  }
  inside = rest;
  return true;
}

/// The convex hull of a's and b's vertices, counter-clockwise, collinear points dropped.
/// False if it would exceed the capacity.
inline bool convex_hull(const ConvexPolygon& a, const ConvexPolygon& b, ConvexPolygon& out) {
  std::array<Eigen::Vector2d, 2 * ConvexPolygon::kMaxVertices> pts;
  int m = 0;
  for (int i = 0; i < a.n; ++i) pts[static_cast<size_t>(m++)] = a.v[static_cast<size_t>(i)];
  for (int i = 0; i < b.n; ++i) pts[static_cast<size_t>(m++)] = b.v[static_cast<size_t>(i)];
  std::sort(pts.begin(), pts.begin() + m, [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p.x() - o.x()) * (q.y() - o.y()) - (p.y() - o.y()) * (q.x() - o.x());
  };
  std::array<Eigen::Vector2d, 4 * ConvexPolygon::kMaxVertices + 1> h;  // Andrew's monotone chain
  int k = 0;
  for (int i = 0; i < m; ++i) {
    while (k >= 2 && cross(h[static_cast<size_t>(k - 2)], h[static_cast<size_t>(k - 1)], pts[static_cast<size_t>(i)]) <= 0.0) --k;
    h[static_cast<size_t>(k++)] = pts[static_cast<size_t>(i)];
  }
  for (int i = m - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(h[static_cast<size_t>(k - 2)], h[static_cast<size_t>(k - 1)], pts[static_cast<size_t>(i)]) <= 0.0) --k;
    h[static_cast<size_t>(k++)] = pts[static_cast<size_t>(i)];
  }
  const int n = std::max(0, k - 1);
  if (n > ConvexPolygon::kMaxVertices) return false;
  out.n = n;
  for (int i = 0; i < n; ++i) out.v[static_cast<size_t>(i)] = h[static_cast<size_t>(i)];
  return true;
}

/// Whether x lies in counter-clockwise `p` or within `tol` (a cross product, in squared
/// coordinate units) outside an edge.
inline bool contains(const ConvexPolygon& p, const Eigen::Vector2d& x, double tol) {
  for (int k = 0; k < p.n; ++k) {
    const Eigen::Vector2d& a = p.v[static_cast<size_t>(k)];
    const Eigen::Vector2d e = p.v[static_cast<size_t>((k + 1) % p.n)] - a, d = x - a;
    if (e.x() * d.y() - e.y() * d.x() < -tol) return false;
  }
  return p.n >= 3;
}

/// The point of convex `poly` that a uniform draw maps to: `want` in [0, area] picks a
/// triangle of the fan from the first vertex by area (want's excess rescaled into it), u2 in
/// [0, 1) the point in it. Uniform over the polygon for uniform want and u2, and a stratified
/// want stays stratified.
inline Eigen::Vector2d point_in_convex(const ConvexPolygon& poly, double want, double u2) {
  const Eigen::Vector2d& a = poly.v[0];
  double acc = 0.0;
  int k = 1;
  double fan = 0.0;
  for (; k + 1 < poly.n; ++k) {
    const Eigen::Vector2d e = poly.v[static_cast<size_t>(k)] - a, f = poly.v[static_cast<size_t>(k + 1)] - a;
    fan = 0.5 * (e.x() * f.y() - e.y() * f.x());
    if (acc + fan > want || k + 2 == poly.n) break;
    acc += fan;
  }
  const double s = std::sqrt(fan > 0.0 ? std::clamp((want - acc) / fan, 0.0, 1.0) : 0.0);
  return a + s * (1.0 - u2) * (poly.v[static_cast<size_t>(k)] - a) + s * u2 * (poly.v[static_cast<size_t>(k + 1)] - a);
}

/// r ∩ p for convex counter-clockwise p (n = 0 if empty or beyond the capacity).
inline ConvexPolygon intersect_convex(const ConvexPolygon& r, const ConvexPolygon& p) {
  ConvexPolygon a = r, b;
  for (int k = 0; k < p.n && a.n >= 3; ++k) {
    if (!clip_left(a, p.v[static_cast<size_t>(k)], p.v[static_cast<size_t>((k + 1) % p.n)], b)) return ConvexPolygon{};
    a = b;
  }
  if (a.n < 3) a.n = 0;
  return a;
}

/// Replaces `m` by m ∪ s if that union is convex (its hull's area is area(m) + area(s) −
/// area(m ∩ s), to a relative 1e-9): a fan of thin occluders (a disk's triangles) then cuts
/// as one polygon instead of splitting the pieces along every spoke.
inline bool merge_if_convex(ConvexPolygon& m, const ConvexPolygon& s) {
  ConvexPolygon hull;
  if (!convex_hull(m, s, hull) || hull.n < 3) return false;
  const double am = m.area(), as = s.area(), ah = hull.area(), tol = 1e-9 * ah;
  // hull ⊇ union, area(union) = am + as − area(m ∩ s): equal areas mean the union is the hull
  if (ah > am + as + tol) return false;         // larger than even two disjoint pieces
  if (ah < am + as - tol) {                     // they overlap: by how much?
    const ConvexPolygon both = intersect_convex(m, s);
    const double ai = both.n >= 3 ? both.area() : 0.0;
    if (std::abs(ah - (am + as - ai)) > tol) return false;
  }
  m = hull;
  return true;
}

}  // namespace glint::render
