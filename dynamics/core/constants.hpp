#pragma once
// Physical and astronomical constants used by more than one module (SI units).
namespace glint {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kAstronomicalUnit_m = 149597870700.0;           ///< IAU 2012, exact
inline constexpr double kEarthEquatorialRadius_m = 6378137.0;           ///< WGS-84 (shadow, atmosphere, Earthshine)
inline constexpr double kEarthGM_m3ps2 = 3.986004418e14;                ///< [m^3/s^2] IERS 2010 / EGM96 GM of the Earth
inline constexpr double kEarthRotationRate_radps = 7.292115146706979e-5;  ///< [rad/s] d(ERA)/dt (IERS 2010)

}  // namespace glint
