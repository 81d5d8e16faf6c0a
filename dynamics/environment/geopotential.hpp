#pragma once
// Earth geopotential from a coefficient file of fully normalised C̄_nm, S̄_nm (assets/geopotential/,
// format: '#'-comments incl. "# GM_m3ps2 <value>" and "# R_ref_m <value>", then "n m C S" rows).
#include <Eigen/Core>

#include <string>

#include "dynamics/core/constants.hpp"
#include "dynamics/environment/spherical_harmonics.hpp"

namespace glint {

class Geopotential {
 public:
  /// Loads up to `max_degree` (throws InputError if the file has less, or is malformed).
  static Geopotential load(const std::string& path, int max_degree);
  /// Only the central term: U = GM/r.
  static Geopotential central(double gm = kEarthGM_m3ps2, double r_ref = 6378136.3);

  double potential(const Eigen::Vector3d& r_itrs_m) const;              ///< U [J/kg], U > 0
  Eigen::Vector3d acceleration(const Eigen::Vector3d& r_itrs_m) const;  ///< ∇U [m/s²] ITRS
  Eigen::Matrix3d gravity_gradient(const Eigen::Vector3d& r_itrs_m) const;  ///< ∂²U/∂r² [1/s²] ITRS
  int degree() const { return k_.degree; }
  double gm() const { return gm_; }

 private:
  HarmonicCoefficients k_;
  double gm_ = 0, r_ref_ = 0;
};

}  // namespace glint
