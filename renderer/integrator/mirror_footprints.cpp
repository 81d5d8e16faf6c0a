#include "renderer/integrator/mirror_footprints.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>


namespace glint::render {

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// The outline's part in front of the plane (p0, n) (farther than tol along d), projected back
// along d onto the plane, appended as body-frame points.
void project_along(const Vec3& p0, const Vec3& n, const std::vector<Vec3>& outline, const Vec3& d, double tol,
                   std::vector<Vec3>& out) {
  const double dn = d.dot(n);
  if (!(dn > 1e-9)) return;
  auto put = [&](const Vec3& x) { out.push_back(x - ((x - p0).dot(n) / dn) * d); };
  const size_t m = outline.size();
  for (size_t k = 0; k < m; ++k) {
    const Vec3 &p = outline[k], &q = outline[(k + 1) % m];
    const double sp = (p - p0).dot(n) / dn - tol, sq = (q - p0).dot(n) / dn - tol;
    if (sp > 0.0) put(p);
    if ((sp > 0.0) != (sq > 0.0)) put(p + (sp / (sp - sq)) * (q - p));
  }
}

// Andrew's monotone chain: in h the indices of the points' convex hull, counter-clockwise,
// collinear and repeated points dropped (empty if degenerate).
void hull_indices(const std::vector<Vec2>& pts, std::vector<size_t>& h) {
  std::vector<size_t> order(pts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t p, size_t q) {
    return pts[p].x() < pts[q].x() || (pts[p].x() == pts[q].x() && pts[p].y() < pts[q].y());
  });
  auto cross = [&](size_t o, size_t p, size_t q) {
    return (pts[p].x() - pts[o].x()) * (pts[q].y() - pts[o].y()) - (pts[p].y() - pts[o].y()) * (pts[q].x() - pts[o].x());
  };
  h.resize(2 * order.size() + 1);
  size_t k = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], order[i]) <= 0.0) --k;
    h[k++] = order[i];
  }
  for (size_t i = order.size() - 1, lower = k + 1; order.size() > 1 && i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], order[i]) <= 0.0) --k;
    h[k++] = order[i];
  }
  h.resize(k > 0 ? k - 1 : 0);
  if (h.size() < 3) h.clear();
}

// The points as a polygon (they are a convex hull's vertices, in order); past the polygon
// capacity (less the 3 vertices clipping to a triangle may add), their bounding box, a convex
// superset.
ConvexPolygon as_polygon(const std::vector<Vec2>& pts) {
  ConvexPolygon out;
  if (pts.size() < 3) return out;
  if (pts.size() > static_cast<size_t>(ConvexPolygon::kMaxVertices) - 4) {
    Vec2 lo = pts.front(), hi = pts.front();
    for (const Vec2& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    out.v[0] = lo, out.v[1] = Vec2(hi.x(), lo.y()), out.v[2] = hi, out.v[3] = Vec2(lo.x(), hi.y());
    out.n = 4;
    return out;
  }
  for (size_t i = 0; i < pts.size(); ++i) out.v[i] = pts[i];
  out.n = static_cast<int>(pts.size());
  return out;
}

}  // namespace

PlaneTriangle PlaneTriangle::from(const Vec3& p0, const Vec3& e1, const Vec3& e2) {
  PlaneTriangle t{p0, e1, e2, Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const Vec3 c = e1.cross(e2);
  if (!(c.norm() > 0.0)) return t;
  t.n = c.normalized();
  const Vec3 g1 = e2.cross(t.n), g2 = t.n.cross(e1);
  t.f1 = g1 / e1.dot(g1);
  t.f2 = g2 / e2.dot(g2);
  return t;
}

std::vector<Vec3> planar_outline(const std::vector<Vec3>& pts, const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = n.cross(a).normalized(), v = n.cross(u);  // (u, v, n) right-handed
  std::vector<Vec2> q;
  for (const Vec3& p : pts) q.emplace_back(p.dot(u), p.dot(v));
  std::vector<size_t> h;
  hull_indices(q, h);
  std::vector<Vec3> out;
  for (size_t i : h) out.push_back(pts[i]);
  return out;
}

std::vector<Vec3> beam_hull_on_plane(const Vec3& p0, const Vec3& n, const std::vector<Vec3>& outline, const Vec3& w,
                                     double spread_rad, double tol_m) {
  if (!(w.dot(n) > 0.0) || outline.size() < 3) return {};
  const Vec3 a = std::abs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = w.cross(a).normalized(), v = w.cross(u);
  const double s = std::tan(spread_rad);
  std::vector<Vec3> pts;
  project_along(p0, n, outline, w, tol_m, pts);
  for (const Vec3& off : {u, Vec3(-u), v, Vec3(-v)}) project_along(p0, n, outline, (w + s * off).normalized(), tol_m, pts);
  return planar_outline(pts, n);
}

ConvexPolygon clip_hull_to_triangle(const PlaneTriangle& t, const std::vector<Vec3>& hull) {
  std::vector<Vec2> b;
  for (const Vec3& x : hull) b.emplace_back((x - t.p0).dot(t.f1), (x - t.p0).dot(t.f2));
  ConvexPolygon whole;
  whole.v[0] = Vec2(0, 0), whole.v[1] = Vec2(1, 0), whole.v[2] = Vec2(0, 1);
  whole.n = 3;
  const ConvexPolygon h = as_polygon(b);
  return h.n < 3 ? ConvexPolygon() : intersect_convex(h, whole);
}

ConvexPolygon beam_footprint(const PlaneTriangle& t, const std::vector<Vec3>& outline, const Vec3& w, double spread_rad,
                             double tol_m) {
  return clip_hull_to_triangle(t, beam_hull_on_plane(t.p0, t.n, outline, w, spread_rad, tol_m));
}

void MirrorFootprints::add(int part, unsigned tri, const ConvexPolygon& poly, double a_perp_m2, double guess_m2, int aim,
                           double aim_share) {
  const double area = poly.area();
  if (!(area > 1e-12) || !(a_perp_m2 > 0.0) || !(guess_m2 > 0.0)) return;
  fp_[static_cast<size_t>(part)].push_back({tri, poly, area, a_perp_m2, 0.0, 0.0, aim, aim_share, guess_m2});
}

void MirrorFootprints::finish(const std::vector<double>& part_guess_m2) {
  for (size_t p = 0; p < fp_.size(); ++p) {
    std::vector<Footprint>& v = fp_[p];
    share_[p] = 0.0;
    if (v.empty()) continue;
    if (v.size() > kMaxPerPart) {  // the largest guesses, back in triangle order
      std::stable_sort(v.begin(), v.end(), [](const Footprint& a, const Footprint& b) { return a.guess > b.guess; });
      v.resize(kMaxPerPart);
      std::stable_sort(v.begin(), v.end(), [](const Footprint& a, const Footprint& b) { return a.tri < b.tri; });
    }
    double g = 0.0;
    for (Footprint& f : v) f.cum = g += f.guess;
    const double g_part = part_guess_m2[p];
    for (Footprint& f : v) {
      f.prob = f.guess / g;
      f.cum /= g;
    }
    v.back().cum = 1.0;
    share_[p] = kMaxShare * g / (g + g_part);
  }
}

int MirrorFootprints::sample(int part, double u1, double u2, unsigned& tri, Eigen::Vector2d& b, double* aim_share) const {
  const std::vector<Footprint>& v = fp_[static_cast<size_t>(part)];
  auto it = std::upper_bound(v.begin(), v.end(), u1, [](double x, const Footprint& f) { return x < f.cum; });
  if (it == v.end()) --it;
  const double lo = it == v.begin() ? 0.0 : (it - 1)->cum;
  const double r = std::clamp((u1 - lo) / (it->cum - lo), 0.0, 1.0);
  tri = it->tri;
  b = point_in_convex(it->poly, r * it->area, u2);
  if (aim_share) *aim_share = it->aim_share;
  return it->aim;
}

double MirrorFootprints::pdf(int part, unsigned tri, const Eigen::Vector2d& b) const {
  const std::vector<Footprint>& v = fp_[static_cast<size_t>(part)];
  auto it = std::lower_bound(v.begin(), v.end(), tri, [](const Footprint& f, unsigned t) { return f.tri < t; });
  double pdf = 0.0;
  for (; it != v.end() && it->tri == tri; ++it)
    if (contains(it->poly, b, 1e-13)) pdf += it->prob / it->a_perp;
  return pdf;
}

}  // namespace glint::render
