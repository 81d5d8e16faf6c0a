#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "dynamics/core/error.hpp"
#include "renderer/photometry/band.hpp"
#include "server/output/visibility.hpp"

using namespace glint;
using namespace glint::server;

TEST_CASE("Visibility flags follow the documented vocabulary", "[output]") {
  VisibilityLimits lim;
  lim.min_elevation_deg = 15.0;
  lim.max_sun_elevation_deg = -12.0;
  CHECK(visibility_flags(1.0, 40.0, -30.0, lim) == 0u);
  CHECK(visibility_flags(0.0, 40.0, -30.0, lim) == kFlagUmbra);
  CHECK(visibility_flags(0.3, 40.0, -30.0, lim) == kFlagPenumbra);
  CHECK(visibility_flags(1.0, -0.1, -30.0, lim) == kFlagBelowHorizon);
  CHECK(visibility_flags(1.0, 0.0, -30.0, lim) == kFlagBelowMinElevation);
  CHECK(visibility_flags(1.0, 14.9, -30.0, lim) == kFlagBelowMinElevation);
  CHECK(visibility_flags(1.0, 15.0, -30.0, lim) == 0u);
  CHECK(visibility_flags(1.0, 40.0, -11.9, lim) == kFlagDaylight);
  CHECK(visibility_flags(1.0, 40.0, -12.0, lim) == 0u);  // at the limit: still night
  CHECK(format_flags(visibility_flags(0.0, -5.0, 3.0, lim)) == "umbra;below_horizon;daylight");
  CHECK_THROWS_AS(visibility_flags(1.1, 40.0, -30.0, lim), glint::InternalError);
  CHECK_THROWS_AS(visibility_flags(1.0, std::nan(""), -30.0, lim), glint::InternalError);
}

TEST_CASE("Band samples: magnitude when observable, empty with a reason otherwise", "[output]") {
  const auto bands = render::load_bands(GLINT_ASSETS_DIR);
  const auto& v = render::find_band(bands, "V");
  render::PhotometryInput in;
  in.intensity_m2 = 1.0 / 3.0;
  in.intensity_sigma_m2 = 1e-3;
  in.range_m = 3.6e7;

  std::uint32_t flags = 0;
  BandSample s = make_band_sample(v, in, true, flags);
  REQUIRE(s.mag);
  CHECK(std::abs(*s.mag - 12.2143156406) < 1e-6);  // the hand value of test_photometry.cpp
  CHECK(*s.mag_sigma == Approx(render::kPogson * 3e-3).epsilon(1e-12));
  CHECK_FALSE(s.extinction_mag);  // no airmass given
  CHECK(flags == 0u);

  in.airmass = 2.0;
  s = make_band_sample(v, in, true, flags);
  CHECK(*s.extinction_mag == Approx(0.22).epsilon(1e-12));

  flags = kFlagBelowHorizon;  // rendered anyway: intensity kept, magnitude empty
  s = make_band_sample(v, in, true, flags);
  CHECK_FALSE(s.mag);
  CHECK(*s.intensity_m2 == in.intensity_m2);
  CHECK(flags == kFlagBelowHorizon);

  flags = 0;
  in.intensity_m2 = 0.0;  // nothing lit in view: no magnitude, and the reason is recorded
  in.intensity_sigma_m2 = 0.0;
  s = make_band_sample(v, in, true, flags);
  CHECK_FALSE(s.mag);
  CHECK(flags == kFlagNoSignal);

  flags = kFlagUmbra;  // not rendered in umbra: all cells empty
  s = make_band_sample(v, in, false, flags);
  CHECK_FALSE(s.mag);
  CHECK_FALSE(s.intensity_m2);
  flags = 0;
  CHECK_THROWS_AS(make_band_sample(v, in, false, flags), glint::InternalError);
}
