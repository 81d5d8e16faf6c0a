// The first-vertex footprints of the lit mirrors' beams and of the lit glossy faces seen in
// mirrors, per epoch, with their guesses (mirror_footprints.hpp says why).
#include <algorithm>
#include <cmath>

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
  // (b) A lit glossy face seen in a seen mirror triangle: along the observer's direction
  // mirrored about the triangle, as wide as three σ of its lobe; guess R_mirror · f cos θ_sun of
  // the face toward the mirror (on GOES, the cover glass showing the bus's glint held up to
  // 99.9% of the survey's worst epochs' second moment once (a) was in).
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
  struct Face { Source src; Vec3 n_part; const MaterialInstance* mat; };
  // every lit glossy face group (not only the continuation's ≤ 4 glint faces: on curve 228's
  // worst epoch the bus face that mattered was not among them)
  std::vector<Face> faces;
  for (const GlintFaceGroup& g : glint_groups_) {
    if (!((posed.rotation(g.part) * g.normal_part).dot(ctx.sun.frame.z) > 0.0)) continue;
    if (g.material < 0 || g.outline.size() < 3) continue;
    faces.push_back({source(g.part, g.outline, posed.rotation(g.part) * g.normal_part), g.normal_part,
                     &materials_[static_cast<size_t>(g.material)]});
  }
  if (beams.empty() && faces.empty()) return;
  const double tol = ctx.eps;
  for (int p = 0; p < area.parts(); ++p) {
    if (!(area.area_m2(p) > 0.0)) continue;
    const PartBVH& part = scene_.parts()[static_cast<size_t>(p)];
    const PartTriangles& pt = triangles_[static_cast<size_t>(p)];
    const Eigen::Matrix3d& rot = posed.rotation(p);
    const Eigen::Isometry3d& to_body = posed.body_from_part(p);
    for (size_t i = 0; i < pt.prim.size(); ++i) {
      if (!(area.triangle_area_m2(p, i) > 0.0)) continue;  // faces away or hidden
      const MaterialInstance& mat = materials_[part.triangles[pt.prim[i]].material];
      const Vec3 n = rot * pt.normal[i].cast<double>();
      const PlaneTriangle t =
          PlaneTriangle::from(to_body * pt.p0[i].cast<double>(), rot * pt.e1[i].cast<double>(), rot * pt.e2[i].cast<double>());
      const Vec3 t_centre = t.p0 + (t.e1 + t.e2) / 3.0;
      const double t_radius = std::max({(t.p0 - t_centre).norm(), (t.p0 + t.e1 - t_centre).norm(), (t.p0 + t.e2 - t_centre).norm()});
      // The footprint of `s` along w, if the source can reach the triangle at all (its sphere,
      // widened by the spread over its distance and projected along w, meets the triangle's),
      // with its guessed radiance, asked for only then.
      auto add = [&](const Source& s, const Vec3& w, double spread, auto&& radiance, bool aim) {
        if (s.part == p && s.n.dot(n) > 0.99999) return;  // (its own plane)
        const double wn = w.dot(n), h = (s.centre - t.p0).dot(n);
        if (!(wn > 0.0) || !(h + s.radius > tol)) return;
        const Vec3 c = s.centre - (h / wn) * w;  // the centre's projection along w
        const double reach = (s.radius + (s.centre - c).norm() * std::tan(spread)) / wn;
        if ((c - t_centre).norm() > 1.1 * reach + t_radius) return;
        const ConvexPolygon f = beam_footprint(t, s.outline, w, spread, tol);
        if (f.n < 3) return;
        const double l = radiance();
        if (!(l > 0.0)) return;
        const double a_perp = 2.0 * f.area() * area.facing_area_m2(p, i);
        out.add(p, static_cast<unsigned>(i), f, a_perp, a_perp * l, aim);
      };
      if (!mat.mirror) {  // (a mirror shows the Sun's image itself: the cones find it)
        for (const Beam& b : beams)
          add(b.src, b.w, b.spread, [&] { return b.reflectance * facet_brdf_cos(mat, rot, pt.normal[i].cast<double>(), obs_dir, b.w, nullptr); },
              true);
      } else {
        const Vec3 w = 2.0 * n.dot(obs_dir) * n - obs_dir;  // what the mirror shows the observer
        for (const Face& f : faces)
          add(f.src, w, 6.0 / std::sqrt(mat.lobe_exponent),
              [&] { return mat.specular_albedo * facet_brdf_cos(*f.mat, posed.rotation(f.src.part), f.n_part, -w, ctx.sun.frame.z, nullptr); },
              false);
      }
    }
  }
  std::vector<double> part_guess(static_cast<size_t>(area.parts()));
  for (int p = 0; p < area.parts(); ++p) part_guess[static_cast<size_t>(p)] = area.guessed_intensity(p);
  out.finish(part_guess);
}

}  // namespace glint::render
