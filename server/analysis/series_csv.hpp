#pragma once
// Reads a light curve for analysis from any CSV with a header: time from `t_s` (seconds) or
// `epoch_utc` (ISO-8601, converted to seconds from the first row), values from `mag_<band>`,
// errors from `mag_<band>_sigma` if present (used as weights only if every row has a positive
// one; a negative one is an error, and `unweighted_because` says why weights were not used). Rows with an empty value (unobservable epochs in
// Glint's output) are skipped; '#' lines are comments. The true tumbling periods are taken from
// `p_phi_s` / `p_psi_s` columns when present (Glint's simulate output has them).
#include <optional>
#include <string>
#include <vector>

#include "server/analysis/time_series.hpp"

namespace glint::analysis {

struct CsvCurve {
  std::string band;
  TimeSeries series;
  std::size_t rows = 0, skipped = 0;  ///< data rows read, rows without a value
  std::optional<double> p_phi_s, p_psi_s;
  std::vector<std::string> bands;     ///< every mag_<band> column found
  /// Empty if series.sigma holds every row's error; else why the fit is unweighted (no sigma
  /// column, or the first row whose sigma is empty or zero).
  std::string unweighted_because;
};

/// `band` empty: the first mag_<band> column. InputError naming the file and line on failure.
CsvCurve read_series_csv(const std::string& path, const std::string& band = "");

}  // namespace glint::analysis
