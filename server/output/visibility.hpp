#pragma once
// The flags vocabulary applied in one place: which epochs are unobservable and why, and the
// per-band sample (magnitude or an empty cell) that goes with it. The pipeline computes the
// geometry and the rendered intensity; these functions decide what the row says.
#include <cstdint>

#include "renderer/photometry/band.hpp"
#include "renderer/photometry/magnitude.hpp"
#include "server/output/lightcurve_row.hpp"

namespace glint::server {

struct VisibilityLimits {
  double min_elevation_deg = 0.0;       ///< [deg] below it (but above 0): below_min_elevation
  double max_sun_elevation_deg = -12.0;  ///< [deg] Sun above it at the site: daylight (-12 = nautical twilight)
};

/// Flags from the geometry: umbra (nu == 0), penumbra (0 < nu < 1), below_horizon (el < 0),
/// below_min_elevation (0 <= el < min), daylight (Sun elevation > limit). Throws
/// InternalError for nu outside [0, 1] or non-finite angles.
std::uint32_t visibility_flags(double sunlit_fraction, double el_deg, double sun_el_deg, const VisibilityLimits& limits);

/// The sample of one band — the per-band rule. On an epoch flagged unobservable by the geometry
/// (kUnobservableFlags) every magnitude stays empty (the intensity is still reported if
/// `rendered`). Otherwise each band stands alone: a band with signal gets its magnitude, a
/// band whose irradiance is zero gets none and adds kFlagNoSignal to the epoch's `flags`
/// (one band of zero reflectance does not blank the others). `rendered` false: no intensity either.
BandSample make_band_sample(const render::Band& band, const render::PhotometryInput& in, bool rendered,
                            std::uint32_t& flags);

}  // namespace glint::server
