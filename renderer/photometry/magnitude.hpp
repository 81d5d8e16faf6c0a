#pragma once
// Apparent magnitude from the renderer's radiant intensity.
//
// The renderer returns `intensity_m2` = I / E_sun: the radiant intensity toward the observer
// [W/sr] per unit solar irradiance at the object [W/m^2] (unit m^2/sr, written m2). Then
//   E / E_sun,1au = nu * intensity_m2 * (1 au / r)^2 / d^2
//   m = m_sun,b - 2.5 log10(E / E_sun,1au) + k_b X          (extinction optional)
//   sigma_m = (2.5 / ln 10) * sigma_I / I                   (first-order propagation)
// with r the Sun-object distance, d the observer range, nu the sunlit fraction, X the airmass.
// No magnitude exists when the irradiance is zero (umbra, or a rendered intensity of zero) or
// the rendered intensity is below zero (the path tracer's estimate is unbiased, so on a faint
// epoch its noise can carry it below zero): the result is then std::nullopt, never a sentinel.
#include <optional>

#include "dynamics/core/constants.hpp"
#include "renderer/photometry/band.hpp"

namespace glint::render {

inline constexpr double kPogson = 1.0857362047581294;          ///< 2.5 / ln 10

struct PhotometryInput {
  double intensity_m2 = 0.0;        ///< [m^2/sr] I / E_sun at the object, fully sunlit
  double intensity_sigma_m2 = 0.0;  ///< [m^2/sr] 1-sigma of intensity_m2 (Monte Carlo noise)
  double range_m = 0.0;             ///< [m] observer-object distance d
  double sun_distance_m = kAstronomicalUnit_m;  ///< [m] Sun-object distance r
  double sunlit_fraction = 1.0;     ///< [-] nu in [0, 1] (Earth shadow)
  std::optional<double> airmass;    ///< [-] X >= 1; absent: no extinction applied
};

struct Magnitude {
  double mag = 0.0;             ///< [mag] apparent magnitude, extinction included if applied
  double sigma_mag = 0.0;       ///< [mag] 1-sigma from intensity_sigma_m2
  double extinction_mag = 0.0;  ///< [mag] k_b X that was added (0 without airmass)
};

/// E / E_sun,1au for a fully sunlit object (see the header comment).
double irradiance_ratio(double intensity_m2, double range_m, double sun_distance_m);

/// The magnitude in `band`, or nullopt when nu * I <= 0. Throws InternalError for inputs no
/// pipeline should produce (non-finite intensity or σ, σ < 0, d or r <= 0, nu outside
/// [0, 1], airmass < 1).
std::optional<Magnitude> apparent_magnitude(const Band& band, const PhotometryInput& in);

}  // namespace glint::render
