#include "server/output/read_lightcurve.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "server/output/lightcurve_row.hpp"

namespace glint::server {

namespace {
// Line without its end: files written on Windows (CRLF) read like ours (issue #11, item 22).
void strip_cr(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

std::vector<std::string> split_csv(const std::string& line) {
  // Our files never quote cells (no commas in any value); reject quoted input explicitly.
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    std::size_t end = line.find(',', start);
    cells.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return cells;
}

double parse_double(const std::string& cell, const std::string& where) {
  double v = 0;
  auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (res.ec != std::errc() || res.ptr != cell.data() + cell.size())
    throw InputError(ErrorCode::invalid_value, where, "expected a number, found '" + printable(cell) + "'");
  return v;
}
}  // namespace

PlotSeries read_plot_series_csv(const std::string& path) {
  check_input_file(path, path, "light curve");
  std::ifstream in(path);
  if (!in) throw InputError(ErrorCode::file_not_found, path, "cannot open the light curve");
  std::string line;
  if (!std::getline(in, line)) throw InputError(ErrorCode::invalid_value, path + " line 1", "empty file, expected a header");
  strip_cr(line);
  const auto header = split_csv(line);
  std::size_t t_col = header.size(), flags_col = header.size(), epoch_col = header.size();
  std::vector<std::size_t> mag_cols;
  PlotSeries s;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    if (h == "t_s") t_col = c;
    else if (h == "flags") flags_col = c;
    else if (h == "epoch_utc") epoch_col = c;
    else if (h.rfind("mag_", 0) == 0 && (h.size() < 6 || h.compare(h.size() - 6, 6, "_sigma") != 0)) {
      mag_cols.push_back(c);
      s.bands.push_back(h.substr(4));
    }
  }
  if (t_col == header.size() || flags_col == header.size())
    throw InputError(ErrorCode::missing_field, path + " line 1", "expected columns t_s and flags (a Glint lightcurve.csv)");
  if (mag_cols.empty()) throw InputError(ErrorCode::missing_field, path + " line 1", "no mag_<band> column");
  s.mag.resize(mag_cols.size());
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    strip_cr(line);
    if (line.empty()) continue;
    const auto cells = split_csv(line);
    const std::string where = path + " line " + std::to_string(line_no);
    if (cells.size() != header.size())
      throw InputError(ErrorCode::invalid_value, where,
                       "expected " + std::to_string(header.size()) + " cells, found " + std::to_string(cells.size()));
    if (s.t_s.empty() && epoch_col < cells.size()) s.start_utc = cells[epoch_col];
    s.t_s.push_back(parse_double(cells[t_col], where + " t_s"));
    for (std::size_t b = 0; b < mag_cols.size(); ++b) {
      const std::string& cell = cells[mag_cols[b]];
      s.mag[b].push_back(cell.empty() ? std::numeric_limits<double>::quiet_NaN()
                                      : parse_double(cell, where + " " + header[mag_cols[b]]));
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
