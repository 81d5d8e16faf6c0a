#pragma once
// Test helper: the attitude layer's orbit environment on a circular two-body orbit, through the
// product path (KeplerOrbit + PropagatedEnvironment), for tests that need a simple known orbit.
#include <cmath>
#include <memory>

#include "dynamics/core/constants.hpp"
#include "dynamics/environment/propagated_environment.hpp"
#include "dynamics/orbit/orbit_propagator.hpp"

namespace glint::test {

/// Circular orbit of radius a_m and inclination i_rad (ascending node on +x, the satellite on
/// +x at t0): r = (a, 0, 0), v = sqrt(μ/a) (0, cos i, sin i).
inline std::shared_ptr<const OrbitEnvironment> circular_orbit_environment(const Epoch& t0, double a_m, double i_rad) {
  StateGcrs s;
  const double v = std::sqrt(kEarthGM_m3ps2 / a_m);
  s.r_m = {a_m, 0.0, 0.0};
  s.v_mps = {0.0, v * std::cos(i_rad), v * std::sin(i_rad)};
  return std::make_shared<PropagatedEnvironment>(make_orbit_from_state(t0, s));
}

}  // namespace glint::test
