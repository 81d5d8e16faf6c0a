#include "dynamics/orbit/orbit_propagator.hpp"

#include <cmath>

#include "dynamics/core/error.hpp"
#include "dynamics/frames/frames.hpp"

namespace glint {

Sgp4Orbit::Sgp4Orbit(const Tle& tle, Sgp4Gravity gravity, Sgp4Mode mode, std::shared_ptr<const EopTable> eop)
    : tle_(tle), sgp4_(tle.sgp4_elements(), gravity, mode), eop_(std::move(eop)),
      epoch_tai_minus_utc_s_(tai_minus_utc_fast_s(tle.epoch)) {}

double Sgp4Orbit::tsince_min(const Epoch& t) const {
  double dt_s = (t - tle_.epoch) - (tai_minus_utc_fast_s(t) - epoch_tai_minus_utc_s_);
  return dt_s / 60.0;
}

StateGcrs Sgp4Orbit::state_teme(const Epoch& t) const {
  TemeStateKm s = sgp4_.propagate_or_throw(tsince_min(t));
  StateGcrs out;
  out.r_m = Eigen::Vector3d(s.r_km[0], s.r_km[1], s.r_km[2]) * 1e3;
  out.v_mps = Eigen::Vector3d(s.v_kmps[0], s.v_kmps[1], s.v_kmps[2]) * 1e3;
  return out;
}

StateGcrs Sgp4Orbit::state_gcrs(const Epoch& t) const {
  StateGcrs teme = state_teme(t);
  // TEME and GCRS are both quasi-inertial: one rotation serves position and velocity (the
  // rotation's own rate, precession, changes v by < 1e-7 m/s).
  Eigen::Matrix3d m = CelestialFrames::shared().gcrs_from_teme(t, earth_orientation_at(t, eop_.get()));
  return {m * teme.r_m, m * teme.v_mps};
}

// ---------------------------------------------------------------- Kepler
KeplerOrbit::KeplerOrbit(const Epoch& epoch, const StateGcrs& s, double mu) : epoch_(epoch), s0_(s), mu_(mu) {
  double r = s.r_m.norm();
  if (!(r > 0.0)) throw InputError(ErrorCode::invalid_value, "state", "position must be non-zero");
  double energy = 0.5 * s.v_mps.squaredNorm() - mu / r;
  if (!(energy < 0.0))
    throw InputError(ErrorCode::invalid_value, "state", "the state is not a bound (elliptic) orbit: specific energy " +
                                                   std::to_string(energy) + " J/kg must be < 0");
  a_ = -mu / (2.0 * energy);
  n_ = std::sqrt(mu / (a_ * a_ * a_));
}

double KeplerOrbit::period_s() const { return 2.0 * 3.14159265358979323846 / n_; }

StateGcrs KeplerOrbit::state_gcrs(const Epoch& t) const {
  // Elliptic Kepler propagation with f and g functions in the eccentric-anomaly difference.
  const Eigen::Vector3d& r0v = s0_.r_m;
  const Eigen::Vector3d& v0v = s0_.v_mps;
  double r0 = r0v.norm();
  double sigma0 = r0v.dot(v0v) / std::sqrt(mu_);
  double dt = t - epoch_;
  double M = n_ * dt;
  // Solve  dE − (1 − r0/a) sin dE + σ0/√a (1 − cos dE) = M  (Newton)
  double sa = std::sqrt(a_);
  double k1 = 1.0 - r0 / a_, k2 = sigma0 / sa;
  double dE = M;
  for (int i = 0; i < 50; ++i) {
    double f = dE - k1 * std::sin(dE) + k2 * (1.0 - std::cos(dE)) - M;
    double fp = 1.0 - k1 * std::cos(dE) + k2 * std::sin(dE);
    double step = f / fp;
    dE -= step;
    if (std::fabs(step) < 1e-15 * std::max(1.0, std::fabs(dE))) break;
  }
  double r = a_ + (r0 - a_) * std::cos(dE) + sigma0 * sa * std::sin(dE);
  double f = 1.0 - a_ / r0 * (1.0 - std::cos(dE));
  double g = dt + std::sqrt(a_ * a_ * a_ / mu_) * (std::sin(dE) - dE);
  double fdot = -std::sqrt(mu_ * a_) / (r * r0) * std::sin(dE);
  double gdot = 1.0 - a_ / r * (1.0 - std::cos(dE));
  return {f * r0v + g * v0v, fdot * r0v + gdot * v0v};
}

std::shared_ptr<const OrbitPropagator> make_orbit_from_tle(const Tle& tle, Sgp4Mode mode, std::shared_ptr<const EopTable> eop) {
  return std::make_shared<Sgp4Orbit>(tle, Sgp4Gravity::wgs72, mode, std::move(eop));
}

std::shared_ptr<const OrbitPropagator> make_orbit_from_state(const Epoch& epoch, const StateGcrs& state) {
  return std::make_shared<KeplerOrbit>(epoch, state);
}

}  // namespace glint
