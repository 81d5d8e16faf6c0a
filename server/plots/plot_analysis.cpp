#include "server/plots/plot_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "server/plots/chart.hpp"

namespace glint::analysis {

double default_fold_period_s(const CurveAnalysis& a) {
  if (a.pdm) return a.pdm->best_period_s;
  if (!a.peaks.empty()) return 1.0 / a.peaks.front().peak.frequency_hz;
  return a.baseline_s;
}

void write_periodogram_png(const CurveAnalysis& a, const std::string& title, const std::string& path) {
  const Spectrum& sp = a.result.periodogram;
  std::vector<double> f_mhz(sp.frequency_hz.size());
  for (std::size_t k = 0; k < f_mhz.size(); ++k) f_mhz[k] = 1e3 * sp.frequency_hz[k];
  double pmax = 0.0;
  for (double p : sp.power) pmax = std::max(pmax, p);
  Chart c = make_chart(1200, 600, title, "frequency [mHz]", "GLS power", f_mhz.empty() ? 0.0 : f_mhz.front(),
                       f_mhz.empty() ? 1.0 : f_mhz.back(), 0.0, pmax > 0 ? 1.1 * pmax : 1.0);
  draw_line(c, f_mhz, sp.power, {160, 60, 0}, 1);
  for (std::size_t i = 0; i < a.peaks.size(); ++i) {
    const auto& p = a.peaks[i];
    char buf[96];
    std::snprintf(buf, sizeof buf, "#%zu %s%s", i + 1, p.label ? p.label->text().c_str() : "",
                  p.peak.significant ? "" : " (n.s.)");
    draw_vmarker(c, 1e3 * p.peak.frequency_hz, p.peak.significant ? cv::Scalar(0, 0, 200) : cv::Scalar(150, 150, 150), buf);
  }
  write_png(c.image, path);
}

void write_phase_folded_png(const CurveAnalysis& a, double period_s, const std::string& title, const std::string& path) {
  if (!(period_s > 0.0)) period_s = default_fold_period_s(a);
  const std::vector<double> ph = fold_phases(a.series, period_s);
  double lo = 1e300, hi = -1e300;
  for (double v : a.series.y) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.05 * (hi - lo);
  char t[160];
  std::snprintf(t, sizeof t, "%s  folded on P = %.2f s (%.3f min)", title.c_str(), period_s, period_s / 60.0);
  const bool mag = a.quantity == "mag";
  Chart c = make_chart(1200, 600, t, "phase", mag ? "detrended magnitude (bright up)" : "detrended relative flux", 0.0, 1.0,
                       lo - pad, hi + pad, mag);
  draw_points(c, ph, a.series.y, {160, 60, 0}, 2);
  write_png(c.image, path);
}

}  // namespace glint::analysis
