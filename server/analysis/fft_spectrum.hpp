#pragma once
// Power spectrum of an evenly sampled series by FFT (FFTW3, real-to-complex). The mean is
// removed first; zero padding by `oversample` interpolates the spectrum between the 1/T bins.
// Normalisation: amplitude_k = 2 |X_k| / N, so a sinusoid A sin(2 pi f t) at a bin centre has
// amplitude A; power_k = amplitude_k^2.
#include <vector>

#include "server/analysis/time_series.hpp"

namespace glint::analysis {

struct Spectrum {
  std::vector<double> frequency_hz;
  std::vector<double> power;
};

/// InputError unless the series is evenly sampled with at least 4 samples; oversample >= 1.
Spectrum fft_power_spectrum(const TimeSeries& series, int oversample = 1);

}  // namespace glint::analysis
