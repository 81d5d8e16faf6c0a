#pragma once
// The one table format of every table Glint prints: the light curve (lightcurve.csv/json),
// `glint geometry` and `glint attitude`. One shape, one no-value convention, one number text:
//   CSV:  a header line of column names (units in the names), then one line per row. Numbers
//         are the shortest text that reads back to the same double (number_format.hpp); a cell
//         with no value (absent, NaN or infinite) is empty; a flag set is its names joined by ';'.
//   JSON: {"format":"<name>/<version>", "columns":[...], <extra members>, "rows":[
//         {"<column>":<value>, ...}, ...], "metadata":{...}} — one object per row keyed by column,
//         no value is null, a flag set is an array of names.
// TableText only makes text (callers own the streams), so a writer can fill two formats at once.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace glint::server {

enum class TableFormat { csv, json };

class TableText {
 public:
  /// `format_name` e.g. "glint-geometry/1" (JSON only); `extra` are JSON members written after
  /// "columns", in order (e.g. {"bands", ["V", "R"]}).
  TableText(TableFormat format, std::string format_name, std::vector<std::string> columns,
            std::vector<std::pair<std::string, nlohmann::json>> extra = {});

  TableFormat format() const { return format_; }
  const std::vector<std::string>& columns() const { return columns_; }

  /// CSV: the header line. JSON: everything up to and including "rows":[.
  std::string head() const;
  /// CSV: nothing. JSON: the end of the rows and the "metadata" member.
  std::string tail(const nlohmann::json& metadata) const;

  /// One row appended to a string, cell by cell in column order.
  class Row {
   public:
    void number(const std::optional<double>& value);
    void text(const std::string& value);
    /// The names of the set bits of `bits` (bit i -> names[i]).
    void flag_set(std::uint32_t bits, const std::vector<std::string>& names);
    /// Ends the row (CSV: newline; JSON: closing brace); a row must have one cell per column.
    void end();

   private:
    friend class TableText;
    Row(const TableText& table, std::string& out) : t_(table), s_(out) {}
    void start_cell();
    const TableText& t_;
    std::string& s_;
    std::size_t c_ = 0;
  };
  /// Starts row `index` (0 first; JSON puts the separator before every row but the first).
  Row row(std::string& out, std::uint64_t index) const;

 private:
  TableFormat format_;
  std::string format_name_;
  std::vector<std::string> columns_;
  std::vector<std::pair<std::string, nlohmann::json>> extra_;
};

}  // namespace glint::server
