#pragma once
// Earth shadow: conical umbra/penumbra with a spherical Earth and a finite solar disk
// (Montenbruck & Gill, Satellite Orbits, 2000, §3.4.2). ν = 1 − (overlap of the Earth's and
// the Sun's apparent disks)/(Sun's disk area): 0 in umbra, 1 in full sun, continuous and
// monotonic in the disks' separation through the penumbra.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dynamics/core/constants.hpp"

namespace glint {

inline constexpr double kSunRadius_m = 6.96e8;         ///< M&G's value

/// Sunlit fraction at a satellite. r_sun_gcrs_m is the Sun's geocentric position (for the
/// illumination at the satellite use the Sun as seen from there, i.e. light-time corrected).
double sunlit_fraction(const Eigen::Vector3d& r_sat_gcrs_m, const Eigen::Vector3d& r_sun_gcrs_m);

}  // namespace glint
