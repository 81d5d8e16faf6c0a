#include "server/analysis/fft_spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numeric>

#include "dynamics/core/error.hpp"

namespace glint::analysis {
namespace {
// FFTW's planner is not thread-safe; execution of a plan is (fftw docs, "Thread safety").
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

Spectrum fft_power_spectrum(const TimeSeries& s, int oversample) {
  if (s.size() < 4) throw InputError(ErrorCode::invalid_value, "fft", "needs at least 4 samples, got " + std::to_string(s.size()));
  if (!evenly_sampled(s)) throw InputError(ErrorCode::invalid_value, "fft", "the FFT needs evenly spaced samples (use Lomb-Scargle)");
  if (oversample < 1 || oversample > 64) throw InputError(ErrorCode::invalid_value, "fft", "oversample must be 1..64");
  const int n = static_cast<int>(s.size());
  const int m = n * oversample;
  const double mean = std::accumulate(s.y.begin(), s.y.end(), 0.0) / n;
  std::vector<double> in(m, 0.0);
  for (int i = 0; i < n; ++i) in[i] = s.y[i] - mean;
  const int nc = m / 2 + 1;
  fftw_complex* out = fftw_alloc_complex(nc);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan = fftw_plan_dft_r2c_1d(m, in.data(), out, FFTW_ESTIMATE);
  }
  fftw_execute(plan);
  Spectrum sp;
  sp.frequency_hz.resize(nc);
  sp.power.resize(nc);
  const double dt = median_cadence_s(s);
  for (int k = 0; k < nc; ++k) {
    sp.frequency_hz[k] = k / (m * dt);
    const double a = 2.0 * std::hypot(out[k][0], out[k][1]) / n;
    sp.power[k] = a * a;
  }
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(out);
  return sp;
}

}  // namespace glint::analysis
