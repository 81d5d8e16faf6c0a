#include "server/analysis/analyze_curve.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/core/error.hpp"

namespace glint::analysis {
namespace {

TimeSeries to_quantity(const TimeSeries& s, const std::string& quantity) {
  if (quantity == "mag") return s;
  if (quantity != "flux") throw InputError(ErrorCode::invalid_value, "quantity", "expected \"mag\" or \"flux\", got \"" + quantity + "\"");
  std::vector<double> sorted = s.y;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double m0 = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  TimeSeries f = s;
  for (std::size_t i = 0; i < s.size(); ++i) {
    f.y[i] = std::pow(10.0, -0.4 * (s.y[i] - m0));
    if (s.weighted()) f.sigma[i] = f.y[i] * 0.4 * std::log(10.0) * s.sigma[i];
  }
  return f;
}

nlohmann::json peak_json(const LabelledPeak& lp, std::size_t rank) {
  const Peak& p = lp.peak;
  nlohmann::json j = {{"rank", rank},
                      {"frequency_hz", p.frequency_hz},
                      {"frequency_sigma_hz", p.frequency_sigma_hz},
                      {"period_s", 1.0 / p.frequency_hz},
                      {"amplitude", p.amplitude},
                      {"amplitude_sigma", p.amplitude_sigma},
                      {"power", p.power},
                      {"fap", p.fap},
                      {"significant", p.significant},
                      {"alias_of_rank", nullptr},
                      {"label", nullptr}};
  if (p.alias_of) {
    j["alias_of_rank"] = *p.alias_of + 1;
    j["alias_window_hz"] = p.alias_window_hz;
  }
  if (lp.label)
    j["label"] = {{"text", lp.label->text()}, {"a", lp.label->a}, {"b", lp.label->b},
                  {"residual_hz", lp.label->residual_hz}, {"matched", lp.label->matched}};
  return j;
}

}  // namespace

double label_tolerance_hz(const CurveAnalysis& a, const Peak& p) {
  return std::max(0.5 / a.baseline_s, 3.0 * p.frequency_sigma_hz);
}

CurveAnalysis analyze_series(const TimeSeries& input, const AnalysisOptions& o) {
  check_series(input, "light curve");
  if (input.size() < 8)
    throw InputError(ErrorCode::invalid_value, "light curve", "frequency analysis needs at least 8 observable samples, got " +
                                                           std::to_string(input.size()));
  CurveAnalysis a;
  a.quantity = o.quantity;
  a.samples = input.size();
  a.baseline_s = input.baseline_s();
  a.cadence_s = median_cadence_s(input);
  a.even = evenly_sampled(input);
  // A constant curve has no periodic signal; detrending it would leave only rounding noise.
  const auto [lo, hi] = std::minmax_element(input.y.begin(), input.y.end());
  if (*hi - *lo <= 1e-12 * std::max(1.0, std::abs(*hi))) {
    a.series = input;
    return a;
  }
  TimeSeries q = to_quantity(input, o.quantity);
  a.series = o.detrend_order >= 0 ? detrend(q, o.detrend_order, &a.trend) : q;
  PeakOptions po = o.peaks;
  if (po.estimator == Estimator::fft && !a.even)
    throw InputError(ErrorCode::invalid_value, "--method", "fft needs evenly spaced samples without gaps; use lomb-scargle");
  a.result = extract_peaks(a.series, po);
  if (a.even && a.series.size() >= 4) a.fft = fft_power_spectrum(a.series, 4);
  for (const Peak& p : a.result.peaks) {
    LabelledPeak lp{p, std::nullopt};
    if (o.p_phi_s && o.p_psi_s)
      lp.label = label_frequency(p.frequency_hz, 1.0 / *o.p_phi_s, 1.0 / *o.p_psi_s, label_tolerance_hz(a, p), o.label_order);
    a.peaks.push_back(lp);
  }
  if (!a.significant()) return a;
  if (o.fold) {
    // Around the dominant period: a light curve with two maxima per cycle folds best on twice it.
    const double p0 = 1.0 / a.peaks.front().peak.frequency_hz;
    FoldOptions fo;
    fo.p_min_s = 0.5 * p0;
    fo.p_max_s = std::min(4.5 * p0, a.baseline_s);
    fo.count = 1500;
    if (fo.p_max_s > fo.p_min_s) {
      a.pdm = pdm_search(a.series, fo);
      a.string_length = string_length_search(a.series, fo);
    }
  }
  if (o.pair_candidates > 0) {
    std::vector<double> f;
    double tol = 0.0;
    for (const auto& lp : a.peaks)
      if (lp.peak.significant && !lp.peak.alias_of) {
        f.push_back(lp.peak.frequency_hz);
        tol = std::max(tol, label_tolerance_hz(a, lp.peak));
      }
    if (f.size() >= 2) {
      PeriodPairOptions pp;
      pp.tolerance_hz = tol;
      pp.max_candidates = o.pair_candidates;
      pp.min_ratio = o.pair_min_ratio;
      a.pairs = rank_period_pairs(f, a.series, pp);
    }
  }
  return a;
}

nlohmann::json to_json(const CurveAnalysis& a, bool with_spectra) {
  nlohmann::json j;
  j["quantity"] = a.quantity;
  j["samples"] = a.samples;
  j["baseline_s"] = a.baseline_s;
  j["cadence_s"] = a.cadence_s;
  j["evenly_sampled"] = a.even;
  j["resolution_hz"] = a.result.resolution_hz;
  j["detrend_coefficients"] = a.trend.coefficients;
  j["significant"] = a.significant();
  if (!a.significant()) j["note"] = "no significant peak";
  j["peaks"] = nlohmann::json::array();
  for (std::size_t i = 0; i < a.peaks.size(); ++i) j["peaks"].push_back(peak_json(a.peaks[i], i + 1));
  j["fit_rms"] = a.result.fit.rms;
  j["window_peaks_hz"] = a.result.window_peaks_hz;
  if (a.pdm) j["pdm"] = {{"best_period_s", a.pdm->best_period_s}, {"theta", a.pdm->best_statistic}};
  if (a.string_length)
    j["string_length"] = {{"best_period_s", a.string_length->best_period_s}, {"theta", a.string_length->best_statistic}};
  j["period_pairs"] = nlohmann::json::array();
  for (const auto& c : a.pairs) {
    nlohmann::json labels = nlohmann::json::array();
    for (const auto& l : c.labels) labels.push_back(l.matched ? nlohmann::json(l.text()) : nlohmann::json(nullptr));
    j["period_pairs"].push_back({{"P_phi_s", c.p_phi_s}, {"P_psi_s", c.p_psi_s}, {"explained", c.explained},
                                 {"total_order", c.total_order}, {"rms", c.rms}, {"labels", labels}});
  }
  if (with_spectra) {
    j["periodogram"] = {{"frequency_hz", a.result.periodogram.frequency_hz}, {"power", a.result.periodogram.power}};
  }
  return j;
}

}  // namespace glint::analysis
