#pragma once

#include "dynamics/core/constants.hpp"
// Exponential atmosphere: ρ(h) = ρ0 exp(−(h − h0)/H) piecewise by altitude band, with the
// base altitudes, densities and scale heights of Vallado, "Fundamentals of Astrodynamics and
// Applications", Table 8-4 (CIRA-72 based, mean solar activity). Altitude is geocentric
// distance minus the WGS-84 equatorial radius (spherical Earth; ≤ 21 km low at the poles, which
// this model's own ±50 % uncertainty with solar activity dwarfs). Above 1000 km the last band
// is extended.
namespace glint {

/// Density [kg/m³] at altitude h [m]; 0 for h < 0 is refused by returning the sea-level value.
double exponential_atmosphere_density(double altitude_m);


}  // namespace glint
