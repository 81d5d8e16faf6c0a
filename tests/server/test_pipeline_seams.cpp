// The pipeline seams: run control (cancellation within one epoch per worker, nothing left that
// looks finished), the sinks' contracts (the in-memory series equals the files), shared object
// assets (many curves, one engine), scenario variants (source in step), the per-band flags
// rule, and the bounded process-wide executor.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "dynamics/core/error.hpp"
#include "server/output/lightcurve_writer.hpp"
#include "server/output/visibility.hpp"
#include "server/pipeline/executor.hpp"
#include "server/pipeline/object_assets.hpp"
#include "server/pipeline/ordered_workers.hpp"
#include "server/pipeline/run_simulation.hpp"
#include "server/pipeline/series_sink.hpp"
#include "server/pipeline/simulation.hpp"
#include "server/scenario/scenario_variant.hpp"

using namespace glint;
using namespace glint::server;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
const char* kGoesL1 = "1 23051U 94022A   05110.02861301  .00000067  00000-0  00000+0 0  7468";
const char* kGoesL2 = "2 23051   1.7976 101.4671 0002807  89.1462 271.4770  0.98903490 47696";

json sphere_scenario(double duration_s, std::vector<std::string> bands = {"V"}) {
  return json{{"schema", "glint.scenario/1"},
              {"object", {{"model", "sphere"}}},
              {"orbit", {{"tle", {kGoesL1, kGoesL2}}}},
              {"observer", {{"site", "MRO"}}},
              {"time", {{"start_utc", "2005-04-20T05:00:00Z"}, {"duration_s", duration_s}, {"cadence_s", 1}}},
              {"attitude", {{"model", "torque_free"}, {"q0", {1, 0, 0, 0}}, {"omega0_radps", {0, 0, 0.001}}}},
              {"render", {{"bands", bands}, {"spp", 4}, {"resolution", 16}, {"seed", 7}}},
              {"outputs", {{"plot", false}}}};
}

std::string tmp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("glint_test_seams_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

LightCurveLayout one_band() { return {{"V"}, {}}; }

LightCurveRow observable_row(std::uint64_t i) {
  LightCurveRow r;
  r.index = i;
  r.t_s = static_cast<double>(i);
  r.el_deg = 40.0;
  r.airmass = 1.5;
  BandSample s;
  s.mag = 12.0 + 0.001 * static_cast<double>(i);
  s.mag_sigma = 0.01;
  s.intensity_m2 = 0.1;
  r.bands.push_back(s);
  return r;
}
}  // namespace

TEST_CASE("A cancelled run stops within one epoch per worker and reports itself cancelled", "[pipeline][seams]") {
  constexpr int kWorkers = 3;
  const std::string d = tmp_dir("cancel");
  LightCurveWriterOptions o;
  o.out_dir = d;
  LightCurveWriter writer(one_band(), o);
  RunControl control;
  std::atomic<bool> cancel_done{false};
  std::atomic<int> started_after_cancel{0}, computed{0};
  control.on_progress([&](std::uint64_t done, std::uint64_t) {
    if (done >= 20 && !cancel_done) {
      control.cancel();
      cancel_done = true;
    }
  });
  auto compute = [&](std::uint64_t i) {
    if (cancel_done) ++started_after_cancel;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ++computed;
    return observable_row(i);
  };
  CHECK_THROWS_AS(compute_rows_ordered(100000, kWorkers, writer, compute, &control), RunCancelled);
  // A worker may have passed its check just before cancel(): at most one more epoch each.
  CHECK(started_after_cancel <= kWorkers);
  CHECK(computed <= 20 + 2 * kWorkers);
  CHECK_THROWS_AS(writer.finish({}), std::logic_error);
  for (const auto& e : fs::directory_iterator(d)) FAIL("left behind: " << e.path());
  fs::remove_all(d);
}

TEST_CASE("run_simulation cancelled mid-run leaves no light-curve files", "[pipeline][seams]") {
  const std::string d = tmp_dir("cancel_run");
  RunControl control;
  control.on_progress([&](std::uint64_t done, std::uint64_t) {
    if (done >= 3) control.cancel();
  });
  RunOptions opt;
  opt.out_dir = d;
  opt.threads = 2;
  opt.progress = Progress::Mode::quiet;
  opt.control = &control;
  CHECK_THROWS_AS(run_simulation(parse_scenario(sphere_scenario(200)), GLINT_ASSETS_DIR, opt), RunCancelled);
  CHECK_FALSE(fs::exists(d + "/lightcurve.csv"));
  CHECK_FALSE(fs::exists(d + "/lightcurve.json"));
  for (const auto& e : fs::directory_iterator(d)) FAIL("left behind: " << e.path());
  fs::remove_all(d);
}

TEST_CASE("The in-memory series holds exactly what the files hold", "[pipeline][seams]") {
  const Scenario s = parse_scenario(sphere_scenario(40, {"V", "R"}));
  Simulation sim(s, SimulationOptions{GLINT_ASSETS_DIR, 1});
  SeriesSink series(sim.layout(), sim.epoch_count());
  RunOptions opt;
  opt.threads = 2;
  run_curve(sim, series, opt);
  REQUIRE(series.finished());

  const std::string d = tmp_dir("series");
  LightCurveWriterOptions wo;
  wo.out_dir = d;
  wo.expected_rows = sim.epoch_count();
  LightCurveWriter writer(sim.layout(), wo);
  opt.threads = 1;
  run_curve(sim, writer, opt);
  const PlotSeries& files = writer.plot_series();
  const LightCurveSeries& mem = series.series();
  REQUIRE(mem.t_s.size() == sim.epoch_count());
  CHECK(mem.t_s == files.t_s);
  CHECK(mem.flags == files.flags);
  for (std::size_t b = 0; b < 2; ++b)
    for (std::size_t i = 0; i < mem.t_s.size(); ++i) {
      CHECK(std::isfinite(mem.mag[b][i]));  // sunlit, above the horizon at night: observable
      CHECK(mem.mag[b][i] == files.mag[b][i]);
      CHECK(mem.mag_sigma[b][i] > 0.0);
    }
  CHECK(mem.metadata.at("scenario") == s.source);
  fs::remove_all(d);
}

TEST_CASE("SeriesSink refuses rows and finishes that break its contract", "[pipeline][seams]") {
  SeriesSink sink(one_band(), 3);
  sink.push(observable_row(2));
  CHECK_THROWS_AS(sink.push(observable_row(2)), std::logic_error);  // twice
  CHECK_THROWS_AS(sink.push(observable_row(3)), std::logic_error);  // out of range
  LightCurveRow bad = observable_row(0);
  bad.bands[0].mag.reset();  // missing magnitude without a reason
  CHECK_THROWS_AS(sink.push(bad), std::logic_error);
  CHECK_THROWS_AS(sink.finish({}), std::logic_error);  // rows 0 and 1 missing
  sink.push(observable_row(0));
  sink.abort();
  sink.push(observable_row(1));  // ignored after abort
  CHECK(sink.aborted());
  CHECK(sink.series().t_s.empty());  // nothing that looks like a (short) result
  CHECK_THROWS_AS(sink.finish({}), std::logic_error);
}

TEST_CASE("400 curves over shared object assets use one engine and differ by curve index only in noise",
          "[pipeline][seams]") {
  const Scenario base = parse_scenario(sphere_scenario(0));
  auto assets = build_object_assets(base, GLINT_ASSETS_DIR);
  const render::RenderEngine* engine = assets->engine.get();
  std::vector<std::unique_ptr<Simulation>> curves;
  for (int k = 0; k < 400; ++k) {
    // a pole per curve, as a survey varies it
    const double a = 0.1 * k;
    Scenario v = derive_scenario(base, {{"attitude", {{"omega0_radps", {0.001 * std::cos(a), 0.001 * std::sin(a), 0.001}}}}});
    curves.push_back(std::make_unique<Simulation>(v, assets, SimulationOptions{GLINT_ASSETS_DIR, 1, static_cast<std::uint64_t>(k)}));
  }
  CHECK(assets.use_count() == 401);  // one ObjectAssets (one model, one engine with its BVHs) for all
  for (const auto& c : curves) CHECK(c->assets()->engine.get() == engine);

  // Same object, same epoch, different curves: different noise, the same expected magnitude.
  const LightCurveRow r0 = curves[0]->compute_row(0), r1 = curves[1]->compute_row(0);
  const LightCurveRow r0_again = curves[0]->compute_row(0);
  CHECK(*r0.bands[0].mag == *r0_again.bands[0].mag);
  CHECK(*r0.bands[0].intensity_m2 != *r1.bands[0].intensity_m2);
  CHECK(std::abs(*r0.bands[0].intensity_m2 - *r1.bands[0].intensity_m2) <
        5 * std::hypot(*r0.bands[0].intensity_sigma_m2, *r1.bands[0].intensity_sigma_m2));

  // Assets built for another object do not fit.
  Scenario other = derive_scenario(base, {{"object", {{"model", "cube"}}}});
  CHECK_THROWS_AS(Simulation(other, assets, SimulationOptions{GLINT_ASSETS_DIR, 1}), InternalError);
}

TEST_CASE("Curve 0 over shared assets is the single-curve result bit for bit", "[pipeline][seams]") {
  const Scenario s = parse_scenario(sphere_scenario(5));
  Simulation alone(s, SimulationOptions{GLINT_ASSETS_DIR, 1});
  Simulation shared(s, build_object_assets(s, GLINT_ASSETS_DIR), SimulationOptions{GLINT_ASSETS_DIR, 1});
  for (std::size_t i = 0; i < alone.epoch_count(); ++i)
    CHECK(*alone.compute_row(i).bands[0].intensity_m2 == *shared.compute_row(i).bands[0].intensity_m2);
}

TEST_CASE("Scenario variants keep the echoed source in step", "[scenario][seams]") {
  const Scenario base = parse_scenario(sphere_scenario(10));
  const Scenario v = derive_scenario(base, {{"render", {{"seed", 99}}}, {"observer", {{"site", nullptr}, {"lat_deg", 10.0}, {"lon_deg", 20.0}, {"alt_m", 0.0}}}});
  CHECK(v.render.seed == 99u);
  CHECK(v.source["render"]["seed"] == 99);
  CHECK(v.source["render"]["spp"] == 4);  // untouched keys kept
  CHECK_FALSE(v.source["observer"].contains("site"));  // null deletes (RFC 7386)
  CHECK_FALSE(v.observer.site);
  CHECK(v.observer.lat_deg == 10.0);
  // the source alone reproduces the variant
  const Scenario again = parse_scenario(v.source);
  CHECK(again.render.seed == v.render.seed);
  CHECK(again.observer.lon_deg == v.observer.lon_deg);
  CHECK(base.render.seed == 7u);  // the base is not modified
  try {
    derive_scenario(base, {{"render", {{"spp", "many"}}}});
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(e.where() == "/render/spp");
  }
}

TEST_CASE("Per-band flags rule: a band without signal is empty and flagged, the others keep their magnitude",
          "[output][seams]") {
  const auto all = render::load_bands(GLINT_ASSETS_DIR);
  const std::vector<render::Band> bands = {render::find_band(all, "U"), render::find_band(all, "V")};
  render::PhotometryInput lit, dark;
  lit.intensity_m2 = 1.0 / 3.0;
  lit.intensity_sigma_m2 = 1e-3;
  lit.range_m = 3.6e7;
  dark = lit;
  dark.intensity_m2 = 0.0;
  dark.intensity_sigma_m2 = 0.0;
  LightCurveRow row = observable_row(0);
  row.bands.clear();
  row.bands.push_back(make_band_sample(bands[0], dark, true, row.flags));
  row.bands.push_back(make_band_sample(bands[1], lit, true, row.flags));
  CHECK(row.flags == kFlagNoSignal);
  CHECK_FALSE(row.bands[0].mag);
  REQUIRE(row.bands[1].mag);
  CHECK(std::abs(*row.bands[1].mag - 12.2143156406) < 1e-6);  // the hand value of test_photometry.cpp
  const LightCurveLayout layout{{"U", "V"}, {}};
  CHECK_NOTHROW(check_row(layout, row));
  // the band order does not matter: the dark band second gives the same cells
  std::uint32_t flags = 0;
  auto v = make_band_sample(bands[1], lit, true, flags);
  auto u = make_band_sample(bands[0], dark, true, flags);
  CHECK(flags == kFlagNoSignal);
  CHECK(*v.mag == *row.bands[1].mag);
  CHECK_FALSE(u.mag);
  // geometry blanks every band, signal or not
  flags = kFlagDaylight;
  CHECK_FALSE(make_band_sample(bands[1], lit, true, flags).mag);
}

TEST_CASE("simulate with a band of zero reflectance: that band empty and no_signal, the other band measured",
          "[pipeline][seams]") {
  // An assets folder with one extra material: black in U, grey elsewhere.
  const std::string assets = tmp_dir("assets");
  fs::create_directories(assets + "/materials");
  for (const auto& e : fs::directory_iterator(GLINT_ASSETS_DIR)) {
    if (e.path().filename() == "materials") continue;
    fs::create_symlink(e.path(), assets + "/" + e.path().filename().string());
  }
  for (const auto& e : fs::directory_iterator(std::string(GLINT_ASSETS_DIR) + "/materials"))
    fs::create_symlink(e.path(), assets + "/materials/" + e.path().filename().string());
  std::ofstream(assets + "/materials/black_in_u.json")
      << R"({"name": "black_in_u", "model": "lambert", "description": "test", "albedo": {"U": 0.0, "B": 0.5, "V": 0.5, "R": 0.5, "I": 0.5,)"
      << R"("g": 0.5, "r": 0.5, "i": 0.5, "z": 0.5, "clear": 0.5}})";

  json doc = sphere_scenario(3, {"U", "V"});
  doc["object"]["materials"] = {{"sphere", "black_in_u"}};
  const std::string d = tmp_dir("zero_u");
  RunOptions opt;
  opt.out_dir = d;
  opt.progress = Progress::Mode::quiet;
  Simulation sim(parse_scenario(doc), SimulationOptions{assets, 1});
  SeriesSink sink(sim.layout(), sim.epoch_count());
  REQUIRE_NOTHROW(run_curve(sim, sink, opt));  // was exit 4: "no magnitude in band U and no reason flag"
  const auto& s = sink.series();
  for (std::size_t i = 0; i < sim.epoch_count(); ++i) {
    CHECK(s.flags[i] == kFlagNoSignal);
    CHECK(std::isnan(s.mag[0][i]));
    CHECK(std::isfinite(s.mag[1][i]));
  }
  fs::remove_all(assets);
  fs::remove_all(d);
}

TEST_CASE("The executor bounds the threads of concurrent runs and never makes a run wait for another",
          "[pipeline][seams]") {
  Executor pool(2);
  std::mutex mu;
  std::set<std::thread::id> ids;
  std::atomic<int> active{0}, peak{0};
  auto run = [&](int items) {
    std::atomic<int> next{0};
    pool.run_workers(8, [&] {
      {
        std::lock_guard<std::mutex> lk(mu);
        ids.insert(std::this_thread::get_id());
      }
      const int a = ++active;
      for (int p = peak; a > p && !peak.compare_exchange_weak(p, a);) {
      }
      while (next.fetch_add(1) < items) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      --active;
    });
  };
  std::vector<std::thread> callers;
  for (int k = 0; k < 4; ++k) callers.emplace_back(run, 50);
  for (auto& t : callers) t.join();
  CHECK(peak <= 2 + 4);       // the pool's 2 threads plus the 4 callers, not 4 × 8
  CHECK(ids.size() <= 2 + 4);

  // A long job holds both pool threads; a second run's caller does all of its own work and
  // returns without waiting for them (its queued copies are withdrawn).
  std::atomic<bool> release{false};
  std::thread hog([&] {
    pool.run_workers(3, [&] {
      while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::atomic<int> done{0};
  pool.run_workers(4, [&] { ++done; });
  CHECK(done >= 1);
  release = true;
  hog.join();
  // an exception in a copy reaches the caller
  CHECK_THROWS_WITH(pool.run_workers(2, [] { throw std::runtime_error("boom"); }), "boom");
}
