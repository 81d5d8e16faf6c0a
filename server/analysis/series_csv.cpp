#include "server/analysis/series_csv.hpp"

#include <charconv>
#include <fstream>

#include "dynamics/core/error.hpp"
#include "dynamics/time/epoch.hpp"

namespace glint::analysis {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(',', start);
    std::string c = line.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!c.empty() && c.back() == '\r') c.pop_back();
    cells.push_back(std::move(c));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return cells;
}

double number(const std::string& cell, const std::string& where) {
  double v = 0;
  const char* b = cell.data();
  if (!cell.empty() && cell[0] == '+') ++b;
  auto res = std::from_chars(b, cell.data() + cell.size(), v);
  if (res.ec != std::errc() || res.ptr != cell.data() + cell.size())
    throw InputError(ErrorCode::invalid_value, where, "expected a number, found '" + cell + "'");
  return v;
}

}  // namespace

CsvCurve read_series_csv(const std::string& path, const std::string& band) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(ErrorCode::file_not_found, path, "cannot open the light curve");
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    header = split(line);
    break;
  }
  if (header.empty()) throw InputError(ErrorCode::invalid_value, path, "empty file, expected a CSV header");
  const std::size_t none = header.size();
  std::size_t t_col = none, epoch_col = none, mag_col = none, sigma_col = none, phi_col = none, psi_col = none;
  CsvCurve c;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& h = header[i];
    if (h == "t_s") t_col = i;
    else if (h == "epoch_utc") epoch_col = i;
    else if (h == "p_phi_s") phi_col = i;
    else if (h == "p_psi_s") psi_col = i;
    else if (h.rfind("mag_", 0) == 0 && h.size() > 4 && !(h.size() > 6 && h.compare(h.size() - 6, 6, "_sigma") == 0))
      c.bands.push_back(h.substr(4));
  }
  const std::string where = path + " line " + std::to_string(line_no);
  if (t_col == none && epoch_col == none) throw InputError(ErrorCode::missing_field, where, "expected a t_s or epoch_utc column");
  if (c.bands.empty()) throw InputError(ErrorCode::missing_field, where, "expected at least one mag_<band> column");
  c.band = band.empty() ? c.bands.front() : band;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "mag_" + c.band) mag_col = i;
    if (header[i] == "mag_" + c.band + "_sigma") sigma_col = i;
  }
  if (mag_col == none) throw InputError(ErrorCode::missing_field, where, "no column mag_" + c.band);
  std::optional<Epoch> t0;
  bool all_sigma = sigma_col != none;
  std::vector<double> sig;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    const std::string at = path + " line " + std::to_string(line_no);
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw InputError(ErrorCode::invalid_value, at, std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    ++c.rows;
    if (cells[mag_col].empty()) {
      ++c.skipped;
      continue;
    }
    double t;
    if (t_col != none) {
      t = number(cells[t_col], at + ", t_s");
    } else {
      const Epoch e = parse_iso8601_utc(cells[epoch_col], at + ", epoch_utc");
      if (!t0) t0 = e;
      t = e - *t0;
    }
    c.series.t_s.push_back(t);
    c.series.y.push_back(number(cells[mag_col], at + ", mag_" + c.band));
    if (all_sigma) {
      if (cells[sigma_col].empty()) all_sigma = false;
      else sig.push_back(number(cells[sigma_col], at + ", mag_" + c.band + "_sigma"));
    }
    if (phi_col != none && !c.p_phi_s && !cells[phi_col].empty()) c.p_phi_s = number(cells[phi_col], at + ", p_phi_s");
    if (psi_col != none && !c.p_psi_s && !cells[psi_col].empty()) c.p_psi_s = number(cells[psi_col], at + ", p_psi_s");
  }
  // Errors are used only if every sample has a positive one (a zero sigma would be infinite weight).
  if (all_sigma && sig.size() == c.series.size()) {
    bool positive = true;
    for (double v : sig) positive = positive && v > 0.0;
    if (positive) c.series.sigma = std::move(sig);
  }
  check_series(c.series, path.c_str());
  return c;
}

}  // namespace glint::analysis
