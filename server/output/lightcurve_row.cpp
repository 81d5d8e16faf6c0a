#include "server/output/lightcurve_row.hpp"

#include <stdexcept>

#include "dynamics/core/error.hpp"

namespace glint::server {

const std::vector<std::string>& flag_names() {
  static const std::vector<std::string> names = {"umbra",      "penumbra", "below_horizon", "below_min_elevation",
                                                 "daylight", "no_signal", "noise_target_missed", "decayed"};
  return names;
}

std::string format_flags(std::uint32_t flags) {
  std::string s;
  const auto& names = flag_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (flags & (1u << i)) s += (s.empty() ? "" : ";") + names[i];
  return s;
}

std::uint32_t parse_flags(const std::string& text) {
  std::uint32_t flags = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string::npos) end = text.size();
    const std::string name = text.substr(start, end - start);
    const auto& names = flag_names();
    std::size_t i = 0;
    while (i < names.size() && names[i] != name) ++i;
    if (i == names.size()) throw InputError(ErrorCode::invalid_value, "flags", "unknown light-curve flag '" + name + "'");
    flags |= 1u << i;
    start = end + 1;
  }
  return flags;
}

std::vector<std::string> lightcurve_columns(const LightCurveLayout& layout) {
  struct Names {
    std::vector<std::string> c;
    void epoch(const ColumnName& n, const LightCurveRow*) { c.push_back(n.str()); }
    void value(const ColumnName& n, const std::optional<double>&) { c.push_back(n.str()); }
    void flags(const ColumnName& n, const LightCurveRow*) { c.push_back(n.str()); }
  } names;
  visit_columns(layout, nullptr, names);
  return std::move(names.c);
}

void check_row(const LightCurveLayout& layout, const LightCurveRow& row) {
  auto fail = [&](const std::string& what) {
    throw InternalError("light-curve row " + std::to_string(row.index) + ": " + what);
  };
  if (row.bands.size() != layout.bands.size()) fail("expected " + std::to_string(layout.bands.size()) + " band samples");
  if (row.extra.size() != layout.extra_columns.size())
    fail("expected " + std::to_string(layout.extra_columns.size()) + " extra values");
  if (row.flags & ~kAllFlags) fail("unknown flag bits");
  const bool unobservable = (row.flags & kUnobservableFlags) != 0;
  for (std::size_t b = 0; b < row.bands.size(); ++b) {
    const auto& s = row.bands[b];
    if (unobservable && s.mag)
      fail("magnitude in band " + layout.bands[b] + " on an epoch flagged " + format_flags(row.flags & kUnobservableFlags));
    if (!unobservable && !s.mag && !(row.flags & kFlagNoSignal))
      fail("no magnitude in band " + layout.bands[b] + " and no reason flag");
  }
}

}  // namespace glint::server
