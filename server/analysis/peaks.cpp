#include "server/analysis/peaks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dynamics/core/error.hpp"

namespace glint::analysis {
namespace {

// Vertex of the parabola through the three grid points around a maximum.
double refine_vertex(const FrequencyGrid& g, const std::vector<double>& p, std::size_t k) {
  if (k == 0 || k + 1 >= p.size()) return g.at(k);
  const double a = p[k - 1], b = p[k], c = p[k + 1];
  const double den = a - 2.0 * b + c;
  const double off = den < 0.0 ? 0.5 * (a - c) / den : 0.0;
  return g.at(k) + std::clamp(off, -0.5, 0.5) * g.df_hz;
}

bool constant(const std::vector<double>& y) {
  return std::all_of(y.begin(), y.end(), [&](double v) { return v == y.front(); });
}

}  // namespace

std::vector<std::size_t> local_maxima(const std::vector<double>& p) {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const bool left = k == 0 || p[k] > p[k - 1];
    const bool right = k + 1 == p.size() || p[k] >= p[k + 1];
    if (left && right && p[k] > 0.0) idx.push_back(k);
  }
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p[a] > p[b]; });
  return idx;
}

PeakResult extract_peaks(const TimeSeries& s, const PeakOptions& opt) {
  if (s.size() < 8)
    throw InputError(ErrorCode::invalid_value, "analysis", "frequency analysis needs at least 8 samples, got " + std::to_string(s.size()));
  PeakResult out;
  const double T = s.baseline_s();
  out.resolution_hz = 1.0 / T;
  const double dt = median_cadence_s(s);
  const double f_min = opt.f_min_hz > 0.0 ? opt.f_min_hz : 1.0 / T;
  const double f_max = opt.f_max_hz > 0.0 ? opt.f_max_hz : 0.5 / dt;
  out.grid = auto_frequency_grid(s, opt.samples_per_peak, 1.0, f_min, f_max);
  if (constant(s.y)) return out;
  out.periodogram = lomb_scargle(s, out.grid);
  const bool use_fft = opt.estimator == Estimator::fft;
  if (use_fft && !evenly_sampled(s))
    throw InputError(ErrorCode::invalid_value, "analysis", "the FFT estimator needs evenly spaced samples (use lomb-scargle)");
  const int oversample = std::clamp(static_cast<int>(std::lround(opt.samples_per_peak)), 1, 64);

  // Prewhitening.
  std::vector<double> freqs, powers;
  TimeSeries residual = s;
  const int max_k = std::min<int>(opt.max_peaks, static_cast<int>((s.size() - 2) / 3));
  for (int it = 0; it < max_k; ++it) {
    if (constant(residual.y)) break;
    FrequencyGrid grid = out.grid;
    std::vector<double> p;
    if (use_fft) {
      Spectrum sp = fft_power_spectrum(residual, oversample);
      grid = FrequencyGrid{0.0, sp.frequency_hz[1], sp.frequency_hz.size()};
      p = std::move(sp.power);
      for (std::size_t k = 0; k < p.size(); ++k)
        if (grid.at(k) < f_min || grid.at(k) > f_max) p[k] = 0.0;
    } else {
      p = it == 0 ? out.periodogram.power : lomb_scargle_power(residual, out.grid);
    }
    std::optional<double> pick;
    double pick_power = 0.0;
    for (std::size_t k : local_maxima(p)) {
      const double f = refine_vertex(grid, p, k);
      // A frequency within half a resolution element of one already fitted is its residue.
      const bool taken = std::any_of(freqs.begin(), freqs.end(), [&](double g) { return std::abs(g - f) < 0.5 / T; });
      if (!taken) {
        pick = f;
        pick_power = use_fft ? lomb_scargle_power(residual, FrequencyGrid{f, 0.0, 1})[0] : p[k];
        break;
      }
    }
    if (!pick) break;
    const double fap = false_alarm_probability(pick_power, residual, out.grid.f_max_hz());
    if (opt.stop_at_insignificant && fap > opt.fap_threshold && it > 0) break;
    std::vector<double> trial = freqs;
    trial.push_back(*pick);
    SinusoidFit fit = fit_sinusoids(s, trial);
    // The fit may wander a frequency out of band or onto another: keep the guesses then. Out
    // of band includes below f_min: a pick at the grid's low edge drifted to a fraction of a
    // cycle per baseline (trend, with amplitudes of tens of magnitudes) while staying within
    // 1/T of its guess.
    bool sane = true;
    for (std::size_t j = 0; j < fit.terms.size(); ++j) {
      const double f = fit.terms[j].frequency_hz;
      if (!(f >= 0.98 * f_min && f <= 1.02 * f_max) || std::abs(f - trial[j]) > 1.0 / T) sane = false;
    }
    if (!sane) {
      fit = fit_sinusoids(s, trial, 0);
    }
    freqs.clear();
    for (const auto& t : fit.terms) freqs.push_back(t.frequency_hz);
    powers.push_back(pick_power);
    out.fit = fit;
    for (std::size_t i = 0; i < s.size(); ++i) residual.y[i] = s.y[i] - fit.eval(s.t_s[i]);
    Peak pk;
    pk.power = pick_power;
    pk.fap = fap;
    pk.significant = fap <= opt.fap_threshold;
    out.peaks.push_back(pk);
    if (!pk.significant && opt.stop_at_insignificant) break;
  }
  for (std::size_t j = 0; j < out.peaks.size(); ++j) {
    const auto& t = out.fit.terms[j];
    out.peaks[j].frequency_hz = t.frequency_hz;
    out.peaks[j].frequency_sigma_hz = t.frequency_sigma_hz;
    out.peaks[j].amplitude = t.amplitude;
    out.peaks[j].amplitude_sigma = t.amplitude_sigma;
  }
  std::stable_sort(out.peaks.begin(), out.peaks.end(), [](const Peak& a, const Peak& b) { return a.amplitude > b.amplitude; });

  // Aliases: window peaks up to just beyond the sampling frequency (for even sampling the
  // window repeats at 1/dt, so f and 1/dt - f are indistinguishable).
  // The window's peaks are 1/T wide: 3 grid points per resolution element find them.
  const FrequencyGrid wg = auto_frequency_grid(s, 3.0, 1.0, 0.5 / T, 1.05 / dt);
  const std::vector<double> wp = spectral_window(s, wg);
  for (std::size_t k : local_maxima(wp)) {
    if (out.window_peaks_hz.size() >= 4 || wp[k] < 0.1) break;
    if (wg.at(k) > 1.0 / T) out.window_peaks_hz.push_back(refine_vertex(wg, wp, k));
  }
  for (std::size_t j = 1; j < out.peaks.size(); ++j)
    for (std::size_t i = 0; i < j && !out.peaks[j].alias_of; ++i)
      for (double fw : out.window_peaks_hz) {
        const double fi = out.peaks[i].frequency_hz, fj = out.peaks[j].frequency_hz;
        if (std::abs(fj - (fi + fw)) < 0.5 / T || std::abs(fj - std::abs(fi - fw)) < 0.5 / T) {
          out.peaks[j].alias_of = static_cast<int>(i);
          out.peaks[j].alias_window_hz = fw;
          break;
        }
      }
  return out;
}

}  // namespace glint::analysis
