#include "server/analysis/lomb_scargle.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/core/error.hpp"

namespace glint::analysis {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

std::vector<double> normalised_weights(const TimeSeries& s) {
  std::vector<double> w(s.size(), 1.0);
  if (s.weighted())
    for (std::size_t i = 0; i < s.size(); ++i) w[i] = 1.0 / (s.sigma[i] * s.sigma[i]);
  double sum = 0.0;
  for (double v : w) sum += v;
  for (double& v : w) v /= sum;
  return w;
}

// cos/sin(2 pi f_k t) for consecutive grid frequencies by rotation (plain doubles: std::complex
// multiplication goes through __muldc3 without -ffast-math), re-seeded every kReseed steps so
// rounding never accumulates beyond ~1e-13.
template <class Fn>
void for_each_phase(double t, const FrequencyGrid& g, Fn&& fn) {
  constexpr std::size_t kReseed = 128;
  const double step = kTwoPi * std::fmod(g.df_hz * t, 1.0);
  const double cs = std::cos(step), ss = std::sin(step);
  double c = 1.0, sn = 0.0;
  for (std::size_t k0 = 0; k0 < g.count; k0 += kReseed) {
    const double x = kTwoPi * std::fmod(g.at(k0) * t, 1.0);
    c = std::cos(x);
    sn = std::sin(x);
    const std::size_t k1 = std::min(g.count, k0 + kReseed);
    for (std::size_t k = k0; k < k1; ++k) {
      fn(k, c, sn);
      const double cn = c * cs - sn * ss;
      sn = sn * cs + c * ss;
      c = cn;
    }
  }
}

}  // namespace

FrequencyGrid auto_frequency_grid(const TimeSeries& s, double spp, double nyquist_factor,
                                  double f_min_hz, double f_max_hz) {
  const double T = s.baseline_s();
  if (!(T > 0.0)) throw InputError(ErrorCode::invalid_value, "frequency grid", "needs at least two samples at different times");
  if (!(spp > 0.0) || !(nyquist_factor > 0.0)) throw InputError(ErrorCode::invalid_value, "frequency grid", "samples_per_peak and nyquist_factor must be positive");
  FrequencyGrid g;
  g.df_hz = 1.0 / (T * spp);
  g.f_min_hz = f_min_hz >= 0.0 ? f_min_hz : 0.5 * g.df_hz;
  const double fmax = f_max_hz > 0.0 ? f_max_hz : nyquist_factor * 0.5 * static_cast<double>(s.size()) / T;
  if (!(fmax > g.f_min_hz)) throw InputError(ErrorCode::invalid_value, "frequency grid", "maximum frequency must exceed the minimum");
  g.count = 1 + static_cast<std::size_t>(std::llround((fmax - g.f_min_hz) / g.df_hz));
  return g;
}

std::vector<double> lomb_scargle_power(const TimeSeries& s, const FrequencyGrid& g) {
  const std::size_t n = s.size();
  if (n < 3) throw InputError(ErrorCode::invalid_value, "lomb-scargle", "needs at least 3 samples, got " + std::to_string(n));
  const std::vector<double> w = normalised_weights(s);
  double ymean = 0.0;
  for (std::size_t i = 0; i < n; ++i) ymean += w[i] * s.y[i];
  double yy = 0.0;
  for (std::size_t i = 0; i < n; ++i) yy += w[i] * (s.y[i] - ymean) * (s.y[i] - ymean);
  if (!(yy > 0.0)) throw InputError(ErrorCode::invalid_value, "lomb-scargle", "the values are constant: no periodic signal");
  // Weighted sums per frequency: C, S, YC, YS, CC, CS (SS = 1 - CC). y is centred, so Y = 0.
  std::vector<double> C(g.count, 0.0), S(g.count, 0.0), YC(g.count, 0.0), YS(g.count, 0.0),
      CC(g.count, 0.0), CS(g.count, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = w[i], wy = w[i] * (s.y[i] - ymean);
    for_each_phase(s.t_s[i], g, [&](std::size_t k, double c, double sn) {
      C[k] += wi * c;
      S[k] += wi * sn;
      YC[k] += wy * c;
      YS[k] += wy * sn;
      CC[k] += wi * c * c;
      CS[k] += wi * c * sn;
    });
  }
  std::vector<double> p(g.count);
  for (std::size_t k = 0; k < g.count; ++k) {
    const double cc = CC[k] - C[k] * C[k];
    const double ss = (1.0 - CC[k]) - S[k] * S[k];
    const double cs = CS[k] - C[k] * S[k];
    const double d = cc * ss - cs * cs;
    p[k] = d > 0.0 ? (ss * YC[k] * YC[k] + cc * YS[k] * YS[k] - 2.0 * cs * YC[k] * YS[k]) / (yy * d) : 0.0;
  }
  return p;
}

Spectrum lomb_scargle(const TimeSeries& s, const FrequencyGrid& g) {
  Spectrum sp;
  sp.power = lomb_scargle_power(s, g);
  sp.frequency_hz.resize(g.count);
  for (std::size_t k = 0; k < g.count; ++k) sp.frequency_hz[k] = g.at(k);
  return sp;
}

double false_alarm_single(double power, std::size_t n) {
  const double z = std::clamp(power, 0.0, 1.0);
  return std::pow(1.0 - z, 0.5 * (static_cast<double>(n) - 3.0));
}

double false_alarm_probability(double power, const TimeSeries& s, double f_max_hz) {
  const std::size_t n = s.size();
  const double z = std::clamp(power, 0.0, 1.0);
  const std::vector<double> w = normalised_weights(s);
  double tm = 0.0, t2 = 0.0;
  // Centre the times first so the variance does not cancel catastrophically.
  const double t0 = s.t_s.empty() ? 0.0 : s.t_s.front();
  for (std::size_t i = 0; i < n; ++i) {
    tm += w[i] * (s.t_s[i] - t0);
    t2 += w[i] * (s.t_s[i] - t0) * (s.t_s[i] - t0);
  }
  const double t_eff = std::sqrt(4.0 * M_PI * (t2 - tm * tm));
  const double W = f_max_hz * t_eff;
  const double nh = static_cast<double>(n) - 1.0, nk = static_cast<double>(n) - 3.0;
  const double gamma = std::sqrt(2.0 / nh) * std::exp(std::lgamma(nh / 2.0) - std::lgamma((nh - 1.0) / 2.0));
  const double tau = gamma * W * std::pow(1.0 - z, 0.5 * (nk - 1.0)) * std::sqrt(0.5 * nh * z);
  const double fap_s = false_alarm_single(z, n);
  return -std::expm1(-tau) + fap_s * std::exp(-tau);
}

std::vector<double> spectral_window(const TimeSeries& s, const FrequencyGrid& g) {
  // The sampling pattern alone: equal weights, whatever the errors.
  const std::vector<double> w(s.size(), 1.0 / static_cast<double>(std::max<std::size_t>(s.size(), 1)));
  std::vector<double> re(g.count, 0.0), im(g.count, 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double wi = w[i];
    for_each_phase(s.t_s[i], g, [&](std::size_t k, double c, double sn) {
      re[k] += wi * c;
      im[k] += wi * sn;
    });
  }
  std::vector<double> p(g.count);
  for (std::size_t k = 0; k < g.count; ++k) p[k] = re[k] * re[k] + im[k] * im[k];
  return p;
}

}  // namespace glint::analysis
