#pragma once
// Where the Sun's mirror images light the surface the observer sees: a first-vertex sampling
// technique for the projected area.
//
// A lit flat near-mirror (GOES's cover glass) sends the Sun on as a beam of nearly parallel
// rays, and where the beam falls on a glossy face the observer sees (the bus's MLI), that face
// may show it brightly while the rest of it is dark. The lit spot — the beam's footprint — is
// the mirror's outline projected along the beam onto the face's plane; on the survey's worst
// epochs it was a sliver of the bus near the array's root, which points drawn over the whole
// face met a few times in a thousand, each carrying a thousand times the mean (observer → bus
// → cover glass → Sun held 99.8% of such an epoch's second moment, bench_variance
// --trace-paths). So per epoch the footprints of each lit mirror on every seen triangle that
// faces it are cut (the hull of the outline's projections along the beam and along four
// directions at the beam's spread around it, clipped to the triangle), and a share of the
// part's samples is drawn uniformly on them, by a guess of the light each shows.
//
// One-sample MIS over the part's points: every sample, whichever technique drew it, weighs
// 1 / (A_part × p_mix(x)) with p_mix = (1 − β) p_area + β p_footprint, both projected-area
// densities evaluable at any point; p_area covers every seen point, so the estimate stays
// unbiased whatever the footprints and the guesses. A footprint point the observer does not
// see (on no seen piece) counts zero. Parts without a footprint (β = 0) sample as before,
// bit for bit.
#include <Eigen/Core>

#include <vector>

#include "renderer/integrator/convex_polygon.hpp"
#include "renderer/integrator/glint_faces.hpp"

namespace glint::render {

/// A triangle in the body frame with the dual basis of its plane: b1 = (x − p0)·f1,
/// b2 = (x − p0)·f2 for x in the plane.
struct PlaneTriangle {
  Eigen::Vector3d p0, e1, e2, n, f1, f2;  ///< n unit
  static PlaneTriangle from(const Eigen::Vector3d& p0, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2);
};

/// The footprint on triangle t, in its (b1, b2) coordinates, of a beam of directions within
/// `spread_rad` of unit w (toward the source) that meets the planar convex `outline` (body
/// frame, ≥ 3 points): the convex hull of the outline's parts in front of t's plane (by more
/// than tol_m) projected along w and four directions at the spread around it, clipped to the
/// triangle. n = 0 if t faces away from w or nothing of the outline is in front of it.
ConvexPolygon beam_footprint(const PlaneTriangle& t, const std::vector<Eigen::Vector3d>& outline, const Eigen::Vector3d& w,
                             double spread_rad, double tol_m);
/// beam_footprint in two steps, so the triangles of one plane share the first: the unclipped
/// hull on the plane through p0 of unit normal n (body frame, counter-clockwise about n;
/// empty if none), then its part in triangle t of that plane.
std::vector<Eigen::Vector3d> beam_hull_on_plane(const Eigen::Vector3d& p0, const Eigen::Vector3d& n,
                                                const std::vector<Eigen::Vector3d>& outline, const Eigen::Vector3d& w,
                                                double spread_rad, double tol_m);
ConvexPolygon clip_hull_to_triangle(const PlaneTriangle& t, const std::vector<Eigen::Vector3d>& hull);

/// The convex hull of points lying in one plane of unit normal n, counter-clockwise about n
/// (collinear points dropped): a flat face group's outline.
std::vector<Eigen::Vector3d> planar_outline(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& n);

class MirrorFootprints {
 public:
  static constexpr double kMaxShare = 0.5;
  static constexpr size_t kMaxPerPart = 256;

  explicit MirrorFootprints(int parts = 0) : fp_(static_cast<size_t>(parts)), share_(static_cast<size_t>(parts), 0.0) {}

  /// What the continuation of a point drawn on a footprint should aim at: nothing special,
  /// the mirror images (the point shows a mirror's beam), or a source ≥ 0 (source(k): the face
  /// the mirror shows there).
  static constexpr int kAimNone = -2, kAimMirrors = -1;

  /// A footprint `poly` (in triangle `tri`'s coordinates, PartTriangles order, added in
  /// increasing `tri` per part) whose projected area is a_perp_m2, with guessed intensity
  /// guess_m2 > 0 (its projected area × the radiance guessed on it), and what a point drawn on
  /// it aims at (PathTracer::li_from_hit). At most kMaxPerPart footprints, the largest guesses,
  /// are kept per part (any subset keeps the estimate unbiased).
  /// `aim_share`: the continuation's share toward the source (for aim ≥ 0).
  void add(int part, unsigned tri, const ConvexPolygon& poly, double a_perp_m2, double guess_m2, int aim,
           double aim_share = 0.0);
  /// A footprint source for add()'s `aim`: the face (alone) the continuation is sent toward.
  int add_source(EpochGlintFaces&& face) {
    sources_.push_back(std::move(face));
    return static_cast<int>(sources_.size()) - 1;
  }
  const EpochGlintFaces& source(int k) const { return sources_[static_cast<size_t>(k)]; }
  /// After every add: each part's share β = ½ G / (G + G_part) of footprint draws, G its
  /// footprints' guessed intensity and G_part = part_guess_m2[part], the part's own
  /// (ProjectedArea::guessed_intensity).
  void finish(const std::vector<double>& part_guess_m2);

  double share(int part) const { return share_[static_cast<size_t>(part)]; }
  /// A footprint by guess (u1, rescaled), then a uniform point on it (u1's rest, u2).
  /// Returns the footprint's aim (and its aim_share, if asked).
  int sample(int part, double u1, double u2, unsigned& tri, Eigen::Vector2d& b, double* aim_share = nullptr) const;
  /// Projected-area density [1/m²] of sample() at point b of triangle tri.
  double pdf(int part, unsigned tri, const Eigen::Vector2d& b) const;

 private:
  struct Footprint {
    unsigned tri;
    ConvexPolygon poly;
    double area;    // in the triangle's coordinates (the triangle: ½)
    double a_perp;  // [m²]
    double cum;     // inclusive prefix sum of the part's guesses, then normalised to 1
    double prob;    // its probability of being drawn
    int aim;
    double aim_share;
    double guess;
  };
  std::vector<std::vector<Footprint>> fp_;  // [part], by triangle
  std::vector<double> share_;
  std::vector<EpochGlintFaces> sources_;
};

}  // namespace glint::render
