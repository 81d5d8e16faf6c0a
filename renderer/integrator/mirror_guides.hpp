#pragma once
// The Sun's images in lit near-mirror faces, as directions a path's continuation aims at.
//
// A flat near-mirror face (cover glass, aluminium tape) lit by the Sun sends it on along one
// direction, so from anywhere the rays that meet the face and go on to the Sun lie in one
// cone of directions: the Sun's disk widened by the face's lobe (11° wide for the aluminium
// tape). Aiming uniformly into that cone finds Sun → mirror → here paths on purpose, but from
// a point that sees the face small (the boom, up to 14 m from the sail base) most of the cone
// misses the face, and the few directions that meet it carry the whole light: the boom →
// sail-base → Sun paths held 53–82% of the second moment of bench_variance `random 2, 3, 6`.
// So per vertex each image is aimed at through the smaller of two caps, its cone or the cap
// the face's bounding sphere fills as seen from there, keeping only directions inside both;
// an image whose cone misses the sphere is not aimed at from there at all. The density is the
// smaller cap's uniform one on the intersection, a function of the point and the direction
// only, so the mixture with BRDF sampling stays unbiased (a drawn direction outside the other
// cap is a failed sample, which one-sample MIS allows).
//
// The cone is round, but a glint lobe is not: lit at grazing incidence a face's reflected
// directions spread by 2σ_h in the plane of incidence and by only 2σ_h cos θ_sun across it, a
// thin sheet (1° thick in an 11° cone for the sail base's tape lit at 73°, the Sun → sail base
// → boom → sail base → observer paths that held 67–95% of the second moment of the survey's
// worst epochs). So an image that knows its face's lobe draws half its directions from that
// lobe: a half-vector h from the face's (n·h)^N law about its flat normal, the Sun's centre
// reflected about h (the Sun's disk, 0.27°, is left to the cone half), kept only inside the
// face's sphere cap. Its density (N + 1)/(2π) (n·h)^N / (4 s·h) is again a function of the
// point and the direction only. Where the face looks smaller than the cone, the uniform draw
// over the face's cap stays alone: the lobe is nearly flat across it, and lobe draws would
// mostly miss the face.
#include <array>

#include "renderer/sampling/cone_sampler.hpp"

namespace glint::render {

/// One lit near-mirror face group this epoch (body frame).
struct MirrorImage {
  ConeSampler cone;    ///< directions the face sends on to the Sun
  Vec3 centre;         ///< bounding sphere of the face group [m]
  double radius = 0.0; ///< [m]
  // The face's glint lobe (lobe_exponent 0: the cone alone).
  Vec3 normal = Vec3::Zero();  ///< unit face normal
  Vec3 sun = Vec3::Zero();     ///< unit direction to the Sun's centre
  double lobe_exponent = 0.0;  ///< N of the face's (n·h)^N half-vector law (its widest material's)
};

/// The images worth aiming at from one point, with the caps to draw from.
class VertexMirrors {
 public:
  static constexpr int kMax = 4;

  VertexMirrors() = default;
  /// From point x, of the first n images (n ≤ kMax).
  VertexMirrors(const MirrorImage* images, int n, const Vec3& x);

  int size() const { return n_; }
  /// A direction toward image (u0 · size()): uniform in its smaller cap, or (for an image with
  /// a lobe, the upper half of u0's remainder) from its lobe; false if it falls outside the
  /// other cap (the sphere's cap, for a lobe draw) or behind the face.
  bool sample(double u0, double u1, double u2, Vec3& wi) const;
  /// Solid-angle density of sample() at wi (the mean over images of each one's density).
  double pdf(const Vec3& wi) const;

 private:
  struct Cap {
    Vec3 axis;         // the cap drawn from
    double cos_max;
    Vec3 other_axis;   // the cap a direction must also lie in (with a lobe: the face's sphere cap)
    double other_cos;  // −2: no constraint (the point is inside the bounding sphere)
    double pdf;        // uniform density of the drawn cap
    const MirrorImage* image;
    bool lobe;         // half the draws from the face's lobe (only where the cone is drawn from)
  };
  static double lobe_pdf(const MirrorImage& m, const Vec3& wi);
  std::array<Cap, kMax> caps_;  // only [0, n_) is read: not zeroed, this is built at every vertex
  int n_ = 0;
};

}  // namespace glint::render
