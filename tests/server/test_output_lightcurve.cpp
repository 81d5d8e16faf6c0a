#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "dynamics/core/error.hpp"

#include "server/output/lightcurve_writer.hpp"
#include "server/pipeline/ordered_workers.hpp"
#include "server/output/read_lightcurve.hpp"
#include "server/output/number_format.hpp"

using namespace glint;
using namespace glint::server;
namespace fs = std::filesystem;

namespace {
std::string tmp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("glint_test_output_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}
// Temporary files of the writer (<name>.<pid>-<n>.part) left in `dir`.
int part_files(const std::string& dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".part") ++n;
  return n;
}
std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

const Epoch kStart = parse_iso8601_utc("2005-04-20T03:00:00Z");

// A synthetic row: every 7th epoch in umbra, every 11th below the horizon, others observable.
LightCurveRow make_row(std::uint64_t i) {
  LightCurveRow r;
  r.index = i;
  r.t_s = 2.5 * static_cast<double>(i);
  r.epoch = kStart + r.t_s;
  r.phase_angle_deg = 20.0 + 0.01 * static_cast<double>(i);
  r.range_m = 3.7e7 + 123.456 * static_cast<double>(i);
  r.az_deg = 180.0 + std::sin(0.01 * static_cast<double>(i));
  r.el_deg = (i % 11 == 0) ? -3.0 : 45.0 + std::cos(0.01 * static_cast<double>(i));
  if (i % 11 != 0) r.airmass = 1.0 / std::sin(r.el_deg * M_PI / 180.0);
  r.sunlit_fraction = (i % 7 == 0) ? 0.0 : 1.0;
  r.sun_dir_body = {0.6, 0.8, 0.0};
  r.obs_dir_body = {0.0, std::cos(0.1 * static_cast<double>(i)), std::sin(0.1 * static_cast<double>(i))};
  r.q_BN = {std::cos(0.05 * static_cast<double>(i)), 0.0, 0.0, std::sin(0.05 * static_cast<double>(i))};
  r.omega_body_rad_s = {0.0, 0.0, 0.1};
  if (i % 7 == 0) r.flags |= kFlagUmbra;
  if (i % 11 == 0) r.flags |= kFlagBelowHorizon;
  r.extra = {3520.0};
  for (int b = 0; b < 2; ++b) {
    BandSample s;
    s.intensity_m2 = 0.3 + 0.1 * std::sin(0.2 * static_cast<double>(i) + b);
    s.intensity_sigma_m2 = 0.001;
    if (!(r.flags & kUnobservableFlags)) {
      s.mag = 13.0 - 2.5 * std::log10(*s.intensity_m2) + 0.4 * b;
      s.mag_sigma = 1.0857 * 0.001 / *s.intensity_m2;
      s.extinction_mag = 0.11 * *r.airmass;
    } else {
      s.intensity_m2.reset();
      s.intensity_sigma_m2.reset();
    }
    r.bands.push_back(s);
  }
  return r;
}

LightCurveLayout layout() { return {{"V", "R"}, {"tumble_I_d_kgm2"}}; }

nlohmann::json metadata() {
  RunMetadata m;
  m.scenario = {{"name", "test"}};
  m.glint_version = "0.1.0";
  m.seed = 42;
  m.threads = 2;
  m.stage_timings_s = {{"geometry", 0.5}, {"render", 1.5}};
  m.bands = bands_metadata(glint::render::load_bands(GLINT_ASSETS_DIR), true);
  return make_run_metadata(m);
}
}  // namespace

TEST_CASE("CSV header is the issue-7 contract, then the added columns", "[output]") {
  auto cols = lightcurve_columns(layout());
  const std::vector<std::string> contract = {
      "epoch_utc", "t_s", "mag_V", "mag_V_sigma", "intensity_V_m2", "mag_R", "mag_R_sigma", "intensity_R_m2",
      "phase_angle_deg", "range_m", "az_deg", "el_deg", "airmass", "sunlit_fraction", "sun_dir_body_x",
      "sun_dir_body_y", "sun_dir_body_z", "obs_dir_body_x", "obs_dir_body_y", "obs_dir_body_z", "q_w", "q_x",
      "q_y", "q_z", "flags"};
  REQUIRE(cols.size() == contract.size() + 2 + 2 + 3 + 1);
  CHECK(std::equal(contract.begin(), contract.end(), cols.begin()));
  CHECK(cols.back() == "tumble_I_d_kgm2");
}

TEST_CASE("Numbers are shortest round-trip text, non-finite are empty", "[output]") {
  std::string s;
  append_number(s, 0.1);
  CHECK(s == "0.1");
  s.clear();
  append_number(s, -0.0);
  CHECK(s == "0");
  s.clear();
  CHECK_FALSE(append_number(s, std::nan("")));
  CHECK(s.empty());
  append_json_number(s, std::nullopt);
  CHECK(s == "null");
  // Round trip of 10^4 random doubles over many magnitudes is exact (bit for bit).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-300, 300);
  for (int k = 0; k < 10000; ++k) {
    double v = std::pow(10.0, u(rng) / 10.0) * (k % 2 ? -1 : 1);
    std::string t;
    append_number(t, v);
    double back = 0;
    std::from_chars(t.data(), t.data() + t.size(), back);
    REQUIRE(back == v);
  }
}

TEST_CASE("Flags vocabulary formats and parses", "[output]") {
  CHECK(format_flags(0).empty());
  CHECK(format_flags(kFlagUmbra | kFlagBelowHorizon | kFlagDaylight) == "umbra;below_horizon;daylight");
  CHECK(parse_flags("umbra;below_horizon;daylight") == (kFlagUmbra | kFlagBelowHorizon | kFlagDaylight));
  for (std::uint32_t f = 0; f <= kAllFlags; ++f) REQUIRE(parse_flags(format_flags(f)) == f);
  CHECK_THROWS_AS(parse_flags("cloudy"), glint::InputError);
}

TEST_CASE("Rows pushed out of order from 4 threads give byte-identical files", "[output]") {
  constexpr std::uint64_t kRows = 2000;
  const std::string d1 = tmp_dir("serial"), d4 = tmp_dir("parallel");
  {
    LightCurveWriter w(layout(), {d1, true, true, true, kRows, 6});
    for (std::uint64_t i = 0; i < kRows; ++i) w.push(make_row(i));
    CHECK(w.max_pending() == 0);  // in order: nothing is buffered
    w.finish(metadata());
  }
  {
    LightCurveWriter w(layout(), {d4, true, true, true, kRows, 6});
    // Workers take blocks of 16 epochs and push each block in shuffled order.
    std::atomic<std::uint64_t> next_block{0};
    std::vector<std::thread> ts;
    for (int t = 0; t < 4; ++t)
      ts.emplace_back([&, t] {
        std::mt19937 rng(static_cast<unsigned>(t));
        for (std::uint64_t b; (b = next_block.fetch_add(16)) < kRows;) {
          std::vector<std::uint64_t> idx;
          for (std::uint64_t i = b; i < std::min(b + 16, kRows); ++i) idx.push_back(i);
          std::shuffle(idx.begin(), idx.end(), rng);
          for (auto i : idx) w.push(make_row(i));
        }
      });
    for (auto& t : ts) t.join();
    w.finish(metadata());
  }
  const std::string csv1 = slurp(d1 + "/lightcurve.csv"), csv4 = slurp(d4 + "/lightcurve.csv");
  CHECK(csv1.size() > 100000);
  CHECK(csv1 == csv4);
  CHECK(slurp(d1 + "/lightcurve.json") == slurp(d4 + "/lightcurve.json"));  // same metadata here
  CHECK(part_files(d1) == 0);
  fs::remove_all(d1);
  fs::remove_all(d4);
}

TEST_CASE("wait_for_slot bounds the reorder buffer independently of the epoch count", "[output]") {
  // 4 workers claim indices from an atomic counter (ascending) and compute them at uneven
  // speeds; with wait_for_slot the buffer never exceeds the capacity (16 rows), whatever
  // the scheduling, and the file equals the serial one.
  constexpr std::uint64_t kRows = 3000;
  const std::string d = tmp_dir("bounded"), ds = tmp_dir("bounded_serial");
  LightCurveWriterOptions o{d, true, false, false, kRows, 6};
  o.reorder_capacity = 16;
  std::size_t max_pending = 0;
  {
    LightCurveWriter w(layout(), o);
    std::atomic<std::uint64_t> next{0};
    std::vector<std::thread> ts;
    for (int t = 0; t < 4; ++t)
      ts.emplace_back([&, t] {
        for (std::uint64_t i; (i = next.fetch_add(1)) < kRows;) {
          w.wait_for_slot(i);
          LightCurveRow r = make_row(i);
          if ((i + static_cast<std::uint64_t>(t)) % 97 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
          w.push(std::move(r));
        }
      });
    for (auto& t : ts) t.join();
    max_pending = w.max_pending();
    w.finish(metadata());
  }
  CHECK(max_pending < 16);
  {
    LightCurveWriter w(layout(), {ds, true, false, false, kRows, 6});
    for (std::uint64_t i = 0; i < kRows; ++i) w.push(make_row(i));
    w.finish(metadata());
  }
  CHECK(slurp(d + "/lightcurve.csv") == slurp(ds + "/lightcurve.csv"));
  fs::remove_all(d);
  fs::remove_all(ds);
}

TEST_CASE("CSV and JSON carry the same values; unobservable epochs have empty magnitudes", "[output]") {
  const std::string d = tmp_dir("values");
  constexpr std::uint64_t kRows = 80;
  {
    LightCurveWriter w(layout(), {d, true, true, true, kRows, 3});
    for (std::uint64_t i = kRows; i-- > 0;) w.push(make_row(i));  // fully reversed
    CHECK(w.max_pending() == kRows - 1);
    w.finish(metadata());
    CHECK(w.plot_series().t_s.size() == kRows);
    CHECK(std::isnan(w.plot_series().mag[0][0]));  // epoch 0: umbra and below horizon
  }
  auto lines = lines_of(slurp(d + "/lightcurve.csv"));
  REQUIRE(lines.size() == kRows + 1);
  auto cols = split(lines[0], ',');
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  std::ifstream jin(d + "/lightcurve.json");
  nlohmann::json j = nlohmann::json::parse(jin);
  CHECK(j["format"] == "glint-lightcurve/1");
  REQUIRE(j["rows"].size() == kRows);
  CHECK(j["metadata"]["seed"] == 42);
  CHECK(j["metadata"]["stage_timings_total_s"].get<double>() == 2.0);
  CHECK(j["metadata"]["scenario"]["name"] == "test");
  CHECK(j["metadata"]["bands"]["V"]["sun_mag_1au"] == -26.76);
  CHECK(j["metadata"]["bands"]["g"]["system"] == "AB");
  CHECK(j["metadata"]["flags_vocabulary"].size() == 6);

  for (std::uint64_t i = 0; i < kRows; ++i) {
    INFO("row " << i);
    const LightCurveRow ref = make_row(i);
    auto cells = split(lines[i + 1], ',');
    REQUIRE(cells.size() == cols.size());
    const auto& jr = j["rows"][i];
    CHECK(cells[col("epoch_utc")] == format_iso8601_utc(ref.epoch, 3));
    CHECK(jr["epoch_utc"] == cells[col("epoch_utc")]);
    // Exact round trip of doubles through both files.
    CHECK(std::stod(cells[col("range_m")]) == ref.range_m);
    CHECK(jr["range_m"].get<double>() == ref.range_m);
    CHECK(std::stod(cells[col("q_w")]) == ref.q_BN[0]);
    CHECK(std::stod(cells[col("tumble_I_d_kgm2")]) == 3520.0);
    CHECK(cells[col("flags")] == format_flags(ref.flags));
    std::vector<std::string> jflags = jr["flags"];
    CHECK(jflags.size() == static_cast<std::size_t>(__builtin_popcount(ref.flags)));
    if (ref.flags & kUnobservableFlags) {
      CHECK(cells[col("mag_V")].empty());
      CHECK(cells[col("mag_R_sigma")].empty());
      CHECK(jr["mag_V"].is_null());
    } else {
      CHECK(std::stod(cells[col("mag_V")]) == *ref.bands[0].mag);
      CHECK(jr["mag_R"].get<double>() == *ref.bands[1].mag);
      CHECK(std::stod(cells[col("airmass")]) == *ref.airmass);
    }
    if (!ref.airmass) CHECK(cells[col("airmass")].empty());
  }
  fs::remove_all(d);
}

TEST_CASE("An all-unobservable light curve is still a complete flagged table", "[output]") {
  const std::string d = tmp_dir("dark");
  {
    LightCurveWriter w({{"V"}, {}}, {d, true, true, false, 5, 3});
    for (std::uint64_t i = 0; i < 5; ++i) {
      LightCurveRow r;
      r.index = i;
      r.epoch = kStart + static_cast<double>(i);
      r.t_s = static_cast<double>(i);
      r.flags = kFlagDaylight | kFlagBelowMinElevation;
      r.bands.resize(1);
      w.push(r);
    }
    w.finish(metadata());
  }
  auto lines = lines_of(slurp(d + "/lightcurve.csv"));
  REQUIRE(lines.size() == 6);
  CHECK(lines[1].find(",below_min_elevation;daylight,") != std::string::npos);
  CHECK(lines[1].rfind("2005-04-20T03:00:00.000Z,0,,,,", 0) == 0);
  fs::remove_all(d);
}

TEST_CASE("Rows that break the output contract are refused", "[output]") {
  const std::string d = tmp_dir("contract");
  LightCurveWriter w(layout(), {d, true, true, false, std::nullopt, 3});
  auto r = make_row(1);  // observable
  r.bands[0].mag.reset();
  CHECK_THROWS_AS(w.push(r), glint::InternalError);  // missing magnitude without a reason
  r = make_row(7);                                // umbra
  r.bands[1].mag = 12.0;
  CHECK_THROWS_AS(w.push(r), glint::InternalError);  // magnitude on an unobservable epoch
  r = make_row(1);
  r.bands.pop_back();
  CHECK_THROWS_AS(w.push(r), glint::InternalError);
  r = make_row(1);
  r.extra.clear();
  CHECK_THROWS_AS(w.push(r), glint::InternalError);
  w.push(make_row(0));
  CHECK_THROWS_AS(w.push(make_row(0)), glint::InternalError);  // duplicate
  w.push(make_row(2));
  CHECK_THROWS_AS(w.finish(metadata()), glint::InternalError);  // row 1 never arrived
}

TEST_CASE("An unfinished writer leaves no files behind", "[output]") {
  const std::string d = tmp_dir("abort");
  {
    LightCurveWriter w(layout(), {d, true, true, false, std::nullopt, 3});
    w.push(make_row(0));
    CHECK(part_files(d) == 2);  // csv and json, under unique temporary names
  }
  CHECK(part_files(d) == 0);
  CHECK_FALSE(fs::exists(d + "/lightcurve.csv"));
  CHECK_FALSE(fs::exists(d + "/lightcurve.json"));
  fs::remove_all(d);
}

TEST_CASE("An unwritable output folder is an InputError naming the folder, not a CLI flag", "[output]") {
  try {
    LightCurveWriter w(layout(), {"/proc/glint_cannot_write_here", true, true, false, std::nullopt, 3});
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(e.code() == ErrorCode::io_error);
    CHECK(e.where() == "/proc/glint_cannot_write_here");
    CHECK(std::string(e.what()).find("--") == std::string::npos);
  }
}

TEST_CASE("compute_rows_ordered: same bytes with 1 and 3 threads, bounded buffer", "[output]") {
  constexpr std::uint64_t kRows = 1500;
  std::string text[2];
  int k = 0;
  for (int threads : {1, 3}) {
    const std::string d = tmp_dir("ordered" + std::to_string(threads));
    LightCurveWriterOptions o{d, true, true, false, kRows, 6};
    o.reorder_capacity = 8;
    LightCurveWriter w(layout(), o);
    RunControl control;
    std::uint64_t reported = 0, calls = 0;
    control.on_progress([&](std::uint64_t done, std::uint64_t total) {
      CHECK(done >= reported);  // serialised and non-decreasing
      CHECK(total == kRows);
      reported = done;
      ++calls;
    });
    compute_rows_ordered(kRows, threads, w, [](std::uint64_t i) { return make_row(i); }, &control);
    CHECK(reported == kRows);
    CHECK(calls == kRows);
    CHECK(w.max_pending() < 8);
    w.finish(metadata());
    text[k++] = slurp(d + "/lightcurve.csv");
    fs::remove_all(d);
  }
  CHECK(text[0] == text[1]);
}

TEST_CASE("compute_rows_ordered: a failing epoch stops the run and leaves no files", "[output]") {
  const std::string d = tmp_dir("failing");
  {
    LightCurveWriterOptions o{d, true, true, false, std::nullopt, 6};
    o.reorder_capacity = 4;
    LightCurveWriter w(layout(), o);
    // Row 10 fails while other workers may already wait for slots beyond it: they must wake.
    CHECK_THROWS_WITH(compute_rows_ordered(1000, 3, w,
                                           [](std::uint64_t i) {
                                             if (i == 10) throw std::runtime_error("render failed");
                                             return make_row(i);
                                           }),
                      "render failed");
    // Rows after the failed one can never be written (the files stay in epoch order); rows
    // before it may or may not have reached the writer when the abort came (thread timing).
    CHECK(w.rows_written() <= 10);
    CHECK_THROWS_AS(w.finish(metadata()), glint::InternalError);
  }
  CHECK_FALSE(fs::exists(d + "/lightcurve.csv"));
  CHECK(part_files(d) == 0);
  fs::remove_all(d);
}

TEST_CASE("The plot series read back from lightcurve.csv equals the collected one", "[output]") {
  const std::string d = tmp_dir("readback");
  PlotSeries collected;
  {
    LightCurveWriter w(layout(), {d, true, false, true, 300, 6});
    for (std::uint64_t i = 0; i < 300; ++i) w.push(make_row(i));
    w.finish(metadata());
    collected = w.plot_series();
  }
  PlotSeries back = read_plot_series_csv(d + "/lightcurve.csv");
  CHECK(back.bands == collected.bands);
  CHECK(back.t_s == collected.t_s);  // exact: shortest round-trip text
  CHECK(back.flags == collected.flags);
  REQUIRE(back.mag.size() == 2);
  for (std::size_t b = 0; b < 2; ++b)
    for (std::size_t i = 0; i < 300; ++i) {
      if (std::isnan(collected.mag[b][i])) REQUIRE(std::isnan(back.mag[b][i]));
      else REQUIRE(back.mag[b][i] == collected.mag[b][i]);
    }
  CHECK(back.start_utc == "2005-04-20T03:00:00.000000Z");
  // A malformed cell names the file and line.
  {
    std::ofstream f(d + "/bad.csv");
    f << "epoch_utc,t_s,mag_V,flags\n2005-04-20T03:00:00Z,0,12.1,\n2005-04-20T03:00:01Z,1,x,\n";
  }
  try {
    read_plot_series_csv(d + "/bad.csv");
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(e.where().find("bad.csv line 3 mag_V") != std::string::npos);
  }
  fs::remove_all(d);
}
