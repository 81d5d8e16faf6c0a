#include "renderer/integrator/reflected_light_guess.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/core/constants.hpp"

namespace glint::render {

double reflected_light_guess(const std::vector<LitDiffuseFace>& faces, const Eigen::Vector3d& x,
                             const Eigen::Vector3d& n, const Eigen::Vector3d& obs_dir, double rs, double sigma) {
  if (!(rs > 0.0 && sigma > 0.0)) return 0.0;
  const Eigen::Vector3d r = 2.0 * obs_dir.dot(n) * n - obs_dir;  // the observer's mirror direction
  const double inv_2s2 = 1.0 / (2.0 * sigma * sigma), g0 = 1.0 / (2.0 * kPi * sigma * sigma);
  double sum = 0.0;
  for (const LitDiffuseFace& f : faces) {
    const Eigen::Vector3d d = f.centre - x;
    const double d2 = d.squaredNorm();
    if (!(d2 > 0.0)) continue;
    const double inv_d = 1.0 / std::sqrt(d2);
    // in front of the facet, and the face's lit side toward it
    const double cos_facet = n.dot(d) * inv_d, cos_face = -f.normal.dot(d) * inv_d;
    if (!(cos_facet > 0.0 && cos_face > 0.0)) continue;
    const double theta2 = 2.0 * (1.0 - std::clamp(r.dot(d) * inv_d, -1.0, 1.0));  // θ² near the lobe
    const double omega = f.area_m2 * cos_face / d2;
    sum += f.radiance * std::min(1.0, g0 * std::exp(-theta2 * inv_2s2) * omega);
  }
  return rs * sum;
}

}  // namespace glint::render
