// Overlay frames (outputs.overlay_every): the text block carries that epoch's row (magnitude,
// phase, range, I_d, mode, periods) and the scenario's tumbling elements come back out of it;
// which epochs are due.
// (End to end, files and threads: tests/cli/test_overlay_frames.sh.)
#include <catch2/catch.hpp>


#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "server/pipeline/overlay_frames.hpp"
#include "server/pipeline/simulation.hpp"

using namespace glint;
using namespace glint::server;
using nlohmann::json;

namespace {
json scenario(int overlay_every) {
  return json{{"schema", "glint.scenario/1"},
              {"object", {{"model", "goes8"}}},
              {"orbit",
               {{"tle",
                 {"1 23051U 94022A   05110.02861301  .00000067  00000-0  00000+0 0  7468",
                  "2 23051   1.7976 101.4671 0002807  89.1462 271.4770  0.98903490 47696"}}}},
              {"observer", {{"site", "MRO"}}},
              {"time", {{"start_utc", "2005-04-20T05:00:00Z"}, {"duration_s", 30}, {"cadence_s", 10}}},
              {"attitude",
               {{"model", "torque_free"},
                {"elements", {{"mode", "LAM-"}, {"id_kgm2", 2900}, {"p_phi_s", 75}, {"pole", {{"alpha_deg", 20}, {"beta_deg", 50}}}}}}},
              {"render", {{"bands", {"V", "R"}}, {"spp", 4}, {"resolution", 16}, {"seed", 3}}},
              {"outputs", {{"overlay_every", overlay_every}, {"overlay_resolution", 64}}}};
}
bool has_line(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}
std::string f3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}
}  // namespace

TEST_CASE("overlay text block: the row's magnitude, geometry and tumbling elements", "[overlay]") {
  const Simulation sim(parse_scenario(scenario(2)), SimulationOptions{GLINT_ASSETS_DIR, 1});
  const LightCurveRow row = sim.compute_row(2);
  const std::vector<std::string> t = overlay_text(sim, row);
  INFO(t[0] << " | " << t[1] << " | " << t[2] << " | " << t[3] << " | " << t[4]);
  REQUIRE(row.bands.at(0).mag);
  REQUIRE(row.bands.at(1).mag);
  CHECK(has_line(t, "2005-04-20T05:00:20.000Z"));
  CHECK(has_line(t, "(epoch 2)"));
  CHECK(has_line(t, "V = " + f3(*row.bands[0].mag)));
  CHECK(has_line(t, "R = " + f3(*row.bands[1].mag)));
  char phase[64];
  std::snprintf(phase, sizeof phase, "phase %.2f deg, range %.1f km", row.phase_angle_deg, row.range_m / 1e3);
  CHECK(has_line(t, phase));
  // the scenario's elements, recovered by the dynamics from the propagated state
  CHECK(has_line(t, "I_d = 2900 kg m^2"));
  CHECK(has_line(t, "mode LAM-"));
  CHECK(has_line(t, "P_phi = 75.0 s"));
}

TEST_CASE("overlay frames: due every k epochs, none without a folder", "[overlay]") {
  const Simulation sim(parse_scenario(scenario(2)), SimulationOptions{GLINT_ASSETS_DIR, 1});
  const std::string dir = (std::filesystem::temp_directory_path() / ("glint_overlay_" + std::to_string(::getpid()))).string();
  const OverlayFrames none(sim, "");
  const OverlayFrames every2(sim, dir);
  for (std::uint64_t i = 0; i < 4; ++i) {
    CHECK_FALSE(none.due(i));
    CHECK(every2.due(i) == (i % 2 == 0));
  }
  CHECK(every2.path(12) == dir + "/frames/overlay_000012.png");
  const Simulation off(parse_scenario(scenario(0)), SimulationOptions{GLINT_ASSETS_DIR, 1});
  CHECK_FALSE(OverlayFrames(off, dir).due(0));
  std::filesystem::remove_all(dir);
}
