// SGP4/SDP4 against the Vallado et al. (2006) verification set: every case and every listed
// time of tcppver.out (C++ reference output, WGS-72, mode 'i'), position within 1e-6 km and
// velocity within 1e-9 km/s, and the same error codes at the same times (sgp4_errors.txt,
// from sgp4==2.27). AFSPC mode 'a' against sgp4==2.27 in that mode (sgp4_afspc.txt).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/orbit/sgp4.hpp"
#include "dynamics/orbit/tle.hpp"

using namespace glint;

namespace {
const std::string kDir = std::string(GLINT_TEST_DIR) + "/reference/sgp4/";

struct VerCase {
  std::string l1, l2;
  double start, stop, step;
};

std::vector<VerCase> read_cases() {
  std::ifstream f(kDir + "SGP4-VER.TLE");
  REQUIRE(f.good());
  std::vector<VerCase> out;
  std::string line, l1;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("1 ", 0) == 0) {
      l1 = line;
    } else if (line.rfind("2 ", 0) == 0) {
      VerCase c;
      c.l1 = l1;
      c.l2 = line.substr(0, 69);
      std::istringstream is(line.substr(69));
      is >> c.start >> c.stop >> c.step;
      out.push_back(c);
    }
  }
  return out;
}

// The time list of Vallado's verification driver (testcpp.cpp), including its last-line rule.
std::vector<double> verification_times(const VerCase& c) {
  std::vector<double> t{0.0};
  double ts = c.start;
  while (ts <= c.stop) {
    if (!(ts == c.start && ts == 0.0)) t.push_back(ts);
    ts += c.step;
  }
  if (ts - c.stop < c.step - 1e-6) t.push_back(c.stop);
  return t;
}

struct Block {
  long satnum;
  std::vector<std::array<double, 7>> rows;
};

std::vector<Block> read_tcppver() {
  std::ifstream f(kDir + "tcppver.out");
  REQUIRE(f.good());
  std::vector<Block> out;
  std::string line;
  while (std::getline(f, line)) {
    if (line.find("xx") != std::string::npos) {
      out.push_back({std::stol(line), {}});
      continue;
    }
    std::istringstream is(line);
    std::array<double, 7> row{};
    for (auto& v : row) is >> v;
    if (is) out.back().rows.push_back(row);
  }
  return out;
}

Sgp4 make(const VerCase& c, Sgp4Mode mode = Sgp4Mode::improved) {
  TleParseOptions o;
  o.verify_checksum = false;  // the set's error cases carry wrong checksums on purpose
  Tle tle = parse_tle({c.l1, c.l2}, o);
  return Sgp4(tle.sgp4_elements(), Sgp4Gravity::wgs72, mode);
}
}  // namespace

TEST_CASE("SGP4 matches tcppver.out for every case and time", "[sgp4]") {
  auto cases = read_cases();
  auto blocks = read_tcppver();
  REQUIRE(cases.size() == 33);
  REQUIRE(blocks.size() == cases.size());

  std::vector<std::string> errors_seen;
  double max_dr_km = 0, max_dv_kmps = 0;
  int compared = 0, deep = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const auto& b = blocks[i];
    Sgp4 sat = make(c);
    deep += sat.deep_space();
    size_t row = 0;
    for (double t : verification_times(c)) {
      TemeStateKm s;
      Sgp4Status st = sat.propagate(t, s);
      if (st != Sgp4Status::ok) {
        std::ostringstream os;
        os << b.satnum << " " << t << " " << static_cast<int>(st);
        errors_seen.push_back(os.str());
        // An error at t = 0 is printed by the reference driver as a stale line: skip it.
        if (t == 0.0 && row < b.rows.size()) ++row;
        break;
      }
      REQUIRE(row < b.rows.size());
      const auto& e = b.rows[row++];
      INFO("satnum " << b.satnum << " tsince " << t);
      REQUIRE(e[0] == Approx(t).margin(1e-8));
      for (int k = 0; k < 3; ++k) {
        max_dr_km = std::max(max_dr_km, std::fabs(s.r_km[static_cast<size_t>(k)] - e[static_cast<size_t>(1 + k)]));
        max_dv_kmps = std::max(max_dv_kmps, std::fabs(s.v_kmps[static_cast<size_t>(k)] - e[static_cast<size_t>(4 + k)]));
        CHECK(std::fabs(s.r_km[static_cast<size_t>(k)] - e[static_cast<size_t>(1 + k)]) <= 1e-6);
        CHECK(std::fabs(s.v_kmps[static_cast<size_t>(k)] - e[static_cast<size_t>(4 + k)]) <= 1e-9);
      }
      ++compared;
    }
    INFO("satnum " << b.satnum);
    CHECK(row == b.rows.size());
  }
  WARN("compared " << compared << " states (" << deep << " deep-space cases); max |dr| = " << max_dr_km
                   << " km, max |dv| = " << max_dv_kmps << " km/s");
  CHECK(compared > 600);

  // Error codes and times against the reference package.
  std::ifstream f(kDir + "sgp4_errors.txt");
  REQUIRE(f.good());
  std::vector<std::string> expected;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    long n; double t; int code;
    is >> n >> t >> code;
    std::ostringstream os;
    os << n << " " << t << " " << code;
    expected.push_back(os.str());
  }
  CHECK(errors_seen == expected);
}

TEST_CASE("SGP4 AFSPC mode matches the reference in mode 'a'", "[sgp4]") {
  auto cases = read_cases();
  std::map<long, std::vector<std::vector<std::string>>> ref;
  std::ifstream f(kDir + "sgp4_afspc.txt");
  REQUIRE(f.good());
  std::string line;
  std::vector<std::pair<long, std::vector<std::string>>> rows;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    std::vector<std::string> tok;
    std::string w;
    while (is >> w) tok.push_back(w);
    rows.push_back({std::stol(tok[0]), tok});
  }
  size_t r = 0;
  double max_dr = 0, max_dv = 0;
  for (const auto& c : cases) {
    Sgp4 sat = make(c, Sgp4Mode::afspc);
    for (double t : verification_times(c)) {
      REQUIRE(r < rows.size());
      const auto& tok = rows[r++].second;
      REQUIRE(std::stod(tok[1]) == Approx(t).margin(1e-8));
      TemeStateKm s;
      Sgp4Status st = sat.propagate(t, s);
      if (tok[2] == "error") {
        CHECK(static_cast<int>(st) == std::stoi(tok[3]));
        break;
      }
      REQUIRE(st == Sgp4Status::ok);
      for (size_t k = 0; k < 3; ++k) {
        max_dr = std::max(max_dr, std::fabs(s.r_km[k] - std::stod(tok[2 + k])));
        max_dv = std::max(max_dv, std::fabs(s.v_kmps[k] - std::stod(tok[5 + k])));
      }
    }
  }
  CHECK(r == rows.size());
  WARN("AFSPC mode: max |dr| = " << max_dr << " km, max |dv| = " << max_dv << " km/s");
  CHECK(max_dr <= 1e-6);
  CHECK(max_dv <= 1e-9);
}

TEST_CASE("Sgp4Error carries the typed code", "[sgp4]") {
  auto cases = read_cases();
  for (const auto& c : cases) {
    if (c.l1.substr(2, 5) != "28872") continue;
    Sgp4 sat = make(c);
    try {
      sat.propagate_or_throw(55.0);
      FAIL("expected decay");
    } catch (const Sgp4Error& e) {
      CHECK(e.code_number() == 6);
      CHECK(e.status() == Sgp4Status::decayed);
      CHECK(e.code() == glint::ErrorCode::sgp4_decayed);
    }
  }
}
