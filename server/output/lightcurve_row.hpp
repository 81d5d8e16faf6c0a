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
/// "no_signal": in at least one band the rendered intensity is exactly 0 -> that band's
/// magnitude is empty; bands with signal keep theirs (the per-band rule, visibility.hpp).
inline constexpr std::uint32_t kFlagNoSignal = 1u << 5;
/// "noise_target_missed": an adaptive render ended with σ above its target in some band
/// (magnitudes kept, their σ is the honest, larger one).
inline constexpr std::uint32_t kFlagNoiseTargetMissed = 1u << 6;
/// "decayed": the orbit cannot be propagated to this epoch (SGP4 reports decay); this and every
/// later epoch are kept as rows with no geometry and no magnitude (rows are never dropped).
inline constexpr std::uint32_t kFlagDecayed = 1u << 7;
inline constexpr std::uint32_t kAllFlags = (1u << 8) - 1;
/// Flags that make the whole epoch unobservable: every magnitude is empty.
inline constexpr std::uint32_t kUnobservableFlags =
    kFlagUmbra | kFlagBelowHorizon | kFlagBelowMinElevation | kFlagDaylight | kFlagDecayed;

/// The flag names in bit order ("umbra", "penumbra", ...).
const std::vector<std::string>& flag_names();
/// "umbra;below_horizon" (bit order, ';'-separated; empty string for 0).
std::string format_flags(std::uint32_t flags);
/// Inverse of format_flags; throws InputError for an unknown name.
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

/// A column name without building a string per row: prefix + band (or extra name) + suffix.
struct ColumnName {
  const char* prefix = "";
  const std::string* middle = nullptr;  ///< band name or extra column name, if any
  const char* suffix = "";
  std::string str() const { return prefix + (middle ? *middle : std::string()) + suffix; }
};

/// The light-curve column order, encoded once: calls, in output order,
///   v.epoch(name, row)   the epoch_utc column (text),
///   v.value(name, x)     every numeric column (std::optional<double>; nullopt or NaN = no value),
///   v.flags(name, row)   the flags column,
/// with the values of `row`, or only the names if `row` is null (headers, column lists).
/// The header, the CSV line and the JSON object are all visitors of this one function.
template <class Visitor>
void visit_columns(const LightCurveLayout& layout, const LightCurveRow* row, Visitor& v) {
  using O = std::optional<double>;
  const auto& bands = layout.bands;
  v.epoch(ColumnName{"epoch_utc"}, row);
  v.value(ColumnName{"t_s"}, row ? O(row->t_s) : O());
  for (std::size_t b = 0; b < bands.size(); ++b) {
    v.value(ColumnName{"mag_", &bands[b]}, row ? row->bands[b].mag : O());
    v.value(ColumnName{"mag_", &bands[b], "_sigma"}, row ? row->bands[b].mag_sigma : O());
    v.value(ColumnName{"intensity_", &bands[b], "_m2"}, row ? row->bands[b].intensity_m2 : O());
  }
  v.value(ColumnName{"phase_angle_deg"}, row ? O(row->phase_angle_deg) : O());
  v.value(ColumnName{"range_m"}, row ? O(row->range_m) : O());
  v.value(ColumnName{"az_deg"}, row ? O(row->az_deg) : O());
  v.value(ColumnName{"el_deg"}, row ? O(row->el_deg) : O());
  v.value(ColumnName{"airmass"}, row ? row->airmass : O());
  v.value(ColumnName{"sunlit_fraction"}, row ? O(row->sunlit_fraction) : O());
  static constexpr const char* kSun[3] = {"sun_dir_body_x", "sun_dir_body_y", "sun_dir_body_z"};
  static constexpr const char* kObs[3] = {"obs_dir_body_x", "obs_dir_body_y", "obs_dir_body_z"};
  static constexpr const char* kQ[4] = {"q_w", "q_x", "q_y", "q_z"};
  for (int k = 0; k < 3; ++k) v.value(ColumnName{kSun[k]}, row ? O(row->sun_dir_body[k]) : O());
  for (int k = 0; k < 3; ++k) v.value(ColumnName{kObs[k]}, row ? O(row->obs_dir_body[k]) : O());
  for (int k = 0; k < 4; ++k) v.value(ColumnName{kQ[k]}, row ? O(row->q_BN[k]) : O());
  v.flags(ColumnName{"flags"}, row);
  // Added columns (after the contract prefix, so positional readers of the contract keep working).
  for (std::size_t b = 0; b < bands.size(); ++b)
    v.value(ColumnName{"intensity_", &bands[b], "_sigma_m2"}, row ? row->bands[b].intensity_sigma_m2 : O());
  for (std::size_t b = 0; b < bands.size(); ++b)
    v.value(ColumnName{"extinction_", &bands[b], "_mag"}, row ? row->bands[b].extinction_mag : O());
  static constexpr const char* kOmega[3] = {"omega_body_x_rad_s", "omega_body_y_rad_s", "omega_body_z_rad_s"};
  for (int k = 0; k < 3; ++k) v.value(ColumnName{kOmega[k]}, row ? O(row->omega_body_rad_s[k]) : O());
  for (std::size_t e = 0; e < layout.extra_columns.size(); ++e)
    v.value(ColumnName{"", &layout.extra_columns[e]}, row ? O(row->extra[e]) : O());
}

/// Column names in output order: the issue-7 contract prefix, then the added columns.
std::vector<std::string> lightcurve_columns(const LightCurveLayout& layout);

/// The row contract every sink enforces: one sample per band and one value per extra column,
/// known flag bits, no magnitude on an unobservable epoch, and a reason flag for every missing
/// magnitude (an unobservable flag, or no_signal for that band). Throws InternalError (a bug in the pipeline, not bad input) naming the row.
void check_row(const LightCurveLayout& layout, const LightCurveRow& row);

}  // namespace glint::server
