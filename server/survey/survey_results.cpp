#include "server/survey/survey_results.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "dynamics/core/error.hpp"
#include "server/plots/plots_module.hpp"
#include "server/output/number_format.hpp"

namespace glint::server {
namespace {

using nlohmann::json;

std::string cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  std::string s;
  append_number(s, v.get<double>());
  return s;
}

struct Histogram {
  std::vector<std::pair<std::string, std::size_t>> rows;  // by count desc, then label
  std::size_t total = 0;
};

Histogram histogram(const std::vector<json>& records, std::size_t rank) {
  std::map<std::string, std::size_t> counts;
  for (const auto& r : records) ++counts[histogram_label(r, rank)];
  Histogram h;
  for (const auto& [k, v] : counts) {
    h.rows.emplace_back(k, v);
    h.total += v;
  }
  std::stable_sort(h.rows.begin(), h.rows.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return h;
}

std::string histogram_csv(const Histogram& h) {
  std::string s = "label,count,fraction\n";
  for (const auto& [label, n] : h.rows) {
    s += label + "," + std::to_string(n) + ",";
    append_number(s, h.total ? static_cast<double>(n) / static_cast<double>(h.total) : 0.0);
    s += "\n";
  }
  return s;
}

void histogram_png(const Histogram& h, const std::string& title, const std::string& path) {
  BarChart c{title, "harmonic label (a f_phi + b f_psi)", "curves", {}, {}};
  for (std::size_t i = 0; i < std::min<std::size_t>(h.rows.size(), 16); ++i) {
    c.labels.push_back(h.rows[i].first);
    c.values.push_back(static_cast<double>(h.rows[i].second));
  }
  const std::string tmp = path + ".tmp.png";
  plots().write_bar_chart_png(c, tmp);
  std::filesystem::rename(tmp, path);
}

json histogram_json(const Histogram& h) {
  json a = json::array();
  for (const auto& [label, n] : h.rows)
    a.push_back({{"label", label}, {"count", n}, {"fraction", h.total ? static_cast<double>(n) / static_cast<double>(h.total) : 0.0}});
  return a;
}

}  // namespace

std::string curve_stem(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "curve_%06zu", index);
  return buf;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ComputeError(ErrorCode::io_error, "cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw ComputeError(ErrorCode::io_error, "cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw ComputeError(ErrorCode::io_error, "cannot rename " + tmp + ": " + ec.message());
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(ErrorCode::file_not_found, path, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json make_manifest(const SurveySpec& spec, std::size_t shard_index, std::size_t shard_count, const std::string& keep) {
  json canon = spec.source;
  canon["base"] = spec.base;
  return {{"schema", "glint.survey-output/1"},
          {"fingerprint", survey_fingerprint(spec)},
          {"curves", spec.curve_count()},
          {"shard", shard_count > 1 ? json(std::to_string(shard_index) + "/" + std::to_string(shard_count)) : json(nullptr)},
          {"keep", keep},
          {"survey", canon}};
}

std::string histogram_label(const json& r, std::size_t rank) {
  const json& peaks = r.at("peaks");
  std::size_t k = 0;
  for (const auto& p : peaks) {
    if (!p.at("significant").get<bool>()) continue;
    if (k++ != rank) continue;
    if (p.at("label").is_null()) return "unlabelled";
    return p.at("label_matched").get<bool>() ? p.at("label").get<std::string>() : "unmatched";
  }
  return "none";
}

void write_survey_summary(const SurveySpec& spec, const std::vector<json>& records, const std::string& dir) {
  // survey.csv: parameters of each curve, its true periods, then the ranked peaks.
  std::string csv = "curve,seed";
  const std::vector<std::string> params = records.empty() ? std::vector<std::string>{} : [&] {
    std::vector<std::string> p;
    for (const auto& kv : records.front().at("parameters")) p.push_back(kv.at(0).get<std::string>());
    return p;
  }();
  for (const auto& p : params) csv += "," + p;
  csv += ",mode,true_p_phi_s,true_p_psi_s,samples,phase_angle_start_deg,phase_angle_end_deg,mag_sigma_median,"
         "epochs_noise_over_1pct,significant";
  const int k = spec.analysis.max_peaks;
  for (int i = 1; i <= k; ++i) {
    const std::string n = std::to_string(i);
    csv += ",f" + n + "_hz,f" + n + "_sigma_hz,amp" + n + ",power" + n + ",fap" + n + ",significant" + n + ",label" + n +
           ",label" + n + "_residual_hz,alias" + n;
  }
  csv += "\n";
  std::size_t significant = 0;
  for (const auto& r : records) {
    csv += cell(r.at("curve")) + "," + cell(r.at("seed"));
    for (const auto& kv : r.at("parameters")) csv += "," + cell(kv.at(1));
    csv += "," + cell(r.at("mode")) + "," + cell(r.at("p_phi_s")) + "," + cell(r.at("p_psi_s")) + "," + cell(r.at("samples")) +
           "," + cell(r.at("phase_angle_deg").at(0)) + "," + cell(r.at("phase_angle_deg").at(1)) + "," +
           cell(r.value("mag_sigma_median", json(nullptr))) + "," + cell(r.value("epochs_noise_over_1pct", json(nullptr))) + "," +
           cell(r.at("significant"));
    if (r.at("significant").get<bool>()) ++significant;
    const json& peaks = r.at("peaks");
    for (int i = 0; i < k; ++i) {
      if (static_cast<std::size_t>(i) < peaks.size()) {
        const json& p = peaks[i];
        csv += "," + cell(p.at("frequency_hz")) + "," + cell(p.at("frequency_sigma_hz")) + "," + cell(p.at("amplitude")) + "," +
               cell(p.at("power")) + "," + cell(p.at("fap")) + "," + cell(p.at("significant")) + "," + cell(p.at("label")) + "," +
               cell(p.at("label_residual_hz")) + "," + cell(p.at("alias_of_rank"));
      } else {
        csv += ",,,,,,,,,";
      }
    }
    csv += "\n";
  }
  write_file_atomic(dir + "/survey.csv", csv);
  const Histogram dom = histogram(records, 0), second = histogram(records, 1);
  write_file_atomic(dir + "/histogram_dominant.csv", histogram_csv(dom));
  write_file_atomic(dir + "/histogram_second.csv", histogram_csv(second));
  const std::string title = spec.name.empty() ? std::string("survey") : spec.name;
  histogram_png(dom, title + ": dominant frequency (" + std::to_string(records.size()) + " curves)", dir + "/histogram_dominant.png");
  histogram_png(second, title + ": second frequency", dir + "/histogram_second.png");
  json canon = spec.source;
  canon["base"] = spec.base;
  json summary = {{"schema", "glint.survey-result/1"},
                  {"name", spec.name},
                  {"fingerprint", survey_fingerprint(spec)},
                  {"curves", records.size()},
                  {"curves_with_significant_peak", significant},
                  {"analysis", {{"band", spec.analysis.band}, {"quantity", spec.analysis.quantity},
                                {"detrend_order", spec.analysis.detrend_order}, {"max_peaks", spec.analysis.max_peaks},
                                {"estimator", spec.analysis.estimator}, {"fap_threshold", spec.analysis.fap_threshold},
                                {"samples_per_peak", spec.analysis.samples_per_peak}}},
                  {"histograms", {{"dominant", histogram_json(dom)}, {"second", histogram_json(second)}}},
                  {"survey", canon}};
  write_file_atomic(dir + "/survey.json", summary.dump(2) + "\n");
}

}  // namespace glint::server
