#pragma once
// Generalised Lomb-Scargle periodogram (Zechmeister & Kürster 2009): a sinusoid plus a
// floating mean fitted at each frequency by weighted least squares, for uneven sampling and
// gaps. Power is the "standard" normalisation, (chi2_ref - chi2(f)) / chi2_ref in [0, 1],
// identical to astropy's LombScargle(t, y, dy, fit_mean=True, center_data=True).
// False-alarm probabilities follow Baluev (2008) as astropy's method="baluev".
#include <vector>

#include "server/analysis/fft_spectrum.hpp"
#include "server/analysis/time_series.hpp"

namespace glint::analysis {

/// A uniform frequency grid f_k = f_min + k df, k = 0..count-1.
struct FrequencyGrid {
  double f_min_hz = 0.0, df_hz = 0.0;
  std::size_t count = 0;
  double at(std::size_t k) const { return f_min_hz + df_hz * static_cast<double>(k); }
  double f_max_hz() const { return count ? at(count - 1) : f_min_hz; }
};

/// astropy's autofrequency: df = 1/(T spp), f_min = df/2 unless given, up to
/// nyquist_factor x the pseudo-Nyquist frequency N/(2T) unless f_max is given (> 0).
FrequencyGrid auto_frequency_grid(const TimeSeries& series, double samples_per_peak = 5.0,
                                  double nyquist_factor = 1.0, double f_min_hz = -1.0,
                                  double f_max_hz = -1.0);

/// GLS power at every grid frequency. Needs at least 3 samples and a non-constant y.
std::vector<double> lomb_scargle_power(const TimeSeries& series, const FrequencyGrid& grid);
Spectrum lomb_scargle(const TimeSeries& series, const FrequencyGrid& grid);

/// Probability that noise alone gives a peak this high anywhere in (0, f_max]: Baluev's
/// alias-free bound, as astropy's false_alarm_probability(method="baluev").
double false_alarm_probability(double power, const TimeSeries& series, double f_max_hz);
/// Single-frequency false-alarm probability (1 - power)^((N-3)/2).
double false_alarm_single(double power, std::size_t n);

/// Spectral window |sum_i exp(2 pi i f t_i)|^2 / N^2 (equal weights): the periodogram of the sampling
/// pattern; its peaks are where aliases of a real signal appear.
std::vector<double> spectral_window(const TimeSeries& series, const FrequencyGrid& grid);

}  // namespace glint::analysis
