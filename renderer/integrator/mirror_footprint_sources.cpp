// The first-vertex footprints of the lit mirrors' beams and of the lit glossy faces seen in
// mirrors, per epoch, with their guesses (mirror_footprints.hpp says why).
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <Eigen/Geometry>

#include "renderer/integrator/mirror_footprints.hpp"
#include "renderer/integrator/path_tracer_detail.hpp"

namespace glint::render {

using namespace path_tracer_detail;

void PathTracer::set_mirror_footprints(const EpochContext& ctx, const Vec3& obs_dir,
                                       const std::vector<const MirrorPlane*>& lit, const ProjectedArea& area,
                                       MirrorFootprints& out) const {
  // Two kinds. (a) A lit mirror's beam on a seen non-mirror triangle: toward the Sun's image
  // (the cone's axis), as wide as two σ of the mirror lobe's reflected direction (2/√N per
  // axis) plus the Sun's radius; guess R_mirror · f cos θ of the triangle toward the observer.
  // (b) A lit glossy or sunlit diffuse face seen in a seen mirror triangle: along the
  // observer's direction mirrored about the triangle, as wide as three σ of its lobe; guess
  // R_mirror · f cos θ_sun of the face toward the mirror (on GOES, the cover glass showing the
  // bus's glint held up to 99.9% of the survey's worst epochs' second moment once (a) was in).
  const PosedScene& posed = *ctx.posed;
  // A source: its outline and bounding sphere (body frame), and the part and plane it is on.
  struct Source {
    std::vector<Vec3> outline;
    Vec3 centre, n;
    double radius;
    int part;
  };
  auto source = [&](int part, const std::vector<Eigen::Vector3d>& outline_part, const Vec3& n) {
    Source s{{}, Vec3::Zero(), n, 0.0, part};
    for (const auto& q : outline_part) {
      s.outline.push_back(posed.body_from_part(part) * q);
      s.centre += s.outline.back();
    }
    s.centre /= static_cast<double>(std::max<size_t>(1, s.outline.size()));
    for (const Vec3& q : s.outline) s.radius = std::max(s.radius, (q - s.centre).norm());
    return s;
  };
  struct Beam { Source src; Vec3 w; double spread, reflectance; };
  std::vector<Beam> beams;
  for (size_t k = 0; k < lit.size(); ++k)
    beams.push_back({source(lit[k]->part, lit[k]->outline_part, ctx.mirrors[k].normal), ctx.mirrors[k].cone.frame.z,
                     kSunAngularRadiusRad + 4.0 / std::sqrt(lit[k]->lobe_exponent), lit[k]->reflectance});
  // A face's footprints send the continuation toward it: its group alone, made once it has one.
  struct Face {
    Source src;
    const GlintFaceGroup* group;
    int aim = MirrorFootprints::kAimNone;
  };
  // every lit glossy face group (not only the continuation's ≤ 4 glint faces: on curve 228's
  // worst epoch the bus face that mattered was not among them), and every sunlit diffuse one
  // (the sail base showing the sunlit boom: 10–37% of the second moment of 5 of the 12
  // costliest survey epochs once the glossy sources were in)
  std::vector<Face> faces;
  for (const auto* groups : {&glint_groups_, &diffuse_groups_})
    for (const GlintFaceGroup& g : *groups) {
      if (!((posed.rotation(g.part) * g.normal_part).dot(ctx.sun.frame.z) > 0.0)) continue;
      if (g.material < 0 || g.outline.size() < 3) continue;
      faces.push_back({source(g.part, g.outline, posed.rotation(g.part) * g.normal_part), &g});
    }
  if (beams.empty() && faces.empty()) return;
  const double tol = ctx.eps;
  // A footprint's hull on a plane and its guessed radiance are the same for every triangle of
  // one part, plane and material (the sail base's 96 wedges, the bus's faces): found once per
  // plane and source, then clipped to each triangle.
  struct Plane {
    Vec3 n, p0;
    unsigned material;
    std::vector<std::optional<std::pair<std::vector<Vec3>, double>>> by_source;  // hull, radiance
  };
  const size_t n_sources = std::max(beams.size(), faces.size());
  for (int p = 0; p < area.parts(); ++p) {
    if (!(area.area_m2(p) > 0.0)) continue;
    const PartBVH& part = scene_.parts()[static_cast<size_t>(p)];
    const PartTriangles& pt = triangles_[static_cast<size_t>(p)];
    const Eigen::Matrix3d& rot = posed.rotation(p);
    const Eigen::Isometry3d& to_body = posed.body_from_part(p);
    std::vector<Plane> planes;
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      if (!(area.triangle_area_m2(p, i) > 0.0)) continue;  // faces away or hidden
      const unsigned material = part.triangles[pt.prim[i]].material;
      const MaterialInstance& mat = materials_[material];
      const Vec3 n = rot * pt.normal[i].cast<double>();
      const PlaneTriangle t =
          PlaneTriangle::from(to_body * pt.p0[i].cast<double>(), rot * pt.e1[i].cast<double>(), rot * pt.e2[i].cast<double>());
      auto same = [&](const Plane& q) {
        return q.material == material && q.n.dot(t.n) > 1.0 - 1e-9 && std::abs(q.n.dot(t.p0 - q.p0)) < 1e-6;
      };
      // (among the last 64 planes found: triangles are in Morton order, so a plane's are near
      // each other, and a curved mesh of one plane per triangle costs no more than 64 tests
      // each; a plane found twice is only shared less)
      auto pl = std::find_if(planes.end() - std::min<std::ptrdiff_t>(64, static_cast<std::ptrdiff_t>(planes.size())),
                             planes.end(), same);
      if (pl == planes.end()) {
        planes.push_back({t.n, t.p0, material, std::vector<std::optional<std::pair<std::vector<Vec3>, double>>>(n_sources)});
        pl = planes.end() - 1;
      }
      const Vec3 t_centre = t.p0 + (t.e1 + t.e2) / 3.0;
      const double t_radius = std::max({(t.p0 - t_centre).norm(), (t.p0 + t.e1 - t_centre).norm(), (t.p0 + t.e2 - t_centre).norm()});
      // The footprint of `s` along w, if the source can reach the triangle at all (its sphere,
      // widened by the spread over its distance and projected along w, meets the triangle's),
      // with its guessed radiance, asked for only then.
      // `aim()`: what a point drawn on it aims at, and with what share (asked for only then).
      auto add = [&](size_t k, const Source& s, const Vec3& w, double spread, auto&& radiance, auto&& aim) {
        if (s.part == p && s.n.dot(n) > 0.99999) return;  // (its own plane)
        const double wn = w.dot(n), h = (s.centre - t.p0).dot(n);
        if (!(wn > 0.0) || !(h + s.radius > tol)) return;
        const Vec3 c = s.centre - (h / wn) * w;  // the centre's projection along w
        const double reach = (s.radius + (s.centre - c).norm() * std::tan(spread)) / wn;
        if ((c - t_centre).norm() > 1.1 * reach + t_radius) return;
        auto& cached = pl->by_source[k];
        if (!cached) cached.emplace(beam_hull_on_plane(pl->p0, pl->n, s.outline, w, spread, tol), -1.0);
        if (cached->first.size() < 3) return;
        const ConvexPolygon f = clip_hull_to_triangle(t, cached->first);
        if (f.n < 3) return;
        if (cached->second < 0.0) cached->second = radiance();
        const double l = cached->second;
        if (!(l > 0.0)) return;
        const double a_perp = 2.0 * f.area() * area.facing_area_m2(p, i);
        const std::pair<int, double> a = aim();
        out.add(p, static_cast<unsigned>(i), f, a_perp, a_perp * l, a.first, a.second);
      };
      if (!mat.mirror) {  // (a mirror shows the Sun's image itself: the cones find it)
        for (size_t k = 0; k < beams.size(); ++k) {
          const Beam& b = beams[k];
          add(k, b.src, b.w, b.spread,
              [&] { return b.reflectance * facet_brdf_cos(mat, rot, pt.normal[i].cast<double>(), obs_dir, b.w, nullptr); },
              [] { return std::make_pair(MirrorFootprints::kAimMirrors, 0.0); });
        }
      } else {
        const Vec3 w = 2.0 * n.dot(obs_dir) * n - obs_dir;  // what the mirror shows the observer
        // The continuation from a point of the footprint aims at the face by how small it looks
        // beside the mirror's lobe (solid angle 2π σ², σ = 2/√N per axis): the lobe finds a face
        // that fills it (the tests' 0.5 m face 1 m above a sharp mirror: aiming at it doubled σ),
        // but not a 0.003 m² corner of the bus 15 m away.
        const double lobe_sr = 8.0 * kPi / mat.lobe_exponent;
        auto aim_share = [&](const Face& f) {
          const double face_sr =
              f.group->area_m2 * std::abs(f.src.n.dot(w)) / (f.src.centre - t_centre).squaredNorm();
          const double share = kFootprintSourceShare * lobe_sr / (lobe_sr + face_sr);
          return share >= 0.05 ? share : 0.0;  // (below that, the usual guided shares)
        };
        for (size_t k = 0; k < faces.size(); ++k) {
          Face& f = faces[k];
          add(k, f.src, w, 6.0 / std::sqrt(mat.lobe_exponent),
              [&] {
                return mat.specular_albedo *
                       facet_brdf_cos(materials_[static_cast<size_t>(f.group->material)], posed.rotation(f.src.part),
                                      f.group->normal_part, -w, ctx.sun.frame.z, nullptr);
              },
              [&] {
                if (f.aim == MirrorFootprints::kAimNone) {
                  EpochGlintFaces one;
                  one.select_one(*f.group, posed, ctx.sun.frame.z);
                  f.aim = out.add_source(std::move(one));
                }
                return std::make_pair(f.aim, aim_share(f));
              });
        }
      }
    }
  }
  std::vector<double> part_guess(static_cast<size_t>(area.parts()));
  for (int p = 0; p < area.parts(); ++p) part_guess[static_cast<size_t>(p)] = area.guessed_intensity(p);
  out.finish(part_guess);
}

}  // namespace glint::render
