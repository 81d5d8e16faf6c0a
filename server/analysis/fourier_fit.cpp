#include "server/analysis/fourier_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "dynamics/core/error.hpp"

namespace glint::analysis {
namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

struct Linear {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
};

double weight(const TimeSeries& s, std::size_t i) { return s.weighted() ? 1.0 / s.sigma[i] : 1.0; }

// Linear amplitudes for fixed frequencies (the start of the iteration).
Eigen::VectorXd linear_amplitudes(const TimeSeries& s, const std::vector<double>& f, double t_ref) {
  const std::size_t n = s.size(), k = f.size();
  Eigen::MatrixXd a(n, 1 + 2 * k);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight(s, i), t = s.t_s[i] - t_ref;
    a(i, 0) = w;
    for (std::size_t j = 0; j < k; ++j) {
      a(i, 1 + 2 * j) = w * std::cos(kTwoPi * f[j] * t);
      a(i, 2 + 2 * j) = w * std::sin(kTwoPi * f[j] * t);
    }
    b(i) = w * s.y[i];
  }
  return a.colPivHouseholderQr().solve(b);
}

// Parameters p = [c0, a_1, b_1, ..., a_k, b_k, f_1, ..., f_k].
double model(const Eigen::VectorXd& p, std::size_t k, double t) {
  double v = p(0);
  for (std::size_t j = 0; j < k; ++j) {
    const double x = kTwoPi * p(1 + 2 * k + j) * t;
    v += p(1 + 2 * j) * std::cos(x) + p(2 + 2 * j) * std::sin(x);
  }
  return v;
}

double chi2(const TimeSeries& s, const Eigen::VectorXd& p, std::size_t k, double t_ref) {
  double c = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = weight(s, i) * (s.y[i] - model(p, k, s.t_s[i] - t_ref));
    c += r * r;
  }
  return c;
}

Eigen::MatrixXd jacobian(const TimeSeries& s, const Eigen::VectorXd& p, std::size_t k, double t_ref) {
  Eigen::MatrixXd j(s.size(), 1 + 3 * k);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double w = weight(s, i), t = s.t_s[i] - t_ref;
    j(i, 0) = w;
    for (std::size_t q = 0; q < k; ++q) {
      const double x = kTwoPi * p(1 + 2 * k + q) * t, c = std::cos(x), sn = std::sin(x);
      j(i, 1 + 2 * q) = w * c;
      j(i, 2 + 2 * q) = w * sn;
      j(i, 1 + 2 * k + q) = w * kTwoPi * t * (-p(1 + 2 * q) * sn + p(2 + 2 * q) * c);
    }
  }
  return j;
}

}  // namespace

double SinusoidFit::eval(double t_s) const {
  double v = offset;
  for (const auto& term : terms)
    v += term.amplitude * std::cos(kTwoPi * term.frequency_hz * (t_s - t_ref_s) - term.phase_rad);
  return v;
}

SinusoidFit fit_sinusoids(const TimeSeries& s, const std::vector<double>& f0, int max_iterations) {
  const std::size_t n = s.size(), k = f0.size();
  if (n <= 1 + 3 * k)
    throw InputError(ErrorCode::invalid_value, "fourier fit", std::to_string(k) + " frequencies need more than " +
                                                           std::to_string(1 + 3 * k) + " samples, got " + std::to_string(n));
  SinusoidFit fit;
  fit.t_ref_s = 0.5 * (s.t_s.front() + s.t_s.back());
  Eigen::VectorXd p(1 + 3 * k);
  p.head(1 + 2 * k) = linear_amplitudes(s, f0, fit.t_ref_s);
  for (std::size_t j = 0; j < k; ++j) p(1 + 2 * k + j) = f0[j];
  double c = chi2(s, p, k, fit.t_ref_s), lambda = 1e-3;
  Eigen::MatrixXd jt_j;
  for (fit.iterations = 0; fit.iterations < max_iterations; ++fit.iterations) {
    const Eigen::MatrixXd jac = jacobian(s, p, k, fit.t_ref_s);
    Eigen::VectorXd r(n);
    for (std::size_t i = 0; i < n; ++i) r(i) = weight(s, i) * (s.y[i] - model(p, k, s.t_s[i] - fit.t_ref_s));
    jt_j = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd h = jt_j;
      h.diagonal() += lambda * jt_j.diagonal().cwiseMax(1e-300);
      const Eigen::VectorXd dp = h.ldlt().solve(g);
      const Eigen::VectorXd pn = p + dp;
      const double cn = chi2(s, pn, k, fit.t_ref_s);
      if (std::isfinite(cn) && cn <= c) {
        const double rel = (c - cn) / std::max(c, 1e-300);
        p = pn;
        c = cn;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (rel < 1e-12) fit.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) fit.converged = true;  // at a minimum to machine precision
    if (fit.converged) break;
  }
  // Covariance at the solution.
  const Eigen::MatrixXd jac = jacobian(s, p, k, fit.t_ref_s);
  const double dof = static_cast<double>(n) - static_cast<double>(p.size());
  const double s2 = c / dof;
  const Eigen::MatrixXd cov = (jac.transpose() * jac).completeOrthogonalDecomposition().pseudoInverse() * s2;
  fit.offset = p(0);
  for (std::size_t j = 0; j < k; ++j) {
    const double a = p(1 + 2 * j), b = p(2 + 2 * j);
    SinusoidTerm t;
    t.frequency_hz = p(1 + 2 * k + j);
    t.frequency_sigma_hz = std::sqrt(std::max(cov(1 + 2 * k + j, 1 + 2 * k + j), 0.0));
    t.amplitude = std::hypot(a, b);
    if (t.amplitude > 0.0) {
      const double va = cov(1 + 2 * j, 1 + 2 * j), vb = cov(2 + 2 * j, 2 + 2 * j), vab = cov(1 + 2 * j, 2 + 2 * j);
      t.amplitude_sigma = std::sqrt(std::max((a * a * va + b * b * vb + 2 * a * b * vab), 0.0)) / t.amplitude;
    }
    t.phase_rad = std::atan2(b, a);
    fit.terms.push_back(t);
  }
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = s.y[i] - model(p, k, s.t_s[i] - fit.t_ref_s);
    ss += r * r;
  }
  fit.rms = std::sqrt(ss / static_cast<double>(n));
  return fit;
}

TwoPeriodFit fit_two_period_series(const TimeSeries& s, double f_phi, double f_psi, int m) {
  if (m < 1 || m > 8) throw InputError(ErrorCode::invalid_value, "fourier fit", "order m must be 1..8");
  std::vector<double> f;
  for (int i = 1; i <= m; ++i) f.push_back(i * f_phi);
  for (int j = 1; j <= m; ++j)
    for (int i = -m; i <= m; ++i) f.push_back(i * f_phi + j * f_psi);
  const std::size_t n = s.size();
  Eigen::MatrixXd a(n, 1 + 2 * f.size());
  Eigen::VectorXd b(n);
  const double t_ref = 0.5 * (s.t_s.front() + s.t_s.back());
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight(s, i), t = s.t_s[i] - t_ref;
    a(i, 0) = w;
    for (std::size_t j = 0; j < f.size(); ++j) {
      a(i, 1 + 2 * j) = w * std::cos(kTwoPi * f[j] * t);
      a(i, 2 + 2 * j) = w * std::sin(kTwoPi * f[j] * t);
    }
    b(i) = w * s.y[i];
  }
  // Column pivoting copes with terms that coincide (e.g. a zero frequency) or outnumber the data.
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd r = (b - a * c);
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) ss += (r(i) / weight(s, i)) * (r(i) / weight(s, i));
  TwoPeriodFit out;
  out.rms = std::sqrt(ss / static_cast<double>(n));
  out.terms = static_cast<int>(f.size());
  return out;
}

}  // namespace glint::analysis
