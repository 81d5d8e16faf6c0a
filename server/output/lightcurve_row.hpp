#pragma once
// One epoch of a light curve as the simulate pipeline hands it to the writers. Plain data:
// the pipeline fills it, server/output formats it (docs/outputs.md is the column contract).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/time/epoch.hpp"

namespace glint::server {

/// Visibility flags of an epoch (bits of LightCurveRow::flags). Names, in bit order, are the
/// `flags` vocabulary of the outputs.
inline constexpr std::uint32_t kFlagUmbra = 1u << 0;              ///< "umbra": Earth umbra, nu = 0 -> no magnitude
inline constexpr std::uint32_t kFlagPenumbra = 1u << 1;           ///< "penumbra": 0 < nu < 1, scaled by nu (observable)
inline constexpr std::uint32_t kFlagBelowHorizon = 1u << 2;       ///< "below_horizon": elevation < 0 -> no magnitude
inline constexpr std::uint32_t kFlagBelowMinElevation = 1u << 3;  ///< "below_min_elevation": 0 <= el < minimum -> none
inline constexpr std::uint32_t kFlagDaylight = 1u << 4;  ///< "daylight": Sun above the site's limit -> no magnitude
inline constexpr std::uint32_t kFlagNoSignal = 1u << 5;  ///< "no_signal": rendered intensity exactly 0 -> none
inline constexpr std::uint32_t kFlagNoiseTargetMissed = 1u << 6;  ///< "noise_target_missed": adaptive render's σ above
                                                                   ///< its target (magnitude kept, σ honest)
inline constexpr std::uint32_t kAllFlags = (1u << 7) - 1;
/// Flags that make an epoch unobservable: its magnitude cells must be empty.
inline constexpr std::uint32_t kUnobservableFlags =
    kFlagUmbra | kFlagBelowHorizon | kFlagBelowMinElevation | kFlagDaylight | kFlagNoSignal;

/// The flag names in bit order ("umbra", "penumbra", ...).
const std::vector<std::string>& flag_names();
/// "umbra;below_horizon" (bit order, ';'-separated; empty string for 0).
std::string format_flags(std::uint32_t flags);
/// Inverse of format_flags; throws std::invalid_argument for an unknown name.
std::uint32_t parse_flags(const std::string& text);

/// Per band values of one epoch. Absent values are written as empty CSV cells / JSON null.
struct BandSample {
  std::optional<double> mag;                 ///< [mag] apparent magnitude (empty if unobservable)
  std::optional<double> mag_sigma;           ///< [mag] 1-sigma of mag
  std::optional<double> intensity_m2;        ///< [m^2/sr] I / E_sun (radiant intensity per solar irradiance)
  std::optional<double> intensity_sigma_m2;  ///< [m^2/sr] 1-sigma of intensity_m2
  std::optional<double> extinction_mag;      ///< [mag] k_b X added to mag (empty: not applied)
};

struct LightCurveRow {
  std::uint64_t index = 0;  ///< epoch index from 0: the output order
  Epoch epoch;              ///< epoch of the observation (reception time at the site)
  double t_s = 0.0;         ///< [s] since the first epoch
  std::vector<BandSample> bands;  ///< one per LightCurveLayout::bands, same order
  double phase_angle_deg = 0.0;   ///< [deg] Sun-object-observer angle
  double range_m = 0.0;           ///< [m] observer-object distance
  double az_deg = 0.0;            ///< [deg] topocentric azimuth, from north through east
  double el_deg = 0.0;            ///< [deg] topocentric elevation
  std::optional<double> airmass;  ///< [-] empty below the horizon
  double sunlit_fraction = 1.0;   ///< [-] nu in [0, 1]
  std::array<double, 3> sun_dir_body{};  ///< unit vector object->Sun, body frame B
  std::array<double, 3> obs_dir_body{};  ///< unit vector object->observer, body frame B
  std::array<double, 4> q_BN{1, 0, 0, 0};    ///< (w, x, y, z), v_B = R(q_BN) v_N
  std::array<double, 3> omega_body_rad_s{};  ///< [rad/s] omega_B, body rate relative to N in B
  std::uint32_t flags = 0;                   ///< kFlag* bits
  std::vector<double> extra;  ///< one per LightCurveLayout::extra_columns (NaN -> empty cell)
};

/// The shape of a light-curve table.
struct LightCurveLayout {
  std::vector<std::string> bands;          ///< band names, e.g. {"V", "R"}
  std::vector<std::string> extra_columns;  ///< names with units, e.g. "tumble_P_phi_s"
};

/// Column names in output order: the issue-7 contract prefix, then the added columns.
std::vector<std::string> lightcurve_columns(const LightCurveLayout& layout);

}  // namespace glint::server
