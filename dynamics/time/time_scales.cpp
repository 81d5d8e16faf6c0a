#include "dynamics/time/time_scales.hpp"

#include <erfa.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"

namespace glint {
namespace {
constexpr double kArcsecToRad = 4.848136811095359935899141e-6;
}

TimeScale parse_time_scale(const std::string& n, const std::string& where) {
  if (n == "utc") return TimeScale::utc;
  if (n == "tai") return TimeScale::tai;
  if (n == "tt") return TimeScale::tt;
  if (n == "tdb") return TimeScale::tdb;
  if (n == "ut1") return TimeScale::ut1;
  throw InputError(ErrorCode::invalid_value, where, "expected a time scale utc|tai|tt|tdb|ut1, got '" + n + "'");
}

const char* time_scale_name(TimeScale s) {
  switch (s) {
    case TimeScale::utc: return "utc";
    case TimeScale::tai: return "tai";
    case TimeScale::tt: return "tt";
    case TimeScale::tdb: return "tdb";
    case TimeScale::ut1: return "ut1";
  }
  return "?";
}

EopTable::EopTable(std::vector<EopRecord> r) : records_(std::move(r)) {
  for (size_t i = 1; i < records_.size(); ++i)
    if (!(records_[i].mjd_utc > records_[i - 1].mjd_utc))
      throw InputError(ErrorCode::invalid_file, "record " + std::to_string(i + 1), "EOP records must be sorted by strictly increasing MJD");
}

EopTable EopTable::from_file(const std::string& path) {
  check_input_file(path, path, "EOP table");
  std::ifstream f(path);
  if (!f) throw InputError(ErrorCode::file_not_found, path, "cannot open the EOP table");
  std::vector<EopRecord> recs;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    std::istringstream is(line);
    EopRecord r;
    if (!(is >> r.mjd_utc)) continue;
    if (!(is >> r.ut1_minus_utc_s))
      throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(n), "expected `mjd ut1_minus_utc_s [xp_arcsec yp_arcsec]`");
    if (std::fabs(r.ut1_minus_utc_s) > 1.0)
      throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(n), "UT1 − UTC must be within ±1 s (it is kept so by leap seconds)");
    double xp = 0, yp = 0;
    if (is >> xp) {
      if (!(is >> yp)) throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(n), "polar motion needs both xp and yp [arcsec]");
    }
    r.xp_rad = xp * kArcsecToRad;
    r.yp_rad = yp * kArcsecToRad;
    recs.push_back(r);
  }
  return EopTable(std::move(recs));
}

EopRecord EopTable::at(const Epoch& t) const {
  if (records_.empty()) return {};
  auto [u1, u2] = t.utc_jd();
  double mjd = (u1 - 2400000.5) + u2;
  if (mjd < records_.front().mjd_utc || mjd > records_.back().mjd_utc)
    throw InputError(ErrorCode::out_of_range, "eop", "epoch MJD " + std::to_string(mjd) + " outside the EOP table [" +
                                                std::to_string(records_.front().mjd_utc) + ", " +
                                                std::to_string(records_.back().mjd_utc) + "]");
  auto it = std::upper_bound(records_.begin(), records_.end(), mjd, [](double m, const EopRecord& r) { return m < r.mjd_utc; });
  if (it == records_.end()) return records_.back();
  const EopRecord& b = *it;
  const EopRecord& a = *(it - 1);
  double w = (mjd - a.mjd_utc) / (b.mjd_utc - a.mjd_utc);
  // Interpolate UT1 − TAI (continuous) rather than UT1 − UTC (jumps at leap seconds).
  auto dat_at = [](double m) {
    int y, mo, d; double fd, dat = 0;
    eraJd2cal(2400000.5, m, &y, &mo, &d, &fd);
    eraDat(y, mo, d, fd, &dat);
    return dat;
  };
  double ua = a.ut1_minus_utc_s - dat_at(a.mjd_utc), ub = b.ut1_minus_utc_s - dat_at(b.mjd_utc);
  EopRecord r;
  r.mjd_utc = mjd;
  r.ut1_minus_utc_s = ua + w * (ub - ua) + t.tai_minus_utc_s();
  r.xp_rad = a.xp_rad + w * (b.xp_rad - a.xp_rad);
  r.yp_rad = a.yp_rad + w * (b.yp_rad - a.yp_rad);
  return r;
}

EarthOrientation earth_orientation_at(const Epoch& t, const EopTable* eop) {
  if (!eop || eop->empty()) return {};
  EopRecord r = eop->at(t);
  return {r.ut1_minus_utc_s, r.xp_rad, r.yp_rad};
}

double tdb_minus_tt_s(const Epoch& t) {
  auto [tt1, tt2] = t.tt_jd();
  // UT1 only enters the diurnal term at the µs level: TT's fraction of day is good enough.
  double ut = std::fmod(tt2 + 0.5, 1.0);
  if (ut < 0) ut += 1.0;
  return eraDtdb(tt1, tt2, ut, 0.0, 0.0, 0.0);
}

std::pair<double, double> to_jd(const Epoch& t, TimeScale scale, double dut1) {
  auto tt = t.tt_jd();
  switch (scale) {
    case TimeScale::tt: return tt;
    case TimeScale::tai: return {tt.first, tt.second - kTtMinusTai_s / kSecondsPerDay};
    case TimeScale::tdb: return {tt.first, tt.second + tdb_minus_tt_s(t) / kSecondsPerDay};
    case TimeScale::utc: return t.utc_jd();
    case TimeScale::ut1: {
      auto [u1, u2] = t.utc_jd();
      double a, b;
      if (eraUtcut1(u1, u2, dut1, &a, &b) < 0) throw ComputeError(ErrorCode::time_conversion, "UTC to UT1 failed");
      return {a, b};
    }
  }
  return tt;
}

Epoch from_jd(double jd1, double jd2, TimeScale scale, double dut1) {
  double tt1 = jd1, tt2 = jd2;
  switch (scale) {
    case TimeScale::tt: break;
    case TimeScale::tai: eraTaitt(jd1, jd2, &tt1, &tt2); break;
    case TimeScale::tdb: {
      // TT = TDB − (TDB − TT); one fixed-point step is exact to < 1 ps.
      Epoch guess = Epoch::from_tt_jd(jd1, jd2);
      return Epoch::from_tt_jd(jd1, jd2) - tdb_minus_tt_s(guess);
    }
    case TimeScale::utc: {
      double a1, a2;
      if (eraUtctai(jd1, jd2, &a1, &a2) < 0) throw InputError(ErrorCode::invalid_date, "", "UTC Julian date outside ERFA's range");
      eraTaitt(a1, a2, &tt1, &tt2);
      break;
    }
    case TimeScale::ut1: {
      double u1, u2, a1, a2;
      if (eraUt1utc(jd1, jd2, dut1, &u1, &u2) < 0) throw InputError(ErrorCode::invalid_date, "", "UT1 Julian date outside ERFA's range");
      eraUtctai(u1, u2, &a1, &a2);
      eraTaitt(a1, a2, &tt1, &tt2);
      break;
    }
  }
  return Epoch::from_tt_jd(tt1, tt2);
}

}  // namespace glint

namespace glint {
namespace {
struct LeapTable {
  std::vector<std::int64_t> start_tt_s;  // TT whole seconds at which each ΔAT value starts
  std::vector<double> dat;
  Epoch first;
};
const LeapTable& leap_table() {
  static const LeapTable table = [] {
    LeapTable t;
    double prev = -1;
    for (int y = 1972; y <= 2100; ++y)
      for (int m = 1; m <= 12; ++m) {
        double dat = 0;
        if (eraDat(y, m, 1, 0.0, &dat) < 0) continue;
        if (dat != prev) {
          Epoch e = Epoch::from_utc(y, m, 1, 0, 0, 0);
          t.start_tt_s.push_back(e.tt_whole_seconds());
          t.dat.push_back(dat);
          prev = dat;
        }
      }
    t.first = Epoch::from_utc(1972, 1, 1, 0, 0, 0);
    return t;
  }();
  return table;
}
}  // namespace

double tai_minus_utc_fast_s(const Epoch& t) {
  const LeapTable& lt = leap_table();
  if (t < lt.first) return t.tai_minus_utc_s();
  auto it = std::upper_bound(lt.start_tt_s.begin(), lt.start_tt_s.end(), t.tt_whole_seconds());
  return lt.dat[static_cast<size_t>(it - lt.start_tt_s.begin()) - 1];
}

std::pair<double, double> ut1_jd_fast(const Epoch& t, double dut1) {
  auto [tt1, tt2] = t.tt_jd();
  return {tt1, tt2 - (kTtMinusTai_s + tai_minus_utc_fast_s(t) - dut1) / kSecondsPerDay};
}
}  // namespace glint
