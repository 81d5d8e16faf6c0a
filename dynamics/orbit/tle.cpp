// Strict TLE parsing. Columns are 1-based in messages, as in the format's documentation.
#include "dynamics/orbit/tle.hpp"

#include <erfa.h>

#include <cctype>
#include <cmath>
#include <sstream>

#include "dynamics/core/error.hpp"

namespace glint {
namespace {
constexpr double kPi = 3.14159265358979323846;

struct LineCtx {
  const std::string& text;
  int line_no;   // 1 or 2 (element line)
  int file_line; // line number in the source
  const std::string& source;
};

std::string where_of(const LineCtx& c, int c0, int c1) {
  std::string w = c.source.empty() ? "" : c.source + ": ";
  w += "tle line " + std::to_string(c.line_no);
  if (c.file_line != c.line_no) w += " (line " + std::to_string(c.file_line) + " of the input)";
  w += c0 == c1 ? ", column " + std::to_string(c0) : ", columns " + std::to_string(c0) + "-" + std::to_string(c1);
  return w;
}

std::string field(const LineCtx& c, int c0, int c1) { return c.text.substr(c0 - 1, c1 - c0 + 1); }

[[noreturn]] void fail(const LineCtx& c, int c0, int c1, const std::string& expected) {
  throw InputError(ErrorCode::invalid_tle, where_of(c, c0, c1), "expected " + expected + ", got '" + field(c, c0, c1) + "'");
}

void expect_char(const LineCtx& c, int col, char ch, const std::string& what) {
  if (c.text[col - 1] != ch) fail(c, col, col, what);
}

bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }

// Right-justified unsigned integer: leading blanks, then at least one digit.
int uint_field(const LineCtx& c, int c0, int c1, const std::string& what, bool allow_blank = false) {
  std::string f = field(c, c0, c1);
  size_t i = 0;
  while (i < f.size() && f[i] == ' ') ++i;
  if (i == f.size()) {
    if (allow_blank) return 0;
    fail(c, c0, c1, what + " (right-justified digits)");
  }
  int v = 0;
  for (; i < f.size(); ++i) {
    if (!is_digit(f[i])) fail(c, c0, c1, what + " (right-justified digits)");
    v = v * 10 + (f[i] - '0');
  }
  return v;
}

// Fixed-point decimal "NNN.NNNN" with leading blanks and the point at a fixed column.
double fixed_field(const LineCtx& c, int c0, int c1, int point_col, const std::string& what) {
  std::string f = field(c, c0, c1);
  int p = point_col - c0;
  const std::string form = what + " as " + std::string(static_cast<size_t>(p), 'N') + "." +
                           std::string(f.size() - static_cast<size_t>(p) - 1, 'N') + " (blank-padded on the left)";
  if (f[static_cast<size_t>(p)] != '.') fail(c, c0, c1, form);
  size_t i = 0;
  while (i < static_cast<size_t>(p) && f[i] == ' ') ++i;
  for (size_t k = i; k < f.size(); ++k)
    if (k != static_cast<size_t>(p) && !is_digit(f[k])) fail(c, c0, c1, form);
  if (i == static_cast<size_t>(p) && p > 0 && f.size() == static_cast<size_t>(p) + 1) fail(c, c0, c1, form);
  return std::strtod(f.c_str() + i, nullptr);
}

// Implied-decimal exponent field " NNNNN-N" (sign, 5 mantissa digits, exponent sign, digit):
// value = ±0.NNNNN × 10^(±N).
double exp_field(const LineCtx& c, int c0, const std::string& what, double& mantissa, int& exponent) {
  std::string f = field(c, c0, c0 + 7);
  const std::string form = what + " as ±NNNNN±N (implied leading decimal point, e.g. ' 12345-4' = 0.12345e-4)";
  char s = f[0];
  if (s != ' ' && s != '+' && s != '-') fail(c, c0, c0 + 7, form);
  for (int k = 1; k <= 5; ++k)
    if (!is_digit(f[static_cast<size_t>(k)])) {
      // blanks instead of zeros in the mantissa are common in old sets: accept only if all blank
      fail(c, c0, c0 + 7, form);
    }
  char es = f[6];
  if (es != '-' && es != '+' && es != ' ') fail(c, c0, c0 + 7, form);
  if (!is_digit(f[7])) fail(c, c0, c0 + 7, form);
  mantissa = std::strtod(("0." + f.substr(1, 5)).c_str(), nullptr);
  if (s == '-') mantissa = -mantissa;
  exponent = (f[7] - '0') * (es == '-' ? -1 : 1);
  return mantissa * std::pow(10.0, exponent);
}

int alpha5_catalog(const LineCtx& c, int c0) {
  std::string f = field(c, c0, c0 + 4);
  const std::string form = "catalogue number: 5 digits or alpha-5 (a letter A-Z except I and O, then 4 digits)";
  char first = f[0];
  int lead;
  if (is_digit(first) || first == ' ') {
    lead = first == ' ' ? 0 : first - '0';
  } else if (first >= 'A' && first <= 'Z' && first != 'I' && first != 'O') {
    lead = 10 + (first - 'A');
    if (first > 'I') --lead;
    if (first > 'O') --lead;
  } else {
    fail(c, c0, c0 + 4, form);
  }
  int rest = 0;
  bool leading = first == ' ';
  for (int k = 1; k < 5; ++k) {
    char ch = f[static_cast<size_t>(k)];
    if (ch == ' ' && leading) continue;
    leading = false;
    if (!is_digit(ch)) fail(c, c0, c0 + 4, form);
    rest = rest * 10 + (ch - '0');
  }
  if (first == ' ' && rest == 0 && f == "     ") fail(c, c0, c0 + 4, form);
  return lead * 10000 + rest;
}

std::string rstrip(const std::string& s) {
  size_t e = s.find_last_not_of(" \t\r\n");
  return e == std::string::npos ? "" : s.substr(0, e + 1);
}

void check_length_and_checksum(const LineCtx& c, const std::string& raw, bool verify) {
  if (c.text.size() != 69) {
    std::string w = where_of(c, 1, 69);
    throw InputError(ErrorCode::invalid_tle, w,
                     "expected 69 columns, got " + std::to_string(raw.size()) +
                         (raw.size() < 69 ? " (line truncated)" : " (extra characters after column 69)"));
  }
  char cs = c.text[68];
  if (!is_digit(cs)) fail(c, 69, 69, "checksum digit");
  int expected = tle_checksum(c.text);
  if (verify && cs - '0' != expected)
    throw InputError(ErrorCode::invalid_tle, where_of(c, 69, 69),
                     "checksum mismatch: columns 1-68 sum to " + std::to_string(expected) + " (mod 10), line says " +
                         std::string(1, cs));
}

void range_check(const LineCtx& c, int c0, int c1, double v, double lo, double hi, bool hi_open, const std::string& what) {
  if (v < lo || v > hi || (hi_open && v >= hi)) {
    std::ostringstream os;
    os << what << " in [" << lo << ", " << hi << (hi_open ? ")" : "]");
    fail(c, c0, c1, os.str());
  }
}
}  // namespace

int tle_checksum(const std::string& line) {
  int sum = 0;
  for (size_t i = 0; i < 68 && i < line.size(); ++i) {
    char ch = line[i];
    if (is_digit(ch)) sum += ch - '0';
    else if (ch == '-') sum += 1;
  }
  return sum % 10;
}

Tle parse_tle(const std::vector<std::string>& lines, const TleParseOptions& opt) {
  if (lines.size() != 2 && lines.size() != 3)
    throw InputError(ErrorCode::invalid_tle, opt.source.empty() ? "tle" : opt.source,
                     "expected 2 lines (line 1, line 2) or 3 lines (name, line 1, line 2), got " + std::to_string(lines.size()));
  Tle tle;
  size_t k = 0;
  int file_line = opt.first_line_number;
  if (lines.size() == 3) {
    std::string name = rstrip(lines[0]);
    if (name.size() >= 2 && name[0] == '0' && name[1] == ' ') name = name.substr(2);
    tle.name = name;
    k = 1;
    ++file_line;
  }
  const std::string raw1 = lines[k], raw2 = lines[k + 1];
  const std::string l1 = rstrip(raw1), l2 = rstrip(raw2);
  LineCtx c1{l1, 1, file_line, opt.source};
  LineCtx c2{l2, 2, file_line + 1, opt.source};
  if (l1.empty() || l1[0] != '1')
    throw InputError(ErrorCode::invalid_tle, where_of(c1, 1, 1), "expected line 1 of an element set to start with '1', got '" + l1.substr(0, 1) + "'");
  if (l2.empty() || l2[0] != '2')
    throw InputError(ErrorCode::invalid_tle, where_of(c2, 1, 1), "expected line 2 of an element set to start with '2', got '" + l2.substr(0, 1) + "'");
  check_length_and_checksum(c1, l1, opt.verify_checksum);
  check_length_and_checksum(c2, l2, opt.verify_checksum);
  tle.line1 = l1;
  tle.line2 = l2;

  // ---- line 1
  for (int col : {2, 9, 18, 33, 44, 53, 62, 64}) expect_char(c1, col, ' ', "a blank");
  tle.catalog_number = alpha5_catalog(c1, 3);
  char cls = l1[7];
  if (cls != 'U' && cls != 'C' && cls != 'S' && cls != ' ') fail(c1, 8, 8, "classification U, C or S");
  tle.classification = cls == ' ' ? 'U' : cls;
  std::string intl = field(c1, 10, 17);
  for (char ch : intl)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == ' ')) fail(c1, 10, 17, "international designator (YYNNNPPP)");
  tle.intl_designator = rstrip(intl);
  for (int col = 19; col <= 20; ++col)
    if (!is_digit(l1[static_cast<size_t>(col - 1)])) fail(c1, 19, 20, "two-digit epoch year");
  int yy = (l1[18] - '0') * 10 + (l1[19] - '0');
  tle.epoch_year = yy < 57 ? 2000 + yy : 1900 + yy;
  {
    std::string f = field(c1, 21, 32);
    const std::string form = "epoch day of year as DDD.DDDDDDDD";
    if (f[3] != '.') fail(c1, 21, 32, form);
    size_t i = 0;
    while (i < 3 && f[i] == ' ') ++i;
    for (size_t q = i; q < f.size(); ++q)
      if (q != 3 && !is_digit(f[q])) fail(c1, 21, 32, form);
    tle.epoch_day = std::strtod(f.c_str() + i, nullptr);
    bool leap = (tle.epoch_year % 4 == 0 && tle.epoch_year % 100 != 0) || tle.epoch_year % 400 == 0;
    range_check(c1, 21, 32, tle.epoch_day, 1.0, leap ? 367.0 : 366.0, true, "epoch day of year");
  }
  {
    std::string f = field(c1, 34, 43);
    const std::string form = "first derivative of mean motion as ±.NNNNNNNN (e.g. ' .00000023')";
    if ((f[0] != ' ' && f[0] != '-' && f[0] != '+') || f[1] != '.') fail(c1, 34, 43, form);
    for (size_t q = 2; q < f.size(); ++q)
      if (!is_digit(f[q])) fail(c1, 34, 43, form);
    tle.ndot_rev_day2 = std::strtod(("0" + f.substr(1)).c_str(), nullptr) * (f[0] == '-' ? -1.0 : 1.0);
  }
  double m = 0;
  int e = 0;
  tle.nddot_rev_day3 = exp_field(c1, 45, "second derivative of mean motion", m, e);
  tle.bstar = exp_field(c1, 54, "B* drag term", m, e);
  char eph = l1[62];
  if (eph != ' ' && !is_digit(eph)) fail(c1, 63, 63, "ephemeris type digit");
  tle.ephemeris_type = eph == ' ' ? 0 : eph - '0';
  tle.element_number = uint_field(c1, 65, 68, "element set number", true);

  // ---- line 2
  for (int col : {2, 8, 17, 26, 34, 43, 52}) expect_char(c2, col, ' ', "a blank");
  int cat2 = alpha5_catalog(c2, 3);
  if (cat2 != tle.catalog_number)
    throw InputError(ErrorCode::invalid_tle, where_of(c2, 3, 7),
                     "expected the catalogue number of line 1 (" + field(c1, 3, 7) + "), got '" + field(c2, 3, 7) + "'");
  tle.inclination_deg = fixed_field(c2, 9, 16, 12, "inclination [deg]");
  range_check(c2, 9, 16, tle.inclination_deg, 0.0, 180.0, false, "inclination [deg]");
  tle.raan_deg = fixed_field(c2, 18, 25, 21, "right ascension of the node [deg]");
  range_check(c2, 18, 25, tle.raan_deg, 0.0, 360.0, true, "right ascension of the node [deg]");
  {
    std::string f = field(c2, 27, 33);
    for (char ch : f)
      if (!is_digit(ch)) fail(c2, 27, 33, "eccentricity as 7 digits with an implied leading decimal point (e.g. 0001204 = 0.0001204)");
    tle.eccentricity = std::strtod(("0." + f).c_str(), nullptr);
  }
  tle.arg_perigee_deg = fixed_field(c2, 35, 42, 38, "argument of perigee [deg]");
  range_check(c2, 35, 42, tle.arg_perigee_deg, 0.0, 360.0, true, "argument of perigee [deg]");
  tle.mean_anomaly_deg = fixed_field(c2, 44, 51, 47, "mean anomaly [deg]");
  range_check(c2, 44, 51, tle.mean_anomaly_deg, 0.0, 360.0, true, "mean anomaly [deg]");
  tle.mean_motion_rev_day = fixed_field(c2, 53, 63, 55, "mean motion [rev/day]");
  if (!(tle.mean_motion_rev_day > 0.0)) fail(c2, 53, 63, "mean motion [rev/day] > 0");
  tle.rev_number = uint_field(c2, 64, 68, "revolution number", true);

  // ---- epoch: whole day via the calendar, time of day in integer seconds + fraction
  {
    int doy = static_cast<int>(std::floor(tle.epoch_day));
    double day_frac = tle.epoch_day - doy;
    double djm0, djm;
    eraCal2jd(tle.epoch_year, 1, 1, &djm0, &djm);
    int y, mo, d;
    double fd;
    eraJd2cal(djm0, djm + (doy - 1), &y, &mo, &d, &fd);
    double sod = day_frac * 86400.0;
    std::int64_t whole = static_cast<std::int64_t>(std::floor(sod));
    double frac = sod - static_cast<double>(whole);
    tle.epoch = Epoch::from_utc(y, mo, d, static_cast<int>(whole / 3600), static_cast<int>((whole % 3600) / 60),
                                whole % 60, frac);
  }
  return tle;
}

Sgp4Elements Tle::sgp4_elements() const {
  constexpr double deg = kPi / 180.0;
  constexpr double xpdotp = 1440.0 / (2.0 * kPi);  // rev/day → rad/min
  Sgp4Elements el;
  // days2mdhms + jday as the reference code: the same rounding path as tcppver.out
  int lmonth[13] = {0, 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int dayofyr = static_cast<int>(std::floor(epoch_day));
  if (epoch_year % 4 == 0) lmonth[2] = 29;
  int i = 1, inttemp = 0;
  while (dayofyr > inttemp + lmonth[i] && i < 12) {
    inttemp += lmonth[i];
    ++i;
  }
  int mon = i, day = dayofyr - inttemp;
  double temp = (epoch_day - dayofyr) * 24.0;
  int hr = static_cast<int>(std::floor(temp));
  temp = (temp - hr) * 60.0;
  int minute = static_cast<int>(std::floor(temp));
  double sec = (temp - minute) * 60.0;
  int year = epoch_year;
  double jd = 367.0 * year - std::floor((7 * (year + std::floor((mon + 9) / 12.0))) * 0.25) +
              std::floor(275 * mon / 9.0) + day + 1721013.5;
  double jdfrac = (sec + minute * 60.0 + hr * 3600.0) / 86400.0;
  el.epoch_days_1950 = (jd + jdfrac) - 2433281.5;
  el.bstar = bstar;
  el.ndot = ndot_rev_day2 / (xpdotp * 1440.0);
  el.nddot = nddot_rev_day3 / (xpdotp * 1440.0 * 1440.0);
  el.ecco = eccentricity;
  el.argpo_rad = arg_perigee_deg * deg;
  el.inclo_rad = inclination_deg * deg;
  el.mo_rad = mean_anomaly_deg * deg;
  el.no_kozai_rad_min = mean_motion_rev_day / xpdotp;
  el.nodeo_rad = raan_deg * deg;
  return el;
}

std::vector<Tle> parse_tle_catalog(const std::string& text, const TleParseOptions& options) {
  std::vector<std::string> all;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) all.push_back(line);
  std::vector<Tle> out;
  std::string pending_name;
  int pending_name_line = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    std::string l = rstrip(all[i]);
    if (l.empty() || l[0] == '#') continue;
    const std::string& raw = all[i];  // the prefix test uses the unstripped line ("1 " alone is a truncated line 1)
    if (raw.size() > 1 && raw[0] == '1' && raw[1] == ' ') {
      if (i + 1 >= all.size())
        throw InputError(ErrorCode::invalid_tle, (options.source.empty() ? "" : options.source + ": ") + "line " + std::to_string(i + 1),
                         "line 1 of an element set without its line 2 (input ends)");
      TleParseOptions o = options;
      std::vector<std::string> set;
      if (!pending_name.empty() && pending_name_line == static_cast<int>(i)) {
        set = {pending_name, all[i], all[i + 1]};
        o.first_line_number = static_cast<int>(i);
      } else {
        set = {all[i], all[i + 1]};
        o.first_line_number = static_cast<int>(i) + 1;
      }
      out.push_back(parse_tle(set, o));
      pending_name.clear();
      ++i;
    } else if (raw.size() > 1 && raw[0] == '2' && raw[1] == ' ') {
      throw InputError(ErrorCode::invalid_tle, (options.source.empty() ? "" : options.source + ": ") + "line " + std::to_string(i + 1),
                       "line 2 of an element set without a line 1 before it");
    } else {
      pending_name = l;  // a name line (0 prefix optional) applies to the next set
      pending_name_line = static_cast<int>(i) + 1;
    }
  }
  return out;
}

}  // namespace glint
