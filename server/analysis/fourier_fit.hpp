#pragma once
// Least-squares Fourier-series fits.
//  * fit_sinusoids: the iterated multi-frequency fit the thesis uses after the periodogram
//    (§6.1.2): y = c0 + sum_j a_j cos 2 pi f_j t + b_j sin 2 pi f_j t with the frequencies free,
//    refined by damped Gauss-Newton (Levenberg-Marquardt) from the periodogram's estimates.
//    Uncertainties from the covariance s^2 (J^T W J)^-1, s^2 the reduced chi^2.
//  * fit_two_period_series: thesis eq. 6.3, the 2-D series of order m in f_phi and f_psi at
//    fixed frequencies (linear), giving the rms residual eq. 6.4.
#include <vector>

#include "server/analysis/time_series.hpp"

namespace glint::analysis {

struct SinusoidTerm {
  double frequency_hz = 0.0, frequency_sigma_hz = 0.0;
  double amplitude = 0.0, amplitude_sigma = 0.0;  ///< half peak-to-peak, units of y
  double phase_rad = 0.0;                          ///< of cos(2 pi f (t - t_ref) - phase)
};

struct SinusoidFit {
  double offset = 0.0;
  double t_ref_s = 0.0;  ///< time origin of the phases (mid-baseline)
  std::vector<SinusoidTerm> terms;
  double rms = 0.0;      ///< rms residual (unweighted)
  int iterations = 0;
  bool converged = false;
  double eval(double t_s) const;
};

/// Refines `frequencies_hz` (initial guesses). Needs more samples than parameters (3k + 1).
SinusoidFit fit_sinusoids(const TimeSeries& series, const std::vector<double>& frequencies_hz,
                          int max_iterations = 50);

struct TwoPeriodFit {
  double rms = 0.0;  ///< eq. 6.4
  int terms = 0;     ///< number of cosine/sine pairs fitted
};
/// Eq. 6.3 of order m (1..8) at fixed f_phi, f_psi.
TwoPeriodFit fit_two_period_series(const TimeSeries& series, double f_phi_hz, double f_psi_hz, int m);

}  // namespace glint::analysis
