#include "renderer/integrator/visible_regions.hpp"

#include "renderer/integrator/mirror_footprints.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace glint::render {

namespace {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

constexpr double kMinPieceArea = 1e-14;  // in triangle coordinates (the triangle: ½)
// Per triangle: past this many pieces further occluders are left uncut (the seen pieces are
// then a superset, flagged inexact, and the renderer's visibility ray trims them). It bounds
// the cost where many occluders overlap (a bell nozzle's inside): each cut can split every
// piece along the shadow's edges.
constexpr size_t kMaxPieces = 64;
constexpr int kMaxCuts = 64;  // likewise, shadows that cut something
// A self-occluding part larger than this is not cut against itself (see the constructor).
constexpr size_t kMaxSelfCutTriangles = 512;

using Tri3 = PlaneTriangle;  // body frame (mirror_footprints.hpp)

/// The triangles projected on the plane across one direction, binned per part in a uniform
/// grid, to find those that may lie in front of a given one. A part is skipped whole when its
/// bounds rule it out, and a part's own triangles when they cannot occlude each other.
class OccluderGrid {
 public:
  /// Part p owns triangles [part_begin[p], part_begin[p + 1]); `own[p]`: whether its triangles
  /// are candidates for each other.
  OccluderGrid(const std::vector<Tri3>& tris, const std::vector<size_t>& part_begin, const std::vector<bool>& own,
               const Vec3& d)
      : own_(own) {
    const Vec3 a = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 u = d.cross(a).normalized(), v = d.cross(u);
    const size_t n = tris.size();
    lo_.resize(n), hi_.resize(n), h_lo_.resize(n), h_hi_.resize(n), part_of_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const Tri3& t = tris[i];
      const std::array<Vec3, 3> p{t.p0, t.p0 + t.e1, t.p0 + t.e2};
      lo_[i] = Vec2::Constant(1e300), hi_[i] = Vec2::Constant(-1e300);
      h_lo_[i] = 1e300, h_hi_[i] = -1e300;
      for (const Vec3& x : p) {
        const Vec2 q(x.dot(u), x.dot(v));
        lo_[i] = lo_[i].cwiseMin(q), hi_[i] = hi_[i].cwiseMax(q);
        h_lo_[i] = std::min(h_lo_[i], x.dot(d)), h_hi_[i] = std::max(h_hi_[i], x.dot(d));
      }
    }
    parts_.resize(part_begin.size() - 1);
    for (size_t p = 0; p + 1 < part_begin.size(); ++p) {
      PartGrid& pg = parts_[p];
      const size_t b = part_begin[p], e = part_begin[p + 1];
      for (size_t i = b; i < e; ++i) {
        part_of_[i] = static_cast<int>(p);
        pg.lo = pg.lo.cwiseMin(lo_[i]), pg.hi = pg.hi.cwiseMax(hi_[i]), pg.h_hi = std::max(pg.h_hi, h_hi_[i]);
      }
      if (b == e) continue;
      pg.g = std::clamp(static_cast<int>(0.7 * std::sqrt(static_cast<double>(e - b))), 1, 64);
      pg.cell = ((pg.hi - pg.lo) / pg.g).cwiseMax(Vec2::Constant(1e-12));
      std::vector<std::uint32_t> fill(static_cast<size_t>(pg.g * pg.g) + 1, 0);
      for (int pass = 0; pass < 2; ++pass) {
        for (size_t i = b; i < e; ++i) {
          int x0, y0, x1, y1;
          pg.cells(lo_[i], hi_[i], x0, y0, x1, y1);
          for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
              const auto c = static_cast<size_t>(y * pg.g + x);
              if (pass == 0) ++fill[c + 1];
              else pg.items[fill[c]++] = static_cast<std::uint32_t>(i);
            }
        }
        if (pass == 0) {
          for (size_t c = 1; c < fill.size(); ++c) fill[c] += fill[c - 1];
          pg.start = fill;
          fill.pop_back();
          pg.items.resize(pg.start.back());
        }
      }
    }
  }

  /// The triangles other than `self` whose projection's bounds overlap `self`'s and that
  /// reach nearer the light than `self`'s farthest point (necessary to lie in front of it),
  /// in a fixed order; `stamp` (one entry per triangle, per thread) marks those already taken.
  void candidates(size_t self, std::vector<std::uint32_t>& out, std::vector<std::uint32_t>& stamp,
                  std::uint32_t query) const {
    out.clear();
    const Vec2 &lo = lo_[self], &hi = hi_[self];
    for (size_t p = 0; p < parts_.size(); ++p) {
      const PartGrid& pg = parts_[p];
      if (pg.items.empty() || (static_cast<int>(p) == part_of_[self] && !own_[p]) || pg.h_hi <= h_lo_[self]) continue;
      if ((pg.lo.array() > hi.array()).any() || (pg.hi.array() < lo.array()).any()) continue;
      int x0, y0, x1, y1;
      pg.cells(lo, hi, x0, y0, x1, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const auto c = static_cast<size_t>(y * pg.g + x);
          for (std::uint32_t k = pg.start[c]; k < pg.start[c + 1]; ++k) {
            const std::uint32_t j = pg.items[k];
            if (j == self || stamp[j] == query) continue;
            stamp[j] = query;
            if (h_hi_[j] <= h_lo_[self]) continue;
            if ((lo_[j].array() > hi.array()).any() || (hi_[j].array() < lo.array()).any()) continue;
            out.push_back(j);
          }
        }
    }
  }

 private:
  struct PartGrid {
    Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300), cell{1.0, 1.0};
    double h_hi = -1e300;
    int g = 1;
    std::vector<std::uint32_t> start, items;
    void cells(const Vec2& a, const Vec2& b, int& x0, int& y0, int& x1, int& y1) const {
      auto at = [&](double x, double o, double s) { return std::clamp(static_cast<int>((x - o) / s), 0, g - 1); };
      x0 = at(a.x(), lo.x(), cell.x()), x1 = at(b.x(), lo.x(), cell.x());
      y0 = at(a.y(), lo.y(), cell.y()), y1 = at(b.y(), lo.y(), cell.y());
    }
  };
  std::vector<bool> own_;
  std::vector<Vec2> lo_, hi_;
  std::vector<double> h_lo_, h_hi_;
  std::vector<int> part_of_;
  std::vector<PartGrid> parts_;
};

/// Occluder q's shadow on t's plane along d (t·n · d > 0), in t's coordinates, counter-
/// clockwise: the part of q in front of the plane by more than tol, projected back along d.
/// n = 0 if nothing of it is in front or it is seen edge-on.
ConvexPolygon shadow_on(const Tri3& t, const Tri3& q, const Vec3& d, double tol) {
  ConvexPolygon out;
  const double dn = d.dot(t.n);
  const std::array<Vec3, 3> p{q.p0, q.p0 + q.e1, q.p0 + q.e2};
  std::array<double, 3> s;  // ray length from the plane, less tol
  for (size_t k = 0; k < 3; ++k) s[k] = (p[k] - t.p0).dot(t.n) / dn - tol;
  std::array<Vec3, 4> front;
  int m = 0;
  for (size_t k = 0; k < 3; ++k) {
    const size_t l = (k + 1) % 3;
    if (s[k] > 0.0) front[static_cast<size_t>(m++)] = p[k];
    if ((s[k] > 0.0) != (s[l] > 0.0)) front[static_cast<size_t>(m++)] = p[k] + (s[k] / (s[k] - s[l])) * (p[l] - p[k]);
  }
  if (m < 3) return out;
  for (int k = 0; k < m; ++k) {
    const Vec3& x = front[static_cast<size_t>(k)];
    const Vec3 on_plane = x - ((x - t.p0).dot(t.n) / dn) * d - t.p0;
    out.v[static_cast<size_t>(k)] = Vec2(on_plane.dot(t.f1), on_plane.dot(t.f2));
  }
  out.n = m;
  const double a = out.area();
  if (!(std::abs(a) > kMinPieceArea)) {
    out.n = 0;
  } else if (a < 0.0) {
    std::reverse(out.v.begin(), out.v.begin() + m);
  }
  return out;
}

bool overlaps(const ConvexPolygon& a, const Vec2& lo, const Vec2& hi) {
  Vec2 alo, ahi;
  a.bounds(alo, ahi);
  return !((alo.array() > hi.array()).any() || (ahi.array() < lo.array()).any());
}

ConvexPolygon whole_triangle() {
  ConvexPolygon t;
  t.v[0] = Vec2(0, 0), t.v[1] = Vec2(1, 0), t.v[2] = Vec2(0, 1);
  t.n = 3;
  return t;
}

/// Cuts every occluder's shadow out of `pieces`; the cut-away parts go to `removed` (if not
/// null). Returns whether any occluder touched them; `complete`: whether every one was cut.
bool cut_pieces(const Tri3& t, const std::vector<Tri3>& tris, const std::vector<std::uint32_t>& occluders,
                const Vec3& d, double tol, std::vector<ConvexPolygon>& pieces, std::vector<ConvexPolygon>* removed,
                bool& complete) {
  bool touched = false;
  complete = true;
  // The shadows, clipped to the triangle and merged where their union stays convex.
  const ConvexPolygon whole = whole_triangle();
  std::vector<ConvexPolygon> shadows;
  for (const std::uint32_t j : occluders) {
    const ConvexPolygon full = shadow_on(t, tris[j], d, tol);
    if (full.n < 3) continue;
    const ConvexPolygon s = intersect_convex(full, whole);
    if (s.n < 3 || !(s.area() > kMinPieceArea)) continue;
    bool merged = false;
    for (auto it = shadows.rbegin(); it != shadows.rend() && it - shadows.rbegin() < 2 && !merged; ++it)
      merged = merge_if_convex(*it, s);  // (the last two: neighbours come in order)
    if (!merged) shadows.push_back(s);
  }
  std::vector<ConvexPolygon> next;
  int cuts = 0;
  for (const ConvexPolygon& s : shadows) {
    if (pieces.empty()) break;
    if (pieces.size() > kMaxPieces || cuts >= kMaxCuts) {
      complete = false;
      break;
    }
    Vec2 lo, hi;
    s.bounds(lo, hi);
    next.clear();
    bool cut = false;
    for (const ConvexPolygon& r : pieces) {
      ConvexPolygon inside;
      const size_t before = next.size();
      if (!overlaps(r, lo, hi)) {
        next.push_back(r);
        continue;
      }
      if (!subtract_convex(r, s, kMinPieceArea, next, inside)) {
        next.push_back(r);
        complete = false;
        continue;
      }
      if (inside.n >= 3) {
        cut = true;
        if (removed) removed->push_back(inside);
      } else {  // untouched: subtract_convex only split it along the shadow's edge lines
        next.resize(before);
        next.push_back(r);
      }
    }
    if (cut) {
      touched = true;
      ++cuts;
      pieces.swap(next);
    }
  }
  return touched;
}

}  // namespace

VisibleRegions::VisibleRegions(const std::vector<PartTriangles>& parts) : tri_(parts.size()) {
  for (size_t p = 0; p < parts.size(); ++p) {
    tri_[p].resize(parts[p].prim.size());
    for (Triangle& t : tri_[p]) t.whole_lit = true, t.lit = 0.5, t.exact = false;  // lit unknown: the caller decides
  }
}

VisibleRegions::VisibleRegions(const std::vector<PartTriangles>& parts, const PosedScene& posed, const Vec3& obs_dir,
                               const Vec3& sun_dir, double tol_m)
    : VisibleRegions(parts) {
  size_t n_tris = 0;
  for (const PartTriangles& pt : parts) n_tris += pt.prim.size();
  if (n_tris > kMaxTriangles) return;
  std::vector<Tri3> tris;
  std::vector<std::pair<int, size_t>> owner;
  std::vector<size_t> part_begin{0};
  std::vector<bool> own(parts.size()), inexact(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) {
    const Eigen::Isometry3d& x = posed.body_from_part(static_cast<int>(p));
    const PartTriangles& pt = parts[p];
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      const Tri3 t = PlaneTriangle::from(x * pt.p0[i].cast<double>(), x.linear() * pt.e1[i].cast<double>(),
                                         x.linear() * pt.e2[i].cast<double>());
      tris.push_back(t);
      owner.push_back({static_cast<int>(p), i});
    }
    part_begin.push_back(tris.size());
    // A large self-occluding part (a dish's or a nozzle's inside) is not cut against itself:
    // the pieces would multiply past any budget. Its triangles stay inexact (visibility ray).
    own[p] = pt.self_occluding && pt.prim.size() <= kMaxSelfCutTriangles;
    inexact[p] = pt.self_occluding && !own[p];
  }
  cut_ = true;
  for (auto& v : tri_)
    for (Triangle& t : v) t = Triangle{};
  const OccluderGrid seen_grid(tris, part_begin, own, obs_dir), sun_grid(tris, part_begin, own, sun_dir);
  std::vector<std::vector<Piece>> found(tris.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tris.size(), 16), [&](const tbb::blocked_range<size_t>& range) {
    std::vector<std::uint32_t> stamp(tris.size(), 0), occ;
    std::uint32_t query = 0;
    std::vector<ConvexPolygon> seen, lit, shade;
    for (size_t g = range.begin(); g != range.end(); ++g) {
      const Tri3& t = tris[g];
      Triangle& out = tri_[static_cast<size_t>(owner[g].first)][owner[g].second];
      if (!(t.n.dot(obs_dir) > 0.0)) {  // faces away: nothing of it is seen
        out.seen = out.lit = 0.0;
        continue;
      }
      seen.assign(1, whole_triangle());
      seen_grid.candidates(g, occ, stamp, ++query);
      bool complete = true, lit_complete = true;  // (the lit cut's completeness is not needed: an
                                                  // uncut shadow only leaves c where L may be 0)
      const bool cut_seen = cut_pieces(t, tris, occ, obs_dir, tol_m, seen, nullptr, complete);
      out.exact = complete && !inexact[static_cast<size_t>(owner[g].first)];
      const bool sunward = t.n.dot(sun_dir) > 0.0;
      lit.clear(), shade.clear();
      bool cut_lit = false;
      if (sunward && !seen.empty()) {
        sun_grid.candidates(g, occ, stamp, ++query);
        lit = seen;
        cut_lit = cut_pieces(t, tris, occ, sun_dir, tol_m, lit, &shade, lit_complete);
      } else {
        shade = seen;
      }
      if (!cut_seen && !cut_lit) {
        out.whole_lit = sunward;
        out.lit = sunward ? 0.5 : 0.0;
        continue;
      }
      std::vector<Piece>& pieces = found[g];
      double acc = 0.0, lit_area = 0.0;
      Vec2 lit_moment(0.0, 0.0);
      for (int k = 0; k < 2; ++k)
        for (const ConvexPolygon& poly : k == 0 ? lit : shade) {
          const double a = poly.area();
          if (!(a > kMinPieceArea)) continue;
          acc += a;
          pieces.push_back({poly, acc, k == 0});
          if (k == 0) lit_area += a, lit_moment += a * poly.centroid();
        }
      out.seen = acc;
      out.lit = lit_area;
      if (lit_area > 0.0) out.lit_centroid = lit_moment / lit_area;
      out.count = static_cast<std::uint32_t>(pieces.size());
      if (out.count == 0) out.seen = 0.0;  // hidden: count 0 would read as whole
    }
  });
  for (size_t g = 0; g < tris.size(); ++g) {  // in triangle order: identical for any thread count
    Triangle& out = tri_[static_cast<size_t>(owner[g].first)][owner[g].second];
    out.first = static_cast<std::uint32_t>(pieces_.size());
    pieces_.insert(pieces_.end(), found[g].begin(), found[g].end());
  }
}

void VisibleRegions::sample(int part, size_t i, double r, double u2, double& b1, double& b2, bool& lit,
                            bool& exact) const {
  const Triangle& t = tri_[static_cast<size_t>(part)][i];
  if (t.count == 0) {
    const double s = std::sqrt(r);
    b1 = s * (1.0 - u2), b2 = s * u2, lit = t.whole_lit, exact = t.exact;
    return;
  }
  const Piece* first = &pieces_[t.first];
  const Piece* last = first + t.count;
  const double target = r * t.seen;
  const Piece* pc = std::upper_bound(first, last, target, [](double x, const Piece& q) { return x < q.cum_area; });
  if (pc == last) --pc;
  const double lo = pc == first ? 0.0 : (pc - 1)->cum_area;
  // (the piece's area is its step in cum_area)
  const Vec2 x = point_in_convex(pc->poly, std::clamp(target - lo, 0.0, pc->cum_area - lo), u2);
  b1 = x.x(), b2 = x.y(), lit = pc->lit, exact = t.exact;
}

bool VisibleRegions::locate(int part, size_t i, const Vec2& b, bool& lit, bool& exact) const {
  const Triangle& t = tri_[static_cast<size_t>(part)][i];
  exact = t.exact;
  if (t.count == 0) {
    lit = t.whole_lit;
    return t.seen > 0.0;
  }
  for (const Piece* pc = &pieces_[t.first]; pc != &pieces_[t.first] + t.count; ++pc)
    if (contains(pc->poly, b, 1e-13)) {
      lit = pc->lit;
      return true;
    }
  lit = false;
  return false;
}

}  // namespace glint::render
