#include "server/output/visibility.hpp"

#include <cmath>
#include <stdexcept>

#include "dynamics/core/error.hpp"

namespace glint::server {

std::uint32_t visibility_flags(double nu, double el_deg, double sun_el_deg, const VisibilityLimits& lim) {
  if (!(nu >= 0.0 && nu <= 1.0)) throw InternalError("visibility_flags: sunlit fraction outside [0, 1]");
  if (!std::isfinite(el_deg) || !std::isfinite(sun_el_deg))
    throw InternalError("visibility_flags: non-finite elevation");
  std::uint32_t f = 0;
  if (nu == 0.0) f |= kFlagUmbra;
  else if (nu < 1.0) f |= kFlagPenumbra;
  if (el_deg < 0.0) f |= kFlagBelowHorizon;
  else if (el_deg < lim.min_elevation_deg) f |= kFlagBelowMinElevation;
  if (sun_el_deg > lim.max_sun_elevation_deg) f |= kFlagDaylight;
  return f;
}

BandSample make_band_sample(const render::Band& band, const render::PhotometryInput& in, bool rendered,
                            std::uint32_t& flags) {
  BandSample s;
  if (!rendered) {
    if (!(flags & kUnobservableFlags))
      throw InternalError("make_band_sample: an observable epoch must be rendered");
    return s;
  }
  s.intensity_m2 = in.intensity_m2;
  s.intensity_sigma_m2 = in.intensity_sigma_m2;
  if (flags & kUnobservableFlags) return s;
  auto m = render::apparent_magnitude(band, in);
  if (!m) {
    flags |= kFlagNoSignal;
    return s;
  }
  s.mag = m->mag;
  s.mag_sigma = m->sigma_mag;
  if (in.airmass) s.extinction_mag = m->extinction_mag;
  return s;
}

}  // namespace glint::server
