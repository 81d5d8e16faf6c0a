#include "dynamics/time/epoch.hpp"

#include <erfa.h>

#include <cmath>
#include <cstdio>

#include "dynamics/core/error.hpp"

namespace glint {
namespace {
constexpr std::int64_t kMjdJ2000Day = 51544;  // MJD of 2000-01-01T00:00

double delta_at(int y, int m, int d, double fd, const std::string& where) {
  double dat = 0.0;
  int status = eraDat(y, m, d, fd, &dat);
  if (status < 0) throw InputError(ErrorCode::invalid_date, where, "date outside the leap-second table (ERFA eraDat status " + std::to_string(status) + ")");
  return dat;
}
}  // namespace

Epoch Epoch::from_tt_seconds(std::int64_t whole, double fraction) {
  double fl = std::floor(fraction);
  whole += static_cast<std::int64_t>(fl);
  fraction -= fl;
  if (fraction >= 1.0) {  // rounding of a tiny negative fraction
    fraction = 0.0;
    whole += 1;
  }
  return Epoch(whole, fraction);
}

Epoch Epoch::from_tt_jd(double jd1, double jd2) {
  // Split each part into whole days and day fraction before converting, to keep precision.
  double d1 = jd1 - kJ2000_jd;
  double w1 = std::floor(d1), w2 = std::floor(jd2);
  double days_whole = w1 + w2;
  double day_frac = (d1 - w1) + (jd2 - w2);
  double secs = day_frac * kSecondsPerDay;
  double sw = std::floor(secs);
  return from_tt_seconds(static_cast<std::int64_t>(days_whole) * 86400 + static_cast<std::int64_t>(sw), secs - sw);
}

Epoch Epoch::from_utc(int year, int month, int day, int hour, int minute, std::int64_t whole_second,
                      double fraction_of_second) {
  double djm0 = 0.0, djm = 0.0;
  if (eraCal2jd(year, month, day, &djm0, &djm) != 0)
    throw InputError(ErrorCode::invalid_date, "", "no such calendar date " + std::to_string(year) + "-" + std::to_string(month) + "-" + std::to_string(day));
  if (hour < 0 || hour > 23) throw InputError(ErrorCode::invalid_date, "", "hour must be 0-23, got " + std::to_string(hour));
  if (minute < 0 || minute > 59) throw InputError(ErrorCode::invalid_date, "", "minute must be 0-59, got " + std::to_string(minute));
  if (fraction_of_second < 0.0 || fraction_of_second >= 1.0)
    throw InputError(ErrorCode::invalid_date, "", "fraction of second must be in [0, 1)");
  double dat = delta_at(year, month, day, 0.0, "");
  int max_second = 59;
  if (hour == 23 && minute == 59) {
    // A leap second is allowed only where ERFA's table has one at the end of this day.
    double dat_next = delta_at(year, month, day, 0.0, "");
    int y2, m2, d2; double fd2;
    if (eraJd2cal(djm0, djm + 1.0, &y2, &m2, &d2, &fd2) == 0) dat_next = delta_at(y2, m2, d2, 0.0, "");
    if (dat_next - dat >= 0.5) max_second = 60;
  }
  if (whole_second < 0 || whole_second > max_second)
    throw InputError(ErrorCode::invalid_date, "", "second must be 0-" + std::to_string(max_second) + " at this time, got " + std::to_string(whole_second));
  if (year < 1972) {
    // Before 1972 ΔAT drifts within the day: evaluate at the time of day.
    double fd = (hour * 3600.0 + minute * 60.0 + whole_second + fraction_of_second) / kSecondsPerDay;
    dat = delta_at(year, month, day, fd, "");
  }
  std::int64_t mjd = static_cast<std::int64_t>(djm);
  std::int64_t whole = (mjd - kMjdJ2000Day) * 86400 + hour * 3600 + minute * 60 + whole_second - 43200;
  double dat_whole = std::floor(dat);
  return from_tt_seconds(whole + static_cast<std::int64_t>(dat_whole) + 32,
                         fraction_of_second + (dat - dat_whole) + (kTtMinusTai_s - 32.0));
}

std::pair<double, double> Epoch::tt_jd() const {
  std::int64_t days = whole_ >= 0 ? whole_ / 86400 : -((-whole_ + 86399) / 86400);
  std::int64_t rem = whole_ - days * 86400;
  return {kJ2000_jd + static_cast<double>(days), (static_cast<double>(rem) + frac_) / kSecondsPerDay};
}

std::pair<double, double> Epoch::utc_jd() const {
  auto [tt1, tt2] = tt_jd();
  double tai1, tai2, utc1, utc2;
  eraTttai(tt1, tt2, &tai1, &tai2);
  if (eraTaiutc(tai1, tai2, &utc1, &utc2) < 0) throw ComputeError(ErrorCode::time_conversion, "TAI to UTC failed");
  return {utc1, utc2};
}

double Epoch::tai_minus_utc_s() const {
  auto [u1, u2] = utc_jd();
  int y, m, d; double fd;
  if (eraJd2cal(u1, u2, &y, &m, &d, &fd) != 0) throw ComputeError(ErrorCode::time_conversion, "bad UTC date");
  double dat = 0.0;
  eraDat(y, m, d, fd, &dat);
  return dat;
}

Epoch Epoch::operator+(double seconds) const {
  double w = std::floor(seconds);
  return from_tt_seconds(whole_ + static_cast<std::int64_t>(w), frac_ + (seconds - w));
}

double Epoch::operator-(const Epoch& o) const {
  return static_cast<double>(whole_ - o.whole_) + (frac_ - o.frac_);
}

}  // namespace glint
