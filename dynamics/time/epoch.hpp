#pragma once
// Epoch: one instant, with no time scale inside. Stored as TT seconds since J2000.0
// (2000-01-01T12:00:00 TT) split into whole seconds and a fraction in [0, 1), which keeps
// sub-nanosecond resolution over millennia. Scales are named only at conversion.
#include <cstdint>
#include <string>
#include <utility>

namespace glint {

class Epoch {
 public:
  Epoch() = default;

  /// TT seconds since J2000.0 as whole + fraction (any fraction; normalised).
  static Epoch from_tt_seconds(std::int64_t whole, double fraction = 0.0);
  /// Two-part TT Julian date (ERFA convention; any split).
  static Epoch from_tt_jd(double jd1, double jd2);
  /// Calendar UTC (leap seconds from ERFA; second may be in [60, 61) on a leap-second day).
  /// Throws InputError(ErrorCode::invalid_date) for an impossible date.
  static Epoch from_utc(int year, int month, int day, int hour, int minute, std::int64_t whole_second,
                        double fraction_of_second = 0.0);

  std::int64_t tt_whole_seconds() const { return whole_; }
  double tt_fraction() const { return frac_; }
  /// TT seconds since J2000 as one double (fine for differences, not for storage).
  double tt_seconds() const { return static_cast<double>(whole_) + frac_; }
  /// Two-part TT Julian date: first = 2451545.0 + whole days, second = remainder in days.
  std::pair<double, double> tt_jd() const;
  /// Two-part UTC quasi Julian date in ERFA's convention (for eraUtcut1, eraD2dtf).
  std::pair<double, double> utc_jd() const;
  /// TAI − UTC at this instant [s] (ERFA's leap-second table).
  double tai_minus_utc_s() const;

  Epoch operator+(double seconds) const;
  Epoch operator-(double seconds) const { return *this + (-seconds); }
  /// Difference in seconds (exact to the resolution of the fractions).
  double operator-(const Epoch& other) const;
  bool operator<(const Epoch& o) const { return whole_ < o.whole_ || (whole_ == o.whole_ && frac_ < o.frac_); }
  bool operator==(const Epoch& o) const { return whole_ == o.whole_ && frac_ == o.frac_; }
  bool operator!=(const Epoch& o) const { return !(*this == o); }
  bool operator<=(const Epoch& o) const { return !(o < *this); }

 private:
  Epoch(std::int64_t whole, double frac) : whole_(whole), frac_(frac) {}
  std::int64_t whole_ = 0;  ///< [s] TT since J2000.0, whole part
  double frac_ = 0.0;       ///< [s] fraction in [0, 1)
};

inline constexpr double kTtMinusTai_s = 32.184;
inline constexpr double kJ2000_jd = 2451545.0;
inline constexpr double kSecondsPerDay = 86400.0;

/// Parses strict ISO-8601 UTC: YYYY-MM-DDTHH:MM:SS[.fff…]Z (the trailing Z is required;
/// "+00:00" is accepted too). Throws InputError(ErrorCode::invalid_date, where, …) naming what is wrong.
Epoch parse_iso8601_utc(const std::string& text, const std::string& where = "");
/// Formats as YYYY-MM-DDTHH:MM:SS.fffZ with `decimals` fractional digits (0–9).
std::string format_iso8601_utc(const Epoch& epoch, int decimals = 3);

}  // namespace glint
