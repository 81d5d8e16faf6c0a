#include "server/analysis/series_csv.hpp"

#include <cmath>

#include "dynamics/core/error.hpp"
#include "dynamics/time/epoch.hpp"
#include "server/output/csv_table.hpp"

namespace glint::analysis {

using server::CsvTableReader;
using server::parse_csv_number;

CsvCurve read_series_csv(const std::string& path, const std::string& band) {
  CsvTableReader csv(path, "light curve");
  const auto& header = csv.header();
  const std::size_t none = header.size(), t_col = csv.column("t_s"), epoch_col = csv.column("epoch_utc"),
                    phi_col = csv.column("p_phi_s"), psi_col = csv.column("p_psi_s");
  CsvCurve c;
  for (const std::string& h : header)
    if (h.rfind("mag_", 0) == 0 && h.size() > 4 && !(h.size() > 6 && h.compare(h.size() - 6, 6, "_sigma") == 0))
      c.bands.push_back(h.substr(4));
  const std::string where = csv.where();
  if (t_col == none && epoch_col == none) throw InputError(ErrorCode::missing_field, where, "expected a t_s or epoch_utc column");
  if (c.bands.empty()) throw InputError(ErrorCode::missing_field, where, "expected at least one mag_<band> column");
  c.band = band.empty() ? c.bands.front() : band;
  const std::size_t mag_col = csv.column("mag_" + c.band), sigma_col = csv.column("mag_" + c.band + "_sigma");
  if (mag_col == none) throw InputError(ErrorCode::missing_field, where, "no column mag_" + c.band);
  std::optional<Epoch> t0;
  const std::string sigma_name = "mag_" + c.band + "_sigma";
  bool all_sigma = sigma_col != none;
  if (!all_sigma) c.unweighted_because = "no " + sigma_name + " column";
  std::vector<double> sig;
  std::vector<std::string> cells;
  while (csv.next(cells)) {
    const std::string at = csv.where();
    ++c.rows;
    if (cells[mag_col].empty()) {
      ++c.skipped;
      continue;
    }
    double t;
    if (t_col != none) {
      t = parse_csv_number(cells[t_col], at + ", t_s");
    } else {
      const Epoch e = parse_iso8601_utc(cells[epoch_col], at + ", epoch_utc");
      if (!t0) t0 = e;
      t = e - *t0;
    }
    c.series.t_s.push_back(t);
    c.series.y.push_back(parse_csv_number(cells[mag_col], at + ", mag_" + c.band));
    if (sigma_col != none && !cells[sigma_col].empty()) {
      const double v = parse_csv_number(cells[sigma_col], at + ", " + sigma_name);
      if (!(v >= 0.0) || !std::isfinite(v))
        throw InputError(ErrorCode::invalid_value, at + ", " + sigma_name, "expected a finite 1-sigma error >= 0, found " + cells[sigma_col]);
      if (all_sigma && v == 0.0) {  // an infinite weight
        all_sigma = false;
        c.unweighted_because = at + " has " + sigma_name + " 0";
      }
      sig.push_back(v);
    } else if (all_sigma) {
      all_sigma = false;
      c.unweighted_because = at + " has no " + sigma_name;
    }
    if (phi_col != none && !c.p_phi_s && !cells[phi_col].empty()) c.p_phi_s = parse_csv_number(cells[phi_col], at + ", p_phi_s");
    if (psi_col != none && !c.p_psi_s && !cells[psi_col].empty()) c.p_psi_s = parse_csv_number(cells[psi_col], at + ", p_psi_s");
  }
  if (all_sigma) c.series.sigma = std::move(sig);
  check_series(c.series, path.c_str());
  return c;
}

}  // namespace glint::analysis
