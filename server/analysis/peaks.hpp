#pragma once
// Dominant frequencies of a light curve by iterative prewhitening: take the highest
// Lomb-Scargle peak of the residual, refit every frequency found so far together
// (fit_sinusoids, thesis §6.1.2 "iterated Fourier series"), subtract, repeat. The peaks are
// then ranked by fitted amplitude — the thesis ranks "the largest amplitude frequency".
// Each peak carries the periodogram power at which it was found, its Baluev false-alarm
// probability, and an alias mark when it sits at a stronger peak ± a peak of the spectral
// window (the sampling pattern and its gaps).
#include <optional>
#include <vector>

#include "server/analysis/fourier_fit.hpp"
#include "server/analysis/lomb_scargle.hpp"

namespace glint::analysis {

enum class Estimator { lomb_scargle, fft };

struct PeakOptions {
  int max_peaks = 5;
  /// Where the prewhitening looks for the next peak: the GLS periodogram, or (even sampling
  /// only) the zero-padded FFT power spectrum. Power and FAP are always the GLS values there.
  Estimator estimator = Estimator::lomb_scargle;
  double samples_per_peak = 5.0;   ///< grid oversampling of the 1/T resolution (the fit refines)
  double f_min_hz = -1.0;          ///< default 1/T: below one cycle per baseline is trend
  double f_max_hz = -1.0;          ///< default the Nyquist frequency of the median cadence
  double fap_threshold = 0.01;     ///< a peak is "significant" below this FAP
  bool stop_at_insignificant = true;
};

struct Peak {
  double frequency_hz = 0.0, frequency_sigma_hz = 0.0;
  double amplitude = 0.0, amplitude_sigma = 0.0;
  double power = 0.0;  ///< GLS power of the residual at which it was found
  double fap = 1.0;
  bool significant = false;
  std::optional<int> alias_of;          ///< index (in the ranked list) of the stronger peak
  double alias_window_hz = 0.0;         ///< the window frequency that links them
};

struct PeakResult {
  std::vector<Peak> peaks;          ///< by amplitude, largest first
  Spectrum periodogram;             ///< GLS of the input series (before prewhitening)
  FrequencyGrid grid;
  SinusoidFit fit;                  ///< the final multi-frequency fit
  double resolution_hz = 0.0;       ///< 1/T
  std::vector<double> window_peaks_hz;  ///< strongest spectral-window peaks used for aliases
};

/// InputError for fewer than 8 samples; a constant series gives no peaks (not an error).
PeakResult extract_peaks(const TimeSeries& series, const PeakOptions& options = {});

/// Indices of the local maxima of `power`, highest first.
std::vector<std::size_t> local_maxima(const std::vector<double>& power);

}  // namespace glint::analysis
