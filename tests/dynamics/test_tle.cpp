// TLE parsing: the two example element sets field by field (values read off the text by
// hand), the year pivot, alpha-5 numbers, catalogue files, and a corpus of malformed sets each
// rejected with a specific message naming line and columns.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "dynamics/core/error.hpp"
#include "dynamics/orbit/tle.hpp"

using namespace glint;

namespace {
const std::string kG1 = "1 23051U 94022A   05110.02861301  .00000067  00000-0  00000+0 0  7468";
const std::string kG2 = "2 23051   1.7976 101.4671 0002807  89.1462 271.4770  0.98903490 47696";
const std::string kE1 = "1 27386U 02009A   13127.45641789  .00000089  00000-0  44087-4 0  3555";
const std::string kE2 = "2 27386  98.4303 196.5510 0001204  87.6383 272.4946 14.37606880585289";

// Replace columns [c0, c1] (1-based) and fix the checksum so only the intended error remains.
std::string edit(std::string line, int c0, const std::string& text, bool fix_sum = true) {
  line.replace(static_cast<size_t>(c0 - 1), text.size(), text);
  if (fix_sum) line[68] = static_cast<char>('0' + tle_checksum(line));
  return line;
}

std::string error_of(const std::vector<std::string>& lines) {
  try {
    parse_tle(lines);
  } catch (const InputError& e) {
    CHECK(e.code() == glint::ErrorCode::invalid_tle);
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("GOES 8 and Envisat element sets parse field by field", "[tle]") {
  Tle g = parse_tle({"GOES 8", kG1, kG2});
  CHECK(g.name == "GOES 8");
  CHECK(g.catalog_number == 23051);
  CHECK(g.classification == 'U');
  CHECK(g.intl_designator == "94022A");
  CHECK(g.epoch_year == 2005);
  CHECK(g.epoch_day == Approx(110.02861301).margin(1e-12));
  CHECK(format_iso8601_utc(g.epoch, 3) == "2005-04-20T00:41:12.164Z");  // 0.02861301 d = 2472.164 s
  CHECK(g.ndot_rev_day2 == Approx(0.00000067).margin(1e-15));
  CHECK(g.bstar == 0.0);
  CHECK(g.element_number == 746);
  CHECK(g.inclination_deg == Approx(1.7976));
  CHECK(g.raan_deg == Approx(101.4671));
  CHECK(g.eccentricity == Approx(0.0002807).margin(1e-12));
  CHECK(g.arg_perigee_deg == Approx(89.1462));
  CHECK(g.mean_anomaly_deg == Approx(271.4770));
  CHECK(g.mean_motion_rev_day == Approx(0.98903490).margin(1e-12));
  CHECK(g.rev_number == 4769);

  Tle e = parse_tle({kE1, kE2});
  CHECK(e.name.empty());
  CHECK(e.catalog_number == 27386);
  CHECK(e.epoch_year == 2013);
  CHECK(e.bstar == Approx(0.44087e-4).margin(1e-15));
  CHECK(e.element_number == 355);
  CHECK(e.mean_motion_rev_day == Approx(14.37606880).margin(1e-12));
  CHECK(e.rev_number == 58528);
  CHECK(format_iso8601_utc(e.epoch, 3) == "2013-05-07T10:57:14.506Z");  // 0.45641789 d = 39434.505696 s
}

TEST_CASE("year pivot 57/56 and alpha-5 catalogue numbers", "[tle]") {
  Tle a = parse_tle({edit(kE1, 19, "57"), kE2});
  CHECK(a.epoch_year == 1957);
  Tle b = parse_tle({edit(kE1, 19, "56"), kE2});
  CHECK(b.epoch_year == 2056);
  // alpha-5: A = 10, H = 17, J = 18 (I skipped), P = 23 (O skipped), Z = 33
  for (auto [c, v] : std::vector<std::pair<std::string, int>>{{"A0001", 100001}, {"J2345", 182345}, {"P0000", 230000}, {"Z9999", 339999}}) {
    Tle t = parse_tle({edit(kE1, 3, c), edit(kE2, 3, c)});
    CHECK(t.catalog_number == v);
  }
  CHECK(error_of({edit(kE1, 3, "I0001"), edit(kE2, 3, "I0001")}).find("columns 3-7") != std::string::npos);
}

TEST_CASE("catalogue files with names, comments and blank lines", "[tle]") {
  std::string text = "# sample\n\nGOES 8\n" + kG1 + "\r\n" + kG2 + "\n" + kE1 + "\n" + kE2 + "\n";
  auto v = parse_tle_catalog(text);
  REQUIRE(v.size() == 2);
  CHECK(v[0].name == "GOES 8");
  CHECK(v[1].name.empty());
  CHECK(v[1].catalog_number == 27386);
  CHECK_THROWS_AS(parse_tle_catalog(kG1 + "\n"), InputError);
  CHECK_THROWS_AS(parse_tle_catalog(kG2 + "\n"), InputError);
}

TEST_CASE("malformed TLEs are rejected with specific messages", "[tle]") {
  struct Bad {
    std::vector<std::string> lines;
    std::vector<std::string> must_contain;
  };
  std::vector<Bad> corpus = {
      {{kE1.substr(0, 68) + "0", kE2}, {"tle line 1, column 69", "checksum mismatch", "sum to 5"}},
      {{kE1, kE2.substr(0, 68) + "3"}, {"tle line 2, column 69", "checksum mismatch"}},
      {{kE1.substr(0, 60), kE2}, {"tle line 1, columns 1-69", "got 60", "truncated"}},
      {{kE1, kE2 + "  x"}, {"tle line 2, columns 1-69", "extra characters"}},
      // shifted columns: the epoch day moved right by one
      {{edit(kE1, 21, " 127.4564178"), kE2}, {"columns 21-32", "DDD.DDDDDDDD"}},
      {{edit(kE1, 1, "1  27386U"), kE2}, {"tle line 1, column 9", "a blank", "got 'U'"}},
      {{edit(kE1, 34, "0.0000089"), kE2}, {"columns 34-43", "first derivative"}},
      {{edit(kE1, 54, " 4408x-4"), kE2}, {"columns 54-61", "B* drag term"}},
      {{edit(kE1, 45, " 00000*0"), kE2}, {"columns 45-52", "second derivative"}},
      {{edit(kE1, 8, "X"), kE2}, {"column 8", "classification"}},
      {{edit(kE1, 19, "1x"), kE2}, {"columns 19-20", "epoch year"}},
      {{edit(kE1, 21, "367.00000000"), kE2}, {"columns 21-32", "epoch day of year in [1, 366)"}},
      {{kE1, edit(kE2, 27, "00-1204")}, {"tle line 2, columns 27-33", "eccentricity"}},
      {{kE1, edit(kE2, 27, "O001204")}, {"columns 27-33", "eccentricity"}},
      {{kE1, edit(kE2, 9, "198.4303")}, {"columns 9-16", "inclination [deg] in [0, 180]"}},
      {{kE1, edit(kE2, 9, " 98,4303")}, {"columns 9-16", "inclination"}},
      {{kE1, edit(kE2, 18, "396.5510")}, {"columns 18-25", "right ascension"}},
      {{kE1, edit(kE2, 53, " 0.00000000")}, {"columns 53-63", "mean motion [rev/day] > 0"}},
      {{kE1, edit(kE2, 53, "14.3760688x")}, {"columns 53-63", "mean motion"}},
      {{kE1, edit(kE2, 3, "27387")}, {"columns 3-7", "catalogue number of line 1"}},
      {{kE1, edit(kE2, 17, "X")}, {"column 17", "a blank"}},
      {{kE2, kE1}, {"tle line 1, column 1", "start with '1'"}},
      {{kE1}, {"expected 2 lines"}},
      {{"name", kE1, kE2, "extra"}, {"expected 2 lines"}},
  };
  for (const auto& b : corpus) {
    std::string msg = error_of(b.lines);
    INFO("lines: " << b.lines.size() << " l1=" << (b.lines.empty() ? "" : b.lines[0]) << " l2=" << (b.lines.size() > 1 ? b.lines[1] : "") << " message: " << msg);
    REQUIRE(!msg.empty());
    for (const auto& s : b.must_contain) CHECK(msg.find(s) != std::string::npos);
  }
}

TEST_CASE("checksum verification can be disabled only explicitly", "[tle]") {
  std::string bad = kE1.substr(0, 68) + "0";
  CHECK_THROWS_AS(parse_tle({bad, kE2}), InputError);
  TleParseOptions o;
  o.verify_checksum = false;
  CHECK_NOTHROW(parse_tle({bad, kE2}, o));
}
