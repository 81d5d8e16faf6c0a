#pragma once
// Orbit sources for the pipeline: the satellite's GCRS state at any epoch, in SI units.
//   Sgp4Orbit   — a TLE through SGP4/SDP4, TEME rotated to GCRS (frames.hpp)
//   KeplerOrbit — two-body motion from a GCRS state vector (for synthetic scenarios)
// Implementations are immutable and thread-safe.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>

#include "dynamics/core/constants.hpp"
#include "dynamics/orbit/sgp4.hpp"
#include "dynamics/orbit/tle.hpp"
#include "dynamics/time/epoch.hpp"
#include "dynamics/time/time_scales.hpp"

namespace glint {

struct StateGcrs {
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();    ///< [m] GCRS
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();  ///< [m/s] GCRS
};

class OrbitPropagator {
 public:
  virtual ~OrbitPropagator() = default;
  /// Geometric state at t. Throws ComputeError (e.g. Sgp4Error) where the model fails.
  virtual StateGcrs state_gcrs(const Epoch& t) const = 0;
  /// Reference epoch of the orbit (element-set epoch, or the state's epoch).
  virtual Epoch epoch() const = 0;
};

class Sgp4Orbit final : public OrbitPropagator {
 public:
  Sgp4Orbit(const Tle& tle, Sgp4Gravity gravity = Sgp4Gravity::wgs72, Sgp4Mode mode = Sgp4Mode::improved,
            std::shared_ptr<const EopTable> eop = nullptr);
  StateGcrs state_gcrs(const Epoch& t) const override;
  Epoch epoch() const override { return tle_.epoch; }
  /// Minutes since the element-set epoch in UTC (SGP4 counts UTC minutes: leap seconds between
  /// the epoch and t are removed).
  double tsince_min(const Epoch& t) const;
  /// Raw TEME state [m, m/s] at t.
  StateGcrs state_teme(const Epoch& t) const;
  const Sgp4& sgp4() const { return sgp4_; }
  const Tle& tle() const { return tle_; }

 private:
  Tle tle_;
  Sgp4 sgp4_;
  std::shared_ptr<const EopTable> eop_;
  double epoch_tai_minus_utc_s_;
};

class KeplerOrbit final : public OrbitPropagator {
 public:
  /// Bound two-body orbit from a GCRS state at `epoch` (InputError if not elliptic or r = 0).
  KeplerOrbit(const Epoch& epoch, const StateGcrs& state, double mu_m3s2 = kEarthGM_m3ps2);
  StateGcrs state_gcrs(const Epoch& t) const override;
  Epoch epoch() const override { return epoch_; }
  double period_s() const;

 private:
  Epoch epoch_;
  StateGcrs s0_;
  double mu_;
  double a_, n_;  // semi-major axis [m], mean motion [rad/s]
};

std::shared_ptr<const OrbitPropagator> make_orbit_from_tle(const Tle& tle, Sgp4Mode mode = Sgp4Mode::improved,
                                                           std::shared_ptr<const EopTable> eop = nullptr);
std::shared_ptr<const OrbitPropagator> make_orbit_from_state(const Epoch& epoch, const StateGcrs& state);

}  // namespace glint
