#include "server/output/table_writer.hpp"

#include "dynamics/core/error.hpp"

#include "server/output/number_format.hpp"

namespace glint::server {

TableText::TableText(TableFormat format, std::string format_name, std::vector<std::string> columns,
                     std::vector<std::pair<std::string, nlohmann::json>> extra)
    : format_(format), format_name_(std::move(format_name)), columns_(std::move(columns)), extra_(std::move(extra)) {}

std::string TableText::head() const {
  std::string s;
  if (format_ == TableFormat::csv) {
    for (std::size_t i = 0; i < columns_.size(); ++i) s += (i ? "," : "") + columns_[i];
    return s + '\n';
  }
  s = "{\"format\":" + nlohmann::json(format_name_).dump() + ",\n\"columns\":" + nlohmann::json(columns_).dump();
  for (const auto& [key, value] : extra_) s += ",\n" + nlohmann::json(key).dump() + ":" + value.dump();
  return s + ",\n\"rows\":[";
}

std::string TableText::tail(const nlohmann::json& metadata) const {
  if (format_ == TableFormat::csv) return {};
  return "\n],\n\"metadata\":" + metadata.dump(2) + "}\n";
}

TableText::Row TableText::row(std::string& out, std::uint64_t index) const {
  if (format_ == TableFormat::json) out += index ? ",\n" : "\n";
  return Row(*this, out);
}

void TableText::Row::start_cell() {
  if (c_ >= t_.columns_.size()) throw InternalError("table row: more cells than the " + std::to_string(t_.columns_.size()) + " columns");
  if (t_.format_ == TableFormat::csv) {
    if (c_) s_ += ',';
  } else {
    s_ += c_ ? ",\"" : "{\"";
    s_ += t_.columns_[c_];
    s_ += "\":";
  }
  ++c_;
}

void TableText::Row::number(const std::optional<double>& value) {
  start_cell();
  if (t_.format_ == TableFormat::csv) append_cell(s_, value);
  else append_json_number(s_, value);
}

void TableText::Row::text(const std::string& value) {
  start_cell();
  if (t_.format_ == TableFormat::csv) s_ += value;
  else s_ += nlohmann::json(value).dump();
}

void TableText::Row::flag_set(std::uint32_t bits, const std::vector<std::string>& names) {
  start_cell();
  const bool csv = t_.format_ == TableFormat::csv;
  if (!csv) s_ += '[';
  bool first = true;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (bits & (1u << i)) {
      if (!first) s_ += csv ? ";" : ",";
      if (csv) s_ += names[i];
      else s_ += "\"" + names[i] + "\"";
      first = false;
    }
  if (!csv) s_ += ']';
}

void TableText::Row::end() {
  if (c_ != t_.columns_.size())
    throw InternalError("table row: " + std::to_string(c_) + " cells for " + std::to_string(t_.columns_.size()) + " columns");
  s_ += t_.format_ == TableFormat::csv ? '\n' : '}';
}

}  // namespace glint::server
