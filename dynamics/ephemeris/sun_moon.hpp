#pragma once
// Geocentric Sun and Moon from ERFA: eraEpv00 (Earth's heliocentric and barycentric state,
// BCRS/ICRS axes, ~km accuracy over 1900–2100) and eraMoon98 (Meeus' simplified ELP, ~10″).
// Positions are geometric (no light time, no aberration) at the instant, in metres, with
// GCRS axes (identical to the ICRS axes for these purposes).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dynamics/core/constants.hpp"
#include "dynamics/time/epoch.hpp"

namespace glint {

inline constexpr double kSpeedOfLight_mps = 299792458.0;

/// Geometric geocentric Sun [m], GCRS axes.
Eigen::Vector3d sun_position_gcrs_m(const Epoch& t);
/// Geometric geocentric Moon [m], GCRS axes.
Eigen::Vector3d moon_position_gcrs_m(const Epoch& t);

/// Earth's barycentric position and the Sun's barycentric position [m] (ICRS axes) at t.
struct BarycentricSunEarth {
  Eigen::Vector3d earth_m, earth_mps;
  Eigen::Vector3d sun_m, sun_mps;
};
BarycentricSunEarth barycentric_sun_earth(const Epoch& t);

}  // namespace glint
