#pragma once
// Reading the CSV tables Glint writes (and others shaped like them) one row at a time: the
// light curve for `glint plot` and for `glint analyze`. One place for the rules every reader
// needs: only regular files under the text-file size limit (dynamics/util/input_file.hpp),
// '#' comment lines and blank lines skipped, CRLF line ends accepted, unquoted cells, every
// row as many cells as the header, and errors at "file line N" with printable text.
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace glint::server {

class CsvTableReader {
 public:
  /// Opens `path` and reads its header; `what` names the file kind in errors ("light curve").
  /// InputError if the file cannot be read or has no header line.
  CsvTableReader(const std::string& path, const std::string& what);

  const std::vector<std::string>& header() const { return header_; }
  /// Index of column `name`, or header().size() when absent.
  std::size_t column(const std::string& name) const;
  /// The next data row into `cells`; false at the end. InputError when the cell count differs
  /// from the header's.
  bool next(std::vector<std::string>& cells);
  /// "file line N" of the row last read (of the header before the first row).
  std::string where() const;

 private:
  std::string path_;
  std::ifstream in_;
  std::vector<std::string> header_;
  std::size_t line_no_ = 0;
};

/// A cell as a double (an optional leading '+' is accepted); InputError at `where` otherwise.
double parse_csv_number(const std::string& cell, const std::string& where);

}  // namespace glint::server
