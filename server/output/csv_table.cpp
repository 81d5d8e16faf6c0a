#include "server/output/csv_table.hpp"

#include <charconv>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"

namespace glint::server {
namespace {

void split(const std::string& line, std::vector<std::string>& cells) {
  cells.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(',', start);
    cells.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

// The next line that is neither blank nor a '#' comment, without its CR (files from Windows).
bool next_line(std::ifstream& in, std::string& line, std::size_t& line_no) {
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] != '#') return true;
  }
  return false;
}

}  // namespace

CsvTableReader::CsvTableReader(const std::string& path, const std::string& what) : path_(path) {
  check_input_file(path, path, what);
  in_.open(path, std::ios::binary);
  if (!in_) throw InputError(ErrorCode::file_not_found, path, "cannot open the " + what + " '" + printable(path) + "'");
  std::string line;
  if (!next_line(in_, line, line_no_)) throw InputError(ErrorCode::invalid_value, path, "empty file, expected a CSV header");
  split(line, header_);
}

std::size_t CsvTableReader::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  return header_.size();
}

bool CsvTableReader::next(std::vector<std::string>& cells) {
  std::string line;
  if (!next_line(in_, line, line_no_)) return false;
  split(line, cells);
  if (cells.size() != header_.size())
    throw InputError(ErrorCode::invalid_value, where(),
                     "expected " + std::to_string(header_.size()) + " cells as in the header, found " + std::to_string(cells.size()));
  return true;
}

std::string CsvTableReader::where() const { return path_ + " line " + std::to_string(line_no_); }

double parse_csv_number(const std::string& cell, const std::string& where) {
  double v = 0;
  const char* b = cell.data();
  if (!cell.empty() && cell[0] == '+') ++b;
  const auto res = std::from_chars(b, cell.data() + cell.size(), v);
  if (cell.empty() || res.ec != std::errc() || res.ptr != cell.data() + cell.size())
    throw InputError(ErrorCode::invalid_value, where, "expected a number, found '" + printable(cell) + "'");
  return v;
}

}  // namespace glint::server
