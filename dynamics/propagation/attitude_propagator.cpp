#include "dynamics/propagation/attitude_propagator.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>

#include "dynamics/core/error.hpp"

namespace glint {
namespace ode = boost::numeric::odeint;
using Vec = std::vector<double>;

namespace {
// Inverse Vandermonde matrix for nodes θ = 0, 0.2, …, 1: coefficients of the degree-5 polynomial
// through six samples of Dormand–Prince's continuous extension (itself degree 5 in θ, so exact).
struct Quintic {
  Eigen::Matrix<double, 6, 6> inv;
  Quintic() {
    Eigen::Matrix<double, 6, 6> V;
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) V(i, k) = std::pow(i / 5.0, k);
    inv = V.inverse();
  }
};
const Quintic& quintic() {
  static const Quintic q;
  return q;
}
}  // namespace

const std::vector<std::string>& integrator_method_names() {
  static const std::vector<std::string> names{"dopri5", "rkf78"};
  return names;
}

std::string_view to_string(IntegratorMethod method) { return integrator_method_names()[static_cast<std::size_t>(method)]; }

double estimate_dense_steps(const IntegratorConfig& integrator, double omega_radps, double span_s) {
  const double tol = std::max(1e-16, std::min(integrator.rel_tol, std::max(integrator.abs_tol, integrator.rel_tol)));
  const double per_rad = 15.0 * std::pow(1e-10 / tol, 0.2);
  double steps = std::abs(omega_radps) * span_s * per_rad;
  if (integrator.max_step_s > 0.0) steps = std::max(steps, span_s / integrator.max_step_s);
  return steps + 100.0;
}

void DenseAttitudeTrajectory::append(double t0, double h, const double coeffs[7][6]) {
  if (t_.size() >= kMaxDenseSteps)
    throw ComputeError(ErrorCode::budget_exceeded, "the perturbed attitude history needs more than " + std::to_string(kMaxDenseSteps) +
                                              " integrator steps (the dense-history budget, docs/limits.md); shorten the "
                                              "time span or loosen the integrator tolerances");
  t_.push_back(t0);
  h_.push_back(h);
  for (int c = 0; c < 7; ++c)
    for (int k = 0; k < 6; ++k) c_.push_back(coeffs[c][k]);
}

AttitudeState DenseAttitudeTrajectory::at(double t) const {
  if (t_.empty() || t < t_.front() || t > span_s() * (1 + 1e-15) + 1e-12)
    throw ComputeError(ErrorCode::outside_span, "attitude requested outside the propagated span");
  size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  i = i == 0 ? 0 : i - 1;
  const double th = (t - t_[i]) / h_[i];
  double v[7];
  const double* c = &c_[i * 42];
  for (int k = 0; k < 7; ++k) {
    const double* a = c + 6 * k;
    v[k] = a[0] + th * (a[1] + th * (a[2] + th * (a[3] + th * (a[4] + th * a[5]))));
  }
  AttitudeState s;
  s.q_BN = Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized();
  s.omega_B_radps = Eigen::Vector3d(v[4], v[5], v[6]);
  return s;
}

AttitudePropagator::AttitudePropagator(const RigidBody& body, std::vector<std::shared_ptr<const TorqueModel>> torques,
                                       DissipationConfig dissipation, IntegratorConfig integrator,
                                       std::shared_ptr<const OrbitEnvironment> env, const Epoch& start)
    : body_(body), torques_(std::move(torques)), diss_(std::move(dissipation)), cfg_(std::move(integrator)),
      env_(std::move(env)), start_(start) {
  if (!(cfg_.abs_tol > 0) || !(cfg_.rel_tol > 0))
    throw InputError(ErrorCode::invalid_value, cfg_.pointer, "tolerances must be positive");
  // Every caller builds the environment with the torques (the scenario always has an orbit).
  GLINT_CHECK(torques_.empty() || env_, "torques need an orbit environment");
  if (diss_.slug) {
    if (!(diss_.slug->inertia_kgm2 > 0) || !(diss_.slug->damping_kgm2ps >= 0))
      throw InputError(ErrorCode::invalid_value, diss_.slug->pointer, "slug needs inertia_kgm2 > 0 and damping_kgm2ps >= 0");
    slug_at_ = dim_;
    dim_ += 3;
  }
  if (diss_.kane) {
    if (!(diss_.kane->inertia_kgm2 > 0) || !(diss_.kane->damping_kgm2ps >= 0))
      throw InputError(ErrorCode::invalid_value, diss_.kane->pointer, "damper needs inertia_kgm2 > 0 and damping_kgm2ps >= 0");
    kane_at_ = dim_;
    dim_ += 3;
  }
}

Vec AttitudePropagator::pack(const PropagatorState& s) const {
  Vec x(dim_);
  const Eigen::Quaterniond q = s.q_BN.normalized();
  x[0] = q.w(); x[1] = q.x(); x[2] = q.y(); x[3] = q.z();
  for (int i = 0; i < 3; ++i) x[4 + i] = s.omega_B[i];
  if (slug_at_) for (int i = 0; i < 3; ++i) x[slug_at_ + i] = s.sigma_B[i];
  if (kane_at_) for (int i = 0; i < 3; ++i) x[kane_at_ + i] = s.omega_d_B[i];
  return x;
}

PropagatorState AttitudePropagator::unpack(const Vec& x) const {
  PropagatorState s;
  s.q_BN = Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
  s.omega_B = {x[4], x[5], x[6]};
  if (slug_at_) s.sigma_B = {x[slug_at_], x[slug_at_ + 1], x[slug_at_ + 2]};
  if (kane_at_) s.omega_d_B = {x[kane_at_], x[kane_at_ + 1], x[kane_at_ + 2]};
  return s;
}

void AttitudePropagator::rhs(const Vec& x, Vec& dx, double t) const {
  ++calls_;
  const Eigen::Vector4d q(x[0], x[1], x[2], x[3]);
  const Eigen::Vector3d w(x[4], x[5], x[6]);
  const Eigen::Matrix3d& I = body_.inertia();
  Eigen::Vector3d M = -w.cross(I * w);
  if (!torques_.empty()) {
    const Epoch epoch = start_ + t;
    const EnvironmentSample env = env_->at(epoch);
    // R(q) of the (not exactly unit) integrated q, normalised: torques see a proper rotation.
    const Eigen::Matrix3d R = body_from_inertial(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized());
    const TorqueInput in{epoch, env, R, w};
    for (const auto& tm : torques_) M += tm->torque_B(in);
  }
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero(), wd = Eigen::Vector3d::Zero();
  if (slug_at_) {
    sigma = {x[slug_at_], x[slug_at_ + 1], x[slug_at_ + 2]};
    M += diss_.slug->damping_kgm2ps * sigma;
  }
  if (kane_at_) {
    wd = {x[kane_at_], x[kane_at_ + 1], x[kane_at_ + 2]};
    M += diss_.kane->damping_kgm2ps * (wd - w);
  }
  const Eigen::Vector3d wdot = body_.inertia_inverse() * M;
  const Eigen::Vector4d qdot = quaternion_rate_wxyz(q, w);
  for (int i = 0; i < 4; ++i) dx[i] = qdot[i];
  for (int i = 0; i < 3; ++i) dx[4 + i] = wdot[i];
  if (slug_at_) {
    const Eigen::Vector3d sd = -wdot - w.cross(sigma) - (diss_.slug->damping_kgm2ps / diss_.slug->inertia_kgm2) * sigma;
    for (int i = 0; i < 3; ++i) dx[slug_at_ + i] = sd[i];
  }
  if (kane_at_) {
    const Eigen::Vector3d dd = -(diss_.kane->damping_kgm2ps / diss_.kane->inertia_kgm2) * (wd - w) - w.cross(wd);
    for (int i = 0; i < 3; ++i) dx[kane_at_ + i] = dd[i];
  }
}

Eigen::Vector3d AttitudePropagator::total_angular_momentum_B(const PropagatorState& x) const {
  Eigen::Vector3d h = body_.inertia() * x.omega_B;
  if (diss_.slug) h += diss_.slug->inertia_kgm2 * (x.omega_B + x.sigma_B);
  if (diss_.kane) h += diss_.kane->inertia_kgm2 * x.omega_d_B;
  return h;
}

double AttitudePropagator::total_kinetic_energy(const PropagatorState& x) const {
  double t = body_.kinetic_energy(x.omega_B);
  if (diss_.slug) t += 0.5 * diss_.slug->inertia_kgm2 * (x.omega_B + x.sigma_B).squaredNorm();
  if (diss_.kane) t += 0.5 * diss_.kane->inertia_kgm2 * x.omega_d_B.squaredNorm();
  return t;
}

void AttitudePropagator::run(const PropagatorState& x0_in, double t_end, const std::vector<double>& samples,
                             const std::function<void(double, const PropagatorState&)>& on_sample,
                             DenseAttitudeTrajectory* dense, const std::function<void(double)>& progress) {
  if (!(t_end >= 0)) throw InputError(ErrorCode::invalid_value, "/time/duration_s", "propagation span must be >= 0");
  PropagatorState x0s = x0_in;
  if (diss_.kane && !diss_.kane->omega0_B_radps) x0s.omega_d_B = x0s.omega_B;
  if (diss_.kane && diss_.kane->omega0_B_radps) x0s.omega_d_B = *diss_.kane->omega0_B_radps;
  if (diss_.slug) x0s.sigma_B = diss_.slug->sigma0_B_radps;
  Vec x = pack(x0s);
  calls_ = 0;
  stats_ = {};
  auto sys = [this](const Vec& a, Vec& d, double t) { rhs(a, d, t); };
  size_t next = 0;
  auto emit_until = [&](double t_hi, const std::function<void(double, Vec&)>& state_at) {
    Vec tmp(dim_);
    while (next < samples.size() && samples[next] <= t_hi) {
      state_at(samples[next], tmp);
      if (on_sample) on_sample(samples[next], unpack(tmp));
      ++next;
    }
  };
  double t = 0.0, dt = std::min(cfg_.initial_step_s, t_end > 0 ? t_end : cfg_.initial_step_s);
  auto cap = [&](double h) { return cfg_.max_step_s > 0 ? std::min(h, cfg_.max_step_s) : h; };
  emit_until(0.0, [&](double, Vec& out) { out = x; });
  if (t_end == 0.0) { stats_.rhs_calls = calls_; return; }

  if (cfg_.method == IntegratorMethod::dopri5) {
    using Stepper = ode::controlled_runge_kutta<ode::runge_kutta_dopri5<Vec>>;
    Stepper stepper(Stepper::error_checker_type(cfg_.abs_tol, cfg_.rel_tol));
    Vec dxdt(dim_), xn(dim_), dxdtn(dim_), mid(dim_);
    sys(x, dxdt, t);
    const auto& Q = quintic();
    while (t < t_end) {
      double h = cap(std::min(dt, t_end - t));
      double tn = t;
      if (stepper.try_step(sys, x, dxdt, tn, xn, dxdtn, h) != ode::success) {
        ++stats_.rejected_steps;
        dt = h;
        continue;
      }
      ++stats_.accepted_steps;
      const double step = tn - t;
      auto calc = [&](double tq, Vec& out) { stepper.stepper().calc_state(tq, out, x, dxdt, t, xn, dxdtn, tn); };
      if (dense) {
        double vals[6][7];
        for (int j = 0; j < 6; ++j) {
          if (j == 0) mid = x;
          else if (j == 5) mid = xn;
          else calc(t + step * j / 5.0, mid);
          for (int c = 0; c < 7; ++c) vals[j][c] = mid[c];
        }
        double coeffs[7][6];
        for (int c = 0; c < 7; ++c)
          for (int k = 0; k < 6; ++k) {
            double a = 0;
            for (int j = 0; j < 6; ++j) a += Q.inv(k, j) * vals[j][c];
            coeffs[c][k] = a;
          }
        dense->append(t, step, coeffs);
      }
      emit_until(tn, [&](double tq, Vec& out) {
        if (tq >= tn) out = xn; else calc(tq, out);
      });
      x.swap(xn);
      dxdt.swap(dxdtn);
      t = tn;
      dt = h;  // try_step left the proposed next step in h
      if (progress) progress(t);
    }
  } else {
    if (dense) throw InputError(ErrorCode::invalid_value, cfg_.pointer + "/method", "dense output needs \"dopri5\"");
    using Stepper = ode::controlled_runge_kutta<ode::runge_kutta_fehlberg78<Vec>>;
    Stepper stepper(Stepper::error_checker_type(cfg_.abs_tol, cfg_.rel_tol));
    while (t < t_end) {
      const double target = next < samples.size() ? std::min(samples[next], t_end) : t_end;
      double h = cap(std::min(dt, target - t));
      const bool lands = h == target - t;
      double tn = t;
      if (stepper.try_step(sys, x, tn, h) != ode::success) {
        ++stats_.rejected_steps;
        dt = h;
        continue;
      }
      ++stats_.accepted_steps;
      if (lands) tn = target;
      t = tn;
      if (!lands) dt = h; else dt = std::max(dt, h);
      emit_until(t, [&](double, Vec& out) { out = x; });
      if (progress) progress(t);
    }
  }
  stats_.rhs_calls = calls_;
}

}  // namespace glint
