#include "dynamics/geometry/shadow.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/core/constants.hpp"

namespace glint {

double sunlit_fraction(const Eigen::Vector3d& r_sat, const Eigen::Vector3d& r_sun) {
  const Eigen::Vector3d d_sun = r_sun - r_sat;  // satellite → Sun
  const double dist_sun = d_sun.norm(), dist_earth = r_sat.norm();
  if (dist_earth <= kEarthEquatorialRadius_m) return 0.0;  // inside the Earth: no sunlight
  const double a = std::asin(std::min(1.0, kSunRadius_m / dist_sun));   // Sun's apparent radius
  const double b = std::asin(kEarthEquatorialRadius_m / dist_earth);        // Earth's apparent radius
  const double cos_c = std::clamp(-r_sat.dot(d_sun) / (dist_earth * dist_sun), -1.0, 1.0);
  const double c = std::acos(cos_c);  // separation of the two disks' centres
  if (c >= a + b) return 1.0;
  if (c <= b - a) return 0.0;                 // Sun's disk fully behind the Earth's
  if (c <= a - b) return 1.0 - (b * b) / (a * a);  // annular (Earth's disk inside the Sun's)
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double area = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                      b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - area / (kPi * a * a), 0.0, 1.0);
}

}  // namespace glint
