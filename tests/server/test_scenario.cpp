#include <catch2/catch.hpp>

#include <fstream>

#include "dynamics/core/error.hpp"
#include "server/scenario/scenario.hpp"

using namespace glint;
using namespace glint::server;
using nlohmann::json;

namespace {
json load(const std::string& rel) {
  std::ifstream in(std::string(GLINT_TEST_DIR) + "/" + rel);
  return json::parse(in);
}

// Runs parse_scenario and returns the pointer of the InputError it throws ("" if none).
std::string error_pointer(const json& doc) {
  try {
    parse_scenario(doc);
  } catch (const InputError& e) {
    return e.where();
  }
  return "";
}
}  // namespace

TEST_CASE("A minimal scenario parses with the documented defaults", "[scenario]") {
  Scenario s = parse_scenario(load("cli/valid/minimal.json"));
  CHECK(s.object.model == "sphere");
  CHECK(s.orbit.kind == OrbitSpec::Kind::tle);
  REQUIRE(s.time.offsets_s.size() == 7);  // 0, 10, …, 60 s
  CHECK(s.time.offsets_s.back() == 60.0);
  CHECK(format_iso8601_utc(s.time.start) == "2005-04-20T05:00:00.000Z");
  CHECK(s.render.bands == std::vector<std::string>{"V"});
  CHECK(s.render.max_depth == 4);
  CHECK(s.observing.min_elevation_deg == 10.0);
}

TEST_CASE("Grid offsets are multiples of the cadence, not accumulated sums", "[scenario]") {
  json d = load("cli/valid/minimal.json");
  d["time"] = {{"start_utc", "2005-04-20T05:00:00Z"}, {"duration_s", 86400.0}, {"cadence_s", 0.1}};
  Scenario s = parse_scenario(d);
  REQUIRE(s.time.offsets_s.size() == 864001);
  CHECK(s.time.offsets_s[863999] == 863999 * 0.1);
}

TEST_CASE("Explicit epochs and articulation tables parse", "[scenario]") {
  json d = load("cli/valid/minimal.json");
  d["time"] = {{"epochs_utc", {"2016-12-31T23:59:59Z", "2016-12-31T23:59:60Z", "2017-01-01T00:00:00Z"}}};
  d["object"]["articulation"] = {{"solar_array", {{"law", "table"}, {"t_s", {0, 60}}, {"angle_deg", {0, 90}}}},
                                 {"trim_tab", {{"law", "fixed"}, {"angle_deg", 45}}}};
  Scenario s = parse_scenario(d);
  CHECK(s.time.offsets_s == std::vector<double>{0.0, 1.0, 2.0});  // the leap second counts
  CHECK(s.object.articulation.at("solar_array").table_angle_rad[1] == Approx(M_PI / 2));
  CHECK(s.object.articulation.at("trim_tab").angle_rad == Approx(M_PI / 4));
}

TEST_CASE("Every error names the offending field", "[scenario]") {
  json base = load("cli/valid/minimal.json");
  auto with = [&](const std::string& ptr, json v) {
    json d = base;
    d[json::json_pointer(ptr)] = std::move(v);
    return d;
  };
  CHECK(error_pointer(with("/render/max_depth", 0)) == "/render/max_depth");
  CHECK(error_pointer(with("/render/seed", -1)) == "/render/seed");
  CHECK(error_pointer(with("/render/engine", "raytrace")) == "/render/engine");
  CHECK(error_pointer(with("/observing/min_elevation_deg", 91)) == "/observing/min_elevation_deg");
  CHECK(error_pointer(with("/outputs/frame_format", "gif")) == "/outputs/frame_format");
  CHECK(error_pointer(with("/object/articulation", {{"a", {{"law", "table"}, {"t_s", {0, 1}}, {"angle_deg", {1}}}}})) ==
        "/object/articulation/a/angle_deg");
  CHECK(error_pointer(with("/object/inertia_kgm2", {{1, 0, 0}, {0, 1, 0}, {0, 0, 3}})) == "/object/inertia_kgm2");
  CHECK(error_pointer(with("/time/exposure_samples", 4)) == "/time/exposure_samples");
  CHECK(error_pointer(with("/a~0b", 1)) == "/a~0b");  // key "a~b": pointer escaping
  json d = base;
  d["time"]["duration_s"] = 1e9;
  d["time"]["cadence_s"] = 1e-3;
  CHECK(error_pointer(d) == "/time/cadence_s");  // too many epochs
}

TEST_CASE("JSON syntax errors give line and column", "[scenario]") {
  try {
    parse_json_text("{\n  \"a\": 1,\n  \"b\": ]\n}", "x.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.code() == glint::ErrorCode::invalid_json);
    CHECK(e.where() == "x.json:3:8");
  }
}
