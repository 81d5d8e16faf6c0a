#include "server/survey/run_survey.hpp"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "dynamics/core/error.hpp"
#include "dynamics/time/epoch.hpp"
#include "server/analysis/analyze_curve.hpp"
#include "server/output/number_format.hpp"
#include "server/pipeline/object_assets.hpp"
#include "server/pipeline/simulation.hpp"
#include "server/scenario/scenario.hpp"
#include "server/survey/survey_results.hpp"

namespace glint::server {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Cancelled {};

bool cancel_requested(const SurveyRunOptions& o) {
  return (o.cancel && o.cancel->load(std::memory_order_relaxed)) || (o.control && o.control->cancelled());
}

std::size_t column_of(const LightCurveLayout& layout, const std::string& name) {
  for (std::size_t i = 0; i < layout.extra_columns.size(); ++i)
    if (layout.extra_columns[i] == name) return i;
  return layout.extra_columns.size();
}

std::string curve_csv(const LightCurveLayout& layout, const std::vector<LightCurveRow>& rows) {
  std::string s = "t_s,epoch_utc";
  for (const auto& b : layout.bands) s += ",mag_" + b + ",mag_" + b + "_sigma";
  s += ",phase_angle_deg,flags\n";
  for (const auto& r : rows) {
    append_number(s, r.t_s);
    s += "," + format_iso8601_utc(r.epoch);
    for (const auto& b : r.bands) {
      s += ",";
      append_cell(s, b.mag);
      s += ",";
      append_cell(s, b.mag_sigma);
    }
    s += ",";
    append_number(s, r.phase_angle_deg);
    s += "," + format_flags(r.flags) + "\n";
  }
  return s;
}

std::string spectrum_csv(const analysis::Spectrum& sp) {
  std::string s = "frequency_hz,power\n";
  for (std::size_t k = 0; k < sp.power.size(); ++k) {
    append_number(s, sp.frequency_hz[k]);
    s += ",";
    append_number(s, sp.power[k]);
    s += "\n";
  }
  return s;
}

json num_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

analysis::AnalysisOptions analysis_options(const SurveyAnalysisSpec& a) {
  analysis::AnalysisOptions o;
  o.quantity = a.quantity;
  o.detrend_order = a.detrend_order;
  o.peaks.max_peaks = a.max_peaks;
  o.peaks.fap_threshold = a.fap_threshold;
  o.peaks.samples_per_peak = a.samples_per_peak;
  o.peaks.estimator = a.estimator == "fft" ? analysis::Estimator::fft : analysis::Estimator::lomb_scargle;
  o.fold = false;           // the survey records peaks; folding is for single curves
  o.pair_candidates = 0;
  return o;
}

struct CurveTimes {
  double setup_s = 0, render_s = 0, analysis_s = 0, io_s = 0;
  std::uint64_t epochs = 0;
};

// Object assets (model, materials, bands, engine with its BVHs) shared by every curve whose
// /object and /render sections are the same: a pole survey builds one BVH.
class AssetCache {
 public:
  std::shared_ptr<const ObjectAssets> get(const Scenario& sc, const std::string& assets_dir) {
    const std::string key = sc.source.value("object", nlohmann::json()).dump() + sc.source.value("render", nlohmann::json()).dump();
    std::lock_guard<std::mutex> lock(mu_);
    auto& slot = cache_[key];
    if (!slot) slot = build_object_assets(sc, assets_dir, 1);
    return slot;
  }

 private:
  std::mutex mu_;
  std::map<std::string, std::shared_ptr<const ObjectAssets>> cache_;
};

// One curve: simulate, analyse, write its files (record last). Throws Cancelled.
void run_curve(const SurveySpec& spec, const SurveyCurve& curve, const SurveyRunOptions& o, AssetCache& assets,
               CurveTimes& times) {
  auto t0 = Clock::now();
  const Scenario sc = parse_scenario(curve.scenario);
  // The curve index is part of every sampling key: curves get independent noise from one seed.
  Simulation sim(sc, assets.get(sc, o.assets_dir), SimulationOptions{o.assets_dir, 1, curve.index});
  times.setup_s += since(t0);
  t0 = Clock::now();
  std::vector<LightCurveRow> rows;
  rows.reserve(sim.epoch_count());
  thread_local tbb::task_arena single(1);  // one render thread per curve worker
  for (std::size_t i = 0; i < sim.epoch_count(); ++i) {
    if (cancel_requested(o)) throw Cancelled{};
    single.execute([&] { rows.push_back(sim.compute_row(i)); });
  }
  times.render_s += since(t0);
  times.epochs += rows.size();

  t0 = Clock::now();
  std::size_t band = 0;
  for (std::size_t b = 0; b < sim.layout().bands.size(); ++b)
    if (sim.layout().bands[b] == spec.analysis.band) band = b;
  // Unweighted: the renderer's Monte-Carlo sigma is largest on the glints, so weighting by it
  // would suppress exactly the features whose frequencies the survey is after.
  analysis::TimeSeries series;
  for (const auto& r : rows)
    if (r.bands[band].mag) {
      series.t_s.push_back(r.t_s);
      series.y.push_back(*r.bands[band].mag);
    }
  const std::size_t c_phi = column_of(sim.layout(), "p_phi_s"), c_psi = column_of(sim.layout(), "p_psi_s");
  const double p_phi = rows.empty() || c_phi >= rows[0].extra.size() ? NAN : rows[0].extra[c_phi];
  const double p_psi = rows.empty() || c_psi >= rows[0].extra.size() ? NAN : rows[0].extra[c_psi];
  analysis::AnalysisOptions ao = analysis_options(spec.analysis);
  if (std::isfinite(p_phi) && std::isfinite(p_psi) && p_phi > 0 && p_psi > 0) {
    ao.p_phi_s = p_phi;
    ao.p_psi_s = p_psi;
  }
  json record = {{"curve", curve.index}, {"seed", curve.seed}};
  json params = json::array();
  for (std::size_t i = 0; i < curve.columns.size(); ++i) params.push_back({curve.columns[i], curve.cells[i]});
  record["parameters"] = params;
  const json& el = curve.scenario.contains("attitude") ? curve.scenario["attitude"] : json();
  record["mode"] = el.contains("elements") && el["elements"].contains("mode") ? el["elements"]["mode"] : json(nullptr);
  record["p_phi_s"] = num_or_null(p_phi);
  record["p_psi_s"] = num_or_null(p_psi);
  record["samples"] = series.size();
  // Render quality in the analysed band: the median 1σ of its magnitudes, and how many epochs
  // the renderer measured to worse than 1% (relative σ of the intensity): a fixed budget does
  // not reach 1% on dark epochs, and the survey says where (docs/surveys.md).
  {
    std::vector<double> sig;
    std::size_t noisy = 0;
    for (const auto& r : rows) {
      const auto& b = r.bands[band];
      if (b.mag_sigma) sig.push_back(*b.mag_sigma);
      if (b.intensity_m2 && b.intensity_sigma_m2 && *b.intensity_m2 > 0.0 && *b.intensity_sigma_m2 > 0.01 * *b.intensity_m2)
        ++noisy;
    }
    std::sort(sig.begin(), sig.end());
    record["mag_sigma_median"] = sig.empty() ? json(nullptr) : json(sig[sig.size() / 2]);
    record["epochs_noise_over_1pct"] = noisy;
  }
  record["phase_angle_deg"] = rows.empty() ? json::array({nullptr, nullptr}) : json::array({rows.front().phase_angle_deg, rows.back().phase_angle_deg});
  record["peaks"] = json::array();
  analysis::Spectrum spectrum;
  try {
    const analysis::CurveAnalysis a = analysis::analyze_series(series, ao);
    spectrum = a.result.periodogram;
    for (std::size_t i = 0; i < a.peaks.size(); ++i) {
      const auto& p = a.peaks[i].peak;
      const auto& l = a.peaks[i].label;
      record["peaks"].push_back({{"frequency_hz", p.frequency_hz}, {"frequency_sigma_hz", p.frequency_sigma_hz},
                                 {"amplitude", p.amplitude}, {"power", p.power}, {"fap", p.fap},
                                 {"significant", p.significant},
                                 {"alias_of_rank", p.alias_of ? json(*p.alias_of + 1) : json(nullptr)},
                                 {"label", l ? json(l->text()) : json(nullptr)},
                                 {"label_matched", l ? l->matched : false},
                                 {"label_residual_hz", l ? json(l->residual_hz) : json(nullptr)}});
    }
    record["significant"] = a.significant();
    record["note"] = a.significant() ? json(nullptr) : json("no significant peak");
  } catch (const InputError& e) {
    // Too few observable epochs (eclipse, horizon): the curve is recorded, not the survey failed.
    record["significant"] = false;
    record["note"] = e.what();
  }
  times.analysis_s += since(t0);

  t0 = Clock::now();
  const std::string stem = curve_stem(curve.index);
  if (o.keep == "curves") write_file_atomic(o.out_dir + "/curves/" + stem + ".csv", curve_csv(sim.layout(), rows));
  write_file_atomic(o.out_dir + "/spectra/" + stem + ".csv", spectrum_csv(spectrum));
  write_file_atomic(o.out_dir + "/curves/" + stem + ".json", record.dump(1) + "\n");  // last: marks it finished
  times.io_s += since(t0);
}

bool finished(const std::string& out_dir, std::size_t index) {
  return fs::exists(out_dir + "/curves/" + curve_stem(index) + ".json");
}

void remove_stale_temporaries(const std::string& out_dir) {
  for (const char* sub : {"/curves", "/spectra"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out_dir + sub, ec)) {
      const std::string n = e.path().filename().string();
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) fs::remove(e.path(), ec);
    }
  }
}

std::vector<json> load_records(const std::string& dir, std::size_t n) {
  std::vector<json> recs;
  recs.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string p = dir + "/curves/" + curve_stem(i) + ".json";
    recs.push_back(json::parse(read_text_file(p)));
  }
  return recs;
}

void prepare_dir(const SurveySpec& spec, const SurveyRunOptions& o) {
  const json manifest = make_manifest(spec, o.shard_index, o.shard_count, o.keep);
  const std::string mpath = o.out_dir + "/manifest.json";
  if (fs::exists(mpath)) {
    if (!o.resume)
      throw InputError(ErrorCode::conflicting_fields, o.out_dir, "holds a survey already; pass --resume to continue it or choose another --out");
    json old;
    try {
      old = json::parse(read_text_file(mpath));
    } catch (const json::exception&) {
      throw InputError(ErrorCode::invalid_json, mpath, "is not a survey manifest");
    }
    if (old.value("fingerprint", "") != manifest["fingerprint"] || old.value("shard", json()) != manifest["shard"] ||
        old.value("keep", "") != manifest["keep"])
      throw InputError(ErrorCode::inconsistent, mpath, "was written by a different survey, shard or --keep; cannot resume into it");
  } else {
    if (o.resume && fs::exists(o.out_dir) && !fs::is_empty(o.out_dir))
      throw InputError(ErrorCode::conflicting_fields, o.out_dir, "is not empty and has no manifest.json: not a survey folder");
    fs::create_directories(o.out_dir);
    write_file_atomic(mpath, manifest.dump(2) + "\n");
  }
  fs::create_directories(o.out_dir + "/curves");
  fs::create_directories(o.out_dir + "/spectra");
  remove_stale_temporaries(o.out_dir);
}

}  // namespace

std::vector<std::size_t> shard_curves(std::size_t n, std::size_t i, std::size_t count) {
  std::vector<std::size_t> c;
  for (std::size_t k = i; k < n; k += count) c.push_back(k);
  return c;
}

SurveyRunReport run_survey(const SurveySpec& spec, const SurveyRunOptions& o) {
  const auto t_start = Clock::now();
  if (o.shard_count < 1 || o.shard_index >= o.shard_count)
    throw InputError(ErrorCode::invalid_value, "--shard", "expected i/N with 0 <= i < N");
  if (o.keep != "curves" && o.keep != "spectra") throw InputError(ErrorCode::invalid_value, "--keep", "expected curves or spectra");
  SurveyRunReport rep;
  const std::vector<std::size_t> mine = shard_curves(spec.curve_count(), o.shard_index, o.shard_count);
  rep.curves = mine.size();
  // Every curve's scenario is checked before any work, so a bad variation fails fast.
  for (std::size_t i : mine) {
    try {
      parse_scenario(survey_curve(spec, i).scenario);
    } catch (const InputError& e) {
      throw InputError(e.code(), "curve " + std::to_string(i) + " " + e.where(), e.message() + " (after applying the variations)");
    }
  }
  prepare_dir(spec, o);
  std::vector<std::size_t> todo;
  for (std::size_t i : mine) {
    if (finished(o.out_dir, i)) ++rep.resumed;
    else todo.push_back(i);
  }
  const int workers = std::max(1, std::min<int>(o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
                                                static_cast<int>(std::max<std::size_t>(todo.size(), 1))));
  Progress::Options popt;
  popt.mode = o.progress;
  popt.unit = "curves";
  Progress progress("survey", todo.size(), popt);
  std::atomic<std::size_t> next{0}, finished_now{0};
  if (o.control) o.control->report(rep.resumed, mine.size());
  std::mutex mu;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  std::vector<CurveTimes> times(workers);
  AssetCache asset_cache;
  auto work = [&](int w) {
    for (;;) {
      if (stop.load() || cancel_requested(o)) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      try {
        run_curve(spec, survey_curve(spec, todo[k]), o, asset_cache, times[w]);
        progress.tick();
        if (o.control) o.control->report(rep.resumed + finished_now.fetch_add(1) + 1, mine.size());
      } catch (const Cancelled&) {
        return;
      } catch (const InputError& e) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure)
          failure = std::make_exception_ptr(InputError(e.code(), "curve " + std::to_string(todo[k]) + " " + e.where(), e.message()));
        stop = true;
        return;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
        stop = true;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work, w);
  for (auto& t : pool) t.join();
  progress.finish();
  for (const auto& t : times) {
    rep.setup_s += t.setup_s;
    rep.render_s += t.render_s;
    rep.analysis_s += t.analysis_s;
    rep.io_s += t.io_s;
    rep.epochs += t.epochs;
  }
  if (failure) std::rethrow_exception(failure);
  std::size_t done = 0;
  for (std::size_t i : mine) done += finished(o.out_dir, i) ? 1 : 0;
  rep.computed = done - rep.resumed;
  rep.cancelled = done < mine.size();
  if (!rep.cancelled && o.shard_count == 1) {
    const auto t0 = Clock::now();
    write_survey_summary(spec, load_records(o.out_dir, spec.curve_count()), o.out_dir);
    rep.io_s += since(t0);
    rep.summary_written = true;
  }
  rep.wall_s = since(t_start);
  return rep;
}

void merge_survey(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw InputError(ErrorCode::missing_field, "survey merge", "no shard folders given");
  json first;
  std::vector<json> manifests;
  for (const auto& d : dirs) {
    json m;
    try {
      m = json::parse(read_text_file(d + "/manifest.json"));
    } catch (const json::exception&) {
      throw InputError(ErrorCode::invalid_json, d + "/manifest.json", "is not a survey manifest");
    }
    if (!manifests.empty() && m.value("fingerprint", "") != manifests.front().value("fingerprint", ""))
      throw InputError(ErrorCode::inconsistent, d, "is a shard of a different survey than " + dirs.front());
    if (!manifests.empty() && m.value("keep", "") != manifests.front().value("keep", ""))
      throw InputError(ErrorCode::inconsistent, d, "was run with a different --keep than " + dirs.front());
    manifests.push_back(m);
  }
  const SurveySpec spec = parse_survey(manifests.front().at("survey"), ".");
  const std::string keep = manifests.front().value("keep", "spectra");
  const std::size_t n = spec.curve_count();
  std::vector<std::string> owner(n);
  for (const auto& d : dirs)
    for (std::size_t i = 0; i < n; ++i)
      if (finished(d, i)) {
        if (!owner[i].empty() && fs::weakly_canonical(owner[i]) != fs::weakly_canonical(d))
          throw InputError(ErrorCode::inconsistent, d, "curve " + std::to_string(i) + " is also in " + owner[i]);
        owner[i] = d;
      }
  for (std::size_t i = 0; i < n; ++i)
    if (owner[i].empty()) throw InputError(ErrorCode::inconsistent, "survey merge", "curve " + std::to_string(i) + " is in none of the folders (a shard not finished?)");
  fs::create_directories(out_dir + "/curves");
  fs::create_directories(out_dir + "/spectra");
  auto copy = [&](const std::string& from, const std::string& to) {
    if (fs::exists(to) && fs::equivalent(from, to)) return;
    write_file_atomic(to, read_text_file(from));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::string stem = curve_stem(i);
    if (keep == "curves") copy(owner[i] + "/curves/" + stem + ".csv", out_dir + "/curves/" + stem + ".csv");
    copy(owner[i] + "/spectra/" + stem + ".csv", out_dir + "/spectra/" + stem + ".csv");
    copy(owner[i] + "/curves/" + stem + ".json", out_dir + "/curves/" + stem + ".json");
  }
  write_file_atomic(out_dir + "/manifest.json", make_manifest(spec, 0, 1, keep).dump(2) + "\n");
  write_survey_summary(spec, load_records(out_dir, n), out_dir);
}

}  // namespace glint::server
