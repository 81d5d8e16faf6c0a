#include "dynamics/attitude/attitude_source.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"

namespace glint {

PerturbedSource::PerturbedSource(AttitudePropagator& propagator, const RigidBody& body, const PropagatorState& x0,
                                 const Epoch& start, double span_s, const std::function<void(double)>& progress)
    : start_(start), x0_(x0) {
  propagator.run(x0, span_s, {}, {}, &dense_, progress);
  stats_ = propagator.stats();
  try {
    if (x0.omega_B.norm() > 0.0) backward_.emplace(body, x0.q_BN, x0.omega_B);
  } catch (const InputError&) {
    // Separatrix state: no analytic solution; at() then turns q0 at the constant rate ω0.
  }
}

AttitudeState PerturbedSource::at(const Epoch& t) const {
  const double dt = t - start_;
  if (dt >= 0.0 || dt < -kBackwardMargin_s) return dense_.at(dt);  // dense_ reports spans it lacks
  if (backward_) return backward_->at(dt);
  AttitudeState s;
  s.q_BN = rotate_by_body_rate(x0_.q_BN, x0_.omega_B, dt);
  s.omega_B_radps = x0_.omega_B;
  return s;
}

TabulatedSource::TabulatedSource(std::vector<Epoch> epochs, std::vector<Eigen::Quaterniond> q, std::vector<Eigen::Vector3d> w)
    : t_(std::move(epochs)), q_(std::move(q)), w_(std::move(w)) {
  for (size_t i = 1; i < q_.size(); ++i)
    if (q_[i].coeffs().dot(q_[i - 1].coeffs()) < 0) q_[i].coeffs() *= -1;  // shortest-arc SLERP
}

std::shared_ptr<TabulatedSource> TabulatedSource::load_csv(const std::string& path) {
  check_input_file(path, path, "attitude table");
  std::ifstream in(path);
  if (!in) throw InputError(ErrorCode::file_not_found, path, "cannot open attitude table");
  std::string line;
  if (!std::getline(in, line)) throw InputError(ErrorCode::invalid_file, path, "empty attitude table");
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string f;
    while (std::getline(ss, f, ',')) {
      f.erase(0, f.find_first_not_of(" \t\r"));
      f.erase(f.find_last_not_of(" \t\r") + 1);
      out.push_back(f);
    }
    return out;
  };
  const auto head = split(line);
  const std::vector<std::string> base = {"epoch_utc", "q_w", "q_x", "q_y", "q_z"};
  const std::vector<std::string> rates = {"omega_x_radps", "omega_y_radps", "omega_z_radps"};
  bool with_w = head.size() == 8 && std::equal(rates.begin(), rates.end(), head.begin() + 5);
  if (head.size() < 5 || !std::equal(base.begin(), base.end(), head.begin()) || !(head.size() == 5 || with_w))
    throw InputError(ErrorCode::invalid_file, path + ":1",
                     "header must be epoch_utc,q_w,q_x,q_y,q_z[,omega_x_radps,omega_y_radps,omega_z_radps]");
  std::vector<Epoch> t;
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Vector3d> w;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto f = split(line);
    const std::string where = path + ":" + std::to_string(lineno);
    if (f.size() != head.size()) throw InputError(ErrorCode::invalid_file, where, "expected " + std::to_string(head.size()) + " fields");
    t.push_back(parse_iso8601_utc(f[0], where));
    double v[7];
    for (size_t k = 1; k < f.size(); ++k) {
      char* end = nullptr;
      v[k - 1] = std::strtod(f[k].c_str(), &end);
      if (end == f[k].c_str() || *end != '\0' || !std::isfinite(v[k - 1]))
        throw InputError(ErrorCode::invalid_file, where, "field '" + head[k] + "' is not a number: '" + f[k] + "'");
    }
    Eigen::Quaterniond qq(v[0], v[1], v[2], v[3]);
    if (std::abs(qq.norm() - 1.0) > 1e-6) throw InputError(ErrorCode::invalid_file, where, "quaternion is not unit (|q| must be 1 ± 1e-6)");
    q.push_back(qq.normalized());
    if (with_w) w.emplace_back(v[4], v[5], v[6]);
    if (t.size() > 1 && !(t[t.size() - 2] < t.back())) throw InputError(ErrorCode::invalid_file, where, "epochs must increase strictly");
  }
  if (t.size() < 2) throw InputError(ErrorCode::invalid_file, path, "attitude table needs at least two rows");
  return std::make_shared<TabulatedSource>(std::move(t), std::move(q), std::move(w));
}

AttitudeState TabulatedSource::at(const Epoch& t) const {
  if (t < t_.front() || t_.back() < t) throw ComputeError(ErrorCode::outside_span, "epoch outside the attitude table");
  size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  i = std::min(i == 0 ? 0 : i - 1, t_.size() - 2);
  const double dt = t_[i + 1] - t_[i];
  const double f = (t - t_[i]) / dt;
  AttitudeState s;
  s.q_BN = q_[i].slerp(f, q_[i + 1]).normalized();
  if (!w_.empty()) {
    s.omega_B_radps = (1 - f) * w_[i] + f * w_[i + 1];
  } else {
    // q_{i+1} = q_i ⊗ exp(½ ω_B Δt): ω_B is the rotation vector of q_i⁻¹ q_{i+1} over Δt.
    const Eigen::AngleAxisd aa(q_[i].conjugate() * q_[i + 1]);
    s.omega_B_radps = aa.axis() * aa.angle() / dt;
  }
  return s;
}

const std::vector<std::string>& pointing_law_names() {
  static const std::vector<std::string> names{"inertial", "nadir", "sun"};
  return names;
}

std::string_view to_string(PointingSource::Law law) { return pointing_law_names()[static_cast<std::size_t>(law)]; }

Eigen::Matrix3d align_axes(const Eigen::Vector3d& p_B, const Eigen::Vector3d& s_B, const Eigen::Vector3d& target_N,
                           const Eigen::Vector3d& constraint_N) {
  auto triad = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    Eigen::Matrix3d m;
    m.col(0) = a.normalized();
    m.col(1) = a.cross(b).normalized();
    m.col(2) = m.col(0).cross(m.col(1));
    return m;
  };
  return triad(p_B, s_B) * triad(target_N, constraint_N).transpose();
}

PointingSource::PointingSource(Law law, std::shared_ptr<const OrbitEnvironment> env, const Eigen::Quaterniond& q_inertial,
                               const Eigen::Vector3d& boresight_B, const Eigen::Vector3d& secondary_B,
                               const std::string& where)
    : law_(law), env_(std::move(env)), q_inertial_(q_inertial.normalized()) {
  if (law_ != Law::inertial) {
    if (!env_) throw InputError(ErrorCode::invalid_value, where + "/law", "nadir and sun pointing need an orbit");
    if (boresight_B.norm() == 0 || boresight_B.normalized().cross(secondary_B.normalized()).norm() < 1e-6)
      throw InputError(ErrorCode::invalid_value, where + "/secondary_body", "boresight and secondary body axes must be non-zero and not parallel");
  }
  body_triad_.col(0) = boresight_B;
  body_triad_.col(1) = secondary_B;
}

Eigen::Quaterniond PointingSource::attitude(const Epoch& t) const {
  if (law_ == Law::inertial) return q_inertial_;
  const EnvironmentSample e = env_->at(t);
  const Eigen::Vector3d target = law_ == Law::nadir ? Eigen::Vector3d(-e.r_sat_gcrs_m) : Eigen::Vector3d(e.r_sun_gcrs_m - e.r_sat_gcrs_m);
  const Eigen::Vector3d constraint = law_ == Law::nadir ? e.v_sat_gcrs_mps : e.r_sat_gcrs_m.cross(e.v_sat_gcrs_mps);
  return quaternion_from_body_from_inertial(align_axes(body_triad_.col(0), body_triad_.col(1), target, constraint));
}

AttitudeState PointingSource::at(const Epoch& t) const {
  AttitudeState s;
  s.q_BN = attitude(t);
  if (law_ == Law::inertial) return s;
  const double h = 0.5;
  Eigen::Quaterniond qm = attitude(t - h), qp = attitude(t + h);
  if (qm.coeffs().dot(qp.coeffs()) < 0) qp.coeffs() *= -1;
  const Eigen::AngleAxisd aa(qm.conjugate() * qp);
  s.omega_B_radps = aa.axis() * aa.angle() / (2 * h);
  return s;
}

}  // namespace glint
