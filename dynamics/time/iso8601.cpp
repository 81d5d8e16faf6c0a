// Strict ISO-8601 UTC parsing and printing for Epoch.
#include <erfa.h>

#include <cctype>
#include <cmath>
#include <cstdio>

#include "dynamics/core/error.hpp"
#include "dynamics/time/epoch.hpp"

namespace glint {
namespace {
constexpr const char* kForm = "expected an ISO-8601 UTC time like 2019-12-06T02:42:00.250Z";

[[noreturn]] void bad(const std::string& where, const std::string& text, const std::string& why) {
  throw InputError(ErrorCode::invalid_date, where, why + " in \"" + text + "\"; " + kForm);
}

int digits(const std::string& t, size_t pos, size_t n, const std::string& where) {
  if (pos + n > t.size()) bad(where, t, "text ends early");
  int v = 0;
  for (size_t i = pos; i < pos + n; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(t[i]))) bad(where, t, "non-digit at position " + std::to_string(i + 1));
    v = v * 10 + (t[i] - '0');
  }
  return v;
}

void expect(const std::string& t, size_t pos, char c, const std::string& where) {
  if (pos >= t.size() || t[pos] != c) bad(where, t, std::string("expected '") + c + "' at position " + std::to_string(pos + 1));
}
}  // namespace

Epoch parse_iso8601_utc(const std::string& t, const std::string& where) {
  int year = digits(t, 0, 4, where);
  expect(t, 4, '-', where);
  int month = digits(t, 5, 2, where);
  expect(t, 7, '-', where);
  int day = digits(t, 8, 2, where);
  if (t.size() <= 10 || (t[10] != 'T' && t[10] != 't')) bad(where, t, "expected 'T' at position 11");
  int hour = digits(t, 11, 2, where);
  expect(t, 13, ':', where);
  int minute = digits(t, 14, 2, where);
  expect(t, 16, ':', where);
  int second = digits(t, 17, 2, where);
  size_t pos = 19;
  double frac = 0.0;
  if (pos < t.size() && t[pos] == '.') {
    ++pos;
    double scale = 0.1;
    size_t start = pos;
    while (pos < t.size() && std::isdigit(static_cast<unsigned char>(t[pos]))) {
      frac += (t[pos] - '0') * scale;
      scale *= 0.1;
      ++pos;
    }
    if (pos == start) bad(where, t, "no digits after the decimal point");
    if (pos - start > 12) bad(where, t, "more than 12 fractional digits");
  }
  std::string zone = t.substr(pos);
  if (zone != "Z" && zone != "z" && zone != "+00:00") bad(where, t, "the time must end in Z (UTC)");
  if (year < 1960 || year > 2199) bad(where, t, "year must be within 1960-2199");
  try {
    return Epoch::from_utc(year, month, day, hour, minute, second, frac >= 1.0 ? 0.999999999999 : frac);
  } catch (const InputError& e) {
    bad(where, t, e.message());
  }
}

std::string format_iso8601_utc(const Epoch& epoch, int decimals) {
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  auto [u1, u2] = epoch.utc_jd();
  int y, m, d, ihmsf[4];
  if (eraD2dtf("UTC", decimals, u1, u2, &y, &m, &d, ihmsf) < 0)
    throw ComputeError(ErrorCode::time_conversion, "cannot format epoch as UTC");
  char buf[64];
  if (decimals == 0)
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02dZ", y, m, d, ihmsf[0], ihmsf[1], ihmsf[2]);
  else
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%0*dZ", y, m, d, ihmsf[0], ihmsf[1], ihmsf[2],
                  decimals, ihmsf[3]);
  return buf;
}

}  // namespace glint
