#include "server/output/read_lightcurve.hpp"

#include <limits>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "server/output/csv_table.hpp"
#include "server/output/lightcurve_row.hpp"

namespace glint::server {

PlotSeries read_plot_series_csv(const std::string& path) {
  CsvTableReader csv(path, "light curve");
  const auto& header = csv.header();
  const std::size_t none = header.size(), t_col = csv.column("t_s"), flags_col = csv.column("flags"),
                    epoch_col = csv.column("epoch_utc");
  std::vector<std::size_t> mag_cols;
  PlotSeries s;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    if (h.rfind("mag_", 0) == 0 && (h.size() < 6 || h.compare(h.size() - 6, 6, "_sigma") != 0)) {
      mag_cols.push_back(c);
      s.bands.push_back(h.substr(4));
    }
  }
  if (t_col == none || flags_col == none)
    throw InputError(ErrorCode::missing_field, csv.where(), "expected columns t_s and flags (a Glint lightcurve.csv)");
  if (mag_cols.empty()) throw InputError(ErrorCode::missing_field, csv.where(), "no mag_<band> column");
  s.mag.resize(mag_cols.size());
  std::vector<std::string> cells;
  while (csv.next(cells)) {
    const std::string where = csv.where();
    if (s.t_s.empty() && epoch_col != none) s.start_utc = cells[epoch_col];
    s.t_s.push_back(parse_csv_number(cells[t_col], where + " t_s"));
    for (std::size_t b = 0; b < mag_cols.size(); ++b) {
      const std::string& cell = cells[mag_cols[b]];
      s.mag[b].push_back(cell.empty() ? std::numeric_limits<double>::quiet_NaN()
                                      : parse_csv_number(cell, where + " " + header[mag_cols[b]]));
    }
    try {
      s.flags.push_back(parse_flags(cells[flags_col]));
    } catch (const InputError& e) {
      throw InputError(e.code(), where + " flags", printable(e.message()));
    }
  }
  return s;
}

}  // namespace glint::server
