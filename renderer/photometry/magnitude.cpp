#include "renderer/photometry/magnitude.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "dynamics/core/error.hpp"

namespace glint::render {

namespace {
void require(bool ok, const char* what) {
  if (!ok) throw InternalError(std::string("apparent_magnitude: ") + what);
}
}  // namespace

double irradiance_ratio(double intensity_m2, double range_m, double sun_distance_m) {
  const double au_over_r = kAstronomicalUnit_m / sun_distance_m;
  return intensity_m2 * au_over_r * au_over_r / (range_m * range_m);
}

std::optional<Magnitude> apparent_magnitude(const Band& band, const PhotometryInput& in) {
  // (an unbiased Monte Carlo estimate of a faint epoch may fall below zero: no magnitude)
  require(std::isfinite(in.intensity_m2), "intensity_m2 must be finite");
  require(std::isfinite(in.intensity_sigma_m2) && in.intensity_sigma_m2 >= 0.0,
          "intensity_sigma_m2 must be finite and >= 0");
  require(std::isfinite(in.range_m) && in.range_m > 0.0, "range_m must be finite and > 0");
  require(std::isfinite(in.sun_distance_m) && in.sun_distance_m > 0.0, "sun_distance_m must be finite and > 0");
  require(in.sunlit_fraction >= 0.0 && in.sunlit_fraction <= 1.0, "sunlit_fraction must be in [0, 1]");
  require(!in.airmass || (std::isfinite(*in.airmass) && *in.airmass >= 1.0), "airmass must be >= 1");

  const double ratio = in.sunlit_fraction * irradiance_ratio(in.intensity_m2, in.range_m, in.sun_distance_m);
  if (!(ratio > 0.0)) return std::nullopt;
  Magnitude m;
  m.extinction_mag = in.airmass ? band.extinction_per_airmass * *in.airmass : 0.0;
  m.mag = band.sun_mag_1au - 2.5 * std::log10(ratio) + m.extinction_mag;
  // nu and the geometry scale I and sigma_I alike, so the relative error is that of I.
  m.sigma_mag = kPogson * in.intensity_sigma_m2 / in.intensity_m2;
  return m;
}

}  // namespace glint::render
