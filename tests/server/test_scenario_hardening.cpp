// Scenario-level hardening (issue #11): seeds over the full unsigned range, degenerate and
// sub-surface state vectors, hyperbolic states named by pointer.
#include <catch2/catch.hpp>

#include <fstream>

#include "dynamics/core/error.hpp"
#include "server/scenario/scenario.hpp"

using namespace glint;
using namespace glint::server;
using nlohmann::json;

namespace {
json minimal() {
  std::ifstream in(std::string(GLINT_TEST_DIR) + "/cli/valid/minimal.json");
  return json::parse(in);
}
InputError error_of(const json& doc) {
  try {
    parse_scenario(doc);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted");
  return InputError(ErrorCode::invalid_value, "", "");
}
json with_state(const std::vector<double>& r, const std::vector<double>& v) {
  json d = minimal();
  d["orbit"] = {{"state", {{"epoch_utc", "2005-04-20T05:00:00Z"}, {"r_gcrs_m", r}, {"v_gcrs_mps", v}}}};
  return d;
}
}  // namespace

TEST_CASE("seeds cover the full unsigned 64-bit range exactly", "[scenario][hardening]") {
  for (std::uint64_t seed : {std::uint64_t(0), std::uint64_t(1) << 63, (std::uint64_t(1) << 63) + 1, ~std::uint64_t(0)}) {
    json d = minimal();
    d["render"]["seed"] = seed;
    CHECK(parse_scenario(d).render.seed == seed);  // no clamping: distinct seeds stay distinct
  }
  json d = minimal();
  d["render"]["seed"] = -1;
  CHECK(error_of(d).where() == "/render/seed");
  d["render"]["seed"] = 1.5;
  CHECK(error_of(d).where() == "/render/seed");
  // Other integers are not clamped either: a literal above INT64_MAX is out of range.
  d = minimal();
  d["render"]["spp"] = ~std::uint64_t(0);
  CHECK(error_of(d).code_name() == "out_of_range");
}

TEST_CASE("state vectors must be bound orbits above the surface", "[scenario][hardening]") {
  const double r = 7.0e6, vc = std::sqrt(3.986004418e14 / r);
  CHECK(parse_scenario(with_state({r, 0, 0}, {0, vc, 0})).orbit.kind == OrbitSpec::Kind::state);
  InputError e = error_of(with_state({r, 0, 0}, {vc, 0, 0}));  // purely radial: zero angular momentum
  CHECK(e.where() == "/orbit/state/v_gcrs_mps");
  CHECK(std::string(e.what()).find("angular momentum") != std::string::npos);
  e = error_of(with_state({6.31e6, 0, 0}, {0, 7900, 0}));  // |r| = 6310 km: below the surface
  CHECK(e.where() == "/orbit/state/r_gcrs_m");
  e = error_of(with_state({r, 0, 0}, {0, 1.5 * vc, 0}));  // hyperbolic (escape speed is √2 vc)
  CHECK(e.where() == "/orbit/state/v_gcrs_mps");
  CHECK(std::string(e.what()).find("bound") != std::string::npos);
  e = error_of(with_state({r, 0, 0}, {0, 0.3 * vc, 0}));  // apogee at r, perigee inside the Earth
  CHECK(e.where() == "/orbit/state/v_gcrs_mps");
  CHECK(std::string(e.what()).find("perigee") != std::string::npos);
}
