#include "dynamics/attitude/torque_free.hpp"

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_3.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <boost/math/policies/policy.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "dynamics/core/constants.hpp"
#include "dynamics/core/error.hpp"

namespace glint {

Eigen::Matrix3d h_frame_from_inertial(const Eigen::Vector3d& h_N) {
  const Eigen::Vector3d z = h_N.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z);
  if (x.norm() < 1e-12) x = Eigen::Vector3d::UnitX();  // H along the pole: any x̂ ⟂ ẑ will do
  x.normalize();
  Eigen::Matrix3d R_HN;
  R_HN.row(0) = x.transpose();
  R_HN.row(1) = z.cross(x).transpose();
  R_HN.row(2) = z.transpose();
  return R_HN;
}
namespace {

// Boost.Math promotes double to long double by default (x87, ~8x slower); double is accurate to a
// few ulp here, far inside the 1e-8 rad budget the tests check.
using Fast = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSeparatrixTol = 1e-9;  // relative |I_d - I_i| / I_i refused
constexpr double kUniformTol = 1e-8;     // |ω × Iω| / (|ω||Iω|) below which rotation is uniform

// Shape constants of one mode family (thesis 2.21 / 2.29, 2.19 / 2.28).
struct ModeConstants {
  double k2, n, rate_over_we, c_phi;
};

ModeConstants mode_constants(double il, double ii, double is, double id, bool lam) {
  ModeConstants c;
  if (lam) {
    c.k2 = (is - ii) * (id - il) / ((ii - il) * (is - id));
    c.n = il * (is - ii) / (is * (ii - il));
    c.rate_over_we = std::sqrt(id * (ii - il) * (is - id) / (il * ii * is));
    c.c_phi = (is - il) * std::sqrt(ii * id / (il * is * (ii - il) * (is - id)));
  } else {
    c.k2 = (ii - il) * (is - id) / ((is - ii) * (id - il));
    c.n = il * (is - id) / (is * (id - il));
    c.rate_over_we = std::sqrt(id * (is - ii) * (id - il) / (il * ii * is));
    c.c_phi = (is - il) * std::sqrt(ii * id / (il * is * (is - ii) * (id - il)));
  }
  return c;
}

// Π(π/2, n | k) in the 1 + n sn² convention.
double complete_pi(double k, double n) { return boost::math::ellint_3(k, -n, Fast()); }

// F(am | k) for any amplitude (periodic continuation; F is odd).
double ellint_f_any(double k, double kk, double am) {
  const double j = std::round(am / kPi);
  const double r = am - j * kPi;  // in [-π/2, π/2]
  const double f = boost::math::ellint_1(k, std::abs(r));
  return 2.0 * j * kk + (r < 0 ? -f : f);
}

bool valid_family(double il, double ii, double is, double id, bool lam) {
  return lam ? (ii > il && id < ii && id >= il) : (is > ii && id > ii && id <= is);
}

}  // namespace

std::string to_string(TumbleMode mode) {
  switch (mode) {
    case TumbleMode::lam_plus: return "LAM+";
    case TumbleMode::lam_minus: return "LAM-";
    case TumbleMode::sam_plus: return "SAM+";
    case TumbleMode::sam_minus: return "SAM-";
    case TumbleMode::uniform: return "uniform";
    case TumbleMode::separatrix: return "separatrix";
  }
  return "?";
}

TumblingPeriods tumbling_periods(double il, double ii, double is, double id, double we, bool lam) {
  TumblingPeriods p{kInf, kInf};
  if (!(we > 0) || !valid_family(il, ii, is, id, lam)) return p;
  const ModeConstants c = mode_constants(il, ii, is, id, lam);
  const double k = std::sqrt(std::min(1.0, std::max(0.0, c.k2)));
  if (k >= 1.0) return p;
  const double kk = boost::math::ellint_1(k);
  const double pik = complete_pi(k, c.n);
  const double rate = we * c.rate_over_we;
  p.p_psi_s = rate > 0 ? 4.0 * kk / rate : kInf;
  // Mean φ̇ = H/I_l − c_φ τ̇ Π(K)/K, equal to thesis 2.31.
  const double mean_phi_rate = id * we / il - c.c_phi * rate * pik / kk;
  p.p_phi_s = 2.0 * kPi / std::abs(mean_phi_rate);
  return p;
}

double period_ratio(double il, double ii, double is, double id, bool lam) {
  const TumblingPeriods p = tumbling_periods(il, ii, is, id, 1.0, lam);
  return p.p_psi_s / p.p_phi_s;
}

double id_from_period_ratio(double il, double ii, double is, double ratio, bool lam, const std::string& where) {
  auto fail = [&](const std::string& why) { throw InputError(ErrorCode::inconsistent_elements, where, why); };
  if (!(ratio > 0) || !std::isfinite(ratio)) fail("period ratio P_psi/P_phi must be a positive finite number");
  if (lam ? !(ii > il) : !(is > ii)) fail(std::string("this body has no ") + (lam ? "LAM" : "SAM") + " states");
  // I_d ranges over the family; the ratio grows without bound towards the separatrix.
  const double sep = ii;
  double lo = lam ? il : sep, hi = lam ? sep : is;
  const double span = hi - lo;
  double a = lam ? lo : hi;                        // principal-axis end
  double b = lam ? hi - 1e-12 * span : lo + 1e-12 * span;  // separatrix end
  const double ra = period_ratio(il, ii, is, a, lam), rb = period_ratio(il, ii, is, b, lam);
  if (!(ratio > std::min(ra, rb) && ratio < std::max(ra, rb))) {
    std::ostringstream os;
    os << "period ratio " << ratio << " is outside the range (" << std::min(ra, rb) << ", " << std::max(ra, rb)
       << ") of " << (lam ? "LAM" : "SAM") << " states of this body";
    fail(os.str());
  }
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    const double rm = period_ratio(il, ii, is, m, lam);
    if ((rm - ratio) * (ra - ratio) > 0) a = m; else b = m;
    if (std::abs(b - a) <= 1e-15 * is) break;
  }
  return 0.5 * (a + b);
}

TorqueFreeSolution::TorqueFreeSolution(const RigidBody& body, const Eigen::Quaterniond& q0_BN,
                                       const Eigen::Vector3d& omega0_B, const std::string& where)
    : q0_BN_(q0_BN.normalized()), omega0_B_(omega0_B) {
  if (!omega0_B.allFinite() || omega0_B.norm() == 0.0)
    throw InputError(ErrorCode::invalid_value, where, "torque-free motion needs a non-zero, finite angular velocity");
  const Eigen::Matrix3d& I = body.inertia();
  const Eigen::Vector3d hB = I * omega0_B;
  h_ = hB.norm();
  t_ = 0.5 * omega0_B.dot(hB);
  i_d_ = h_ * h_ / (2.0 * t_);
  omega_e_ = 2.0 * t_ / h_;
  const Eigen::Matrix3d R_BN0 = body_from_inertial(q0_BN_);
  h_N_ = R_BN0.transpose() * hB;
  i1_ = body.i_intermediate();
  i2_ = body.i_short();
  i3_ = body.i_long();
  const double il = i3_, ii = i1_, is = i2_;

  // Uniform rotation only about a stable axis: ω along the intermediate axis (distinct from
  // the others) is an unstable equilibrium that flips within minutes at any real offset, so it
  // goes on to the separatrix refusal below (issue #11, item 14).
  const bool intermediate_distinct = ii - il > kSeparatrixTol * ii && is - ii > kSeparatrixTol * ii;
  const bool about_intermediate = intermediate_distinct && std::abs(i_d_ - ii) <= kSeparatrixTol * ii;
  const bool uniform = !about_intermediate && hB.cross(omega0_B).norm() <= kUniformTol * h_ * omega0_B.norm();
  if (uniform) {
    mode_ = TumbleMode::uniform;
    const bool lam = i_d_ < ii;
    periods_ = std::abs(i_d_ - ii) <= kSeparatrixTol * ii ? TumblingPeriods{2 * kPi / omega0_B.norm(), kInf}
                                                          : tumbling_periods(il, ii, is, i_d_, omega_e_, lam);
    if (!std::isfinite(periods_.p_phi_s)) periods_.p_phi_s = 2 * kPi / omega0_B.norm();
    return;
  }
  if (std::abs(i_d_ - ii) <= kSeparatrixTol * ii) {
    std::ostringstream os;
    os << "state is within " << kSeparatrixTol << " (relative) of the separatrix (I_d = " << i_d_
       << " kg m^2, I_i = " << ii << " kg m^2); the analytic solution is refused there";
    throw InputError(ErrorCode::separatrix, where, os.str());
  }
  const bool lam = i_d_ < ii;
  const Eigen::Matrix3d R_PB = body.principal_from_body();
  const Eigen::Vector3d w = R_PB * omega0_B;  // thesis b1, b2, b3 components
  const ModeConstants c = mode_constants(il, ii, is, i_d_, lam);
  k_ = std::sqrt(std::min(1.0, std::max(0.0, c.k2)));
  n_ = c.n;
  rate_ = omega_e_ * c.rate_over_we;
  c_phi_ = c.c_phi;
  // k'² = 1 − k² without cancellation near the separatrix.
  kp2_ = lam ? (ii - i_d_) * (is - il) / ((ii - il) * (is - i_d_)) : (i_d_ - ii) * (is - il) / ((is - ii) * (i_d_ - il));
  kk_ = boost::math::ellint_1(k_);
  pi_k_ = complete_pi(k_, n_);
  double sn0, cn0;
  if (lam) {
    const double s = w[2] >= 0 ? 1.0 : -1.0;
    mode_ = s > 0 ? TumbleMode::lam_plus : TumbleMode::lam_minus;
    a1_ = s * omega_e_ * std::sqrt(i_d_ * (i_d_ - il) / (ii * (ii - il)));
    a2_ = omega_e_ * std::sqrt(i_d_ * (i_d_ - il) / (is * (is - il)));
    a3_ = s * omega_e_ * std::sqrt(i_d_ * (is - i_d_) / (il * (is - il)));
    sn0 = w[0] / a1_;
    cn0 = w[1] / a2_;
  } else {
    const double s = w[1] >= 0 ? 1.0 : -1.0;
    mode_ = s > 0 ? TumbleMode::sam_plus : TumbleMode::sam_minus;
    a1_ = omega_e_ * std::sqrt(i_d_ * (is - i_d_) / (ii * (is - ii)));
    a2_ = s * omega_e_ * std::sqrt(i_d_ * (i_d_ - il) / (is * (is - il)));
    a3_ = s * omega_e_ * std::sqrt(i_d_ * (is - i_d_) / (il * (is - il)));
    sn0 = w[0] / a1_;
    cn0 = w[2] / a3_;
  }
  tau0_ = ellint_f_any(k_, kk_, std::atan2(sn0, cn0));
  periods_ = tumbling_periods(il, ii, is, i_d_, omega_e_, lam);

  // H frame: ẑ = Ĥ, x̂ along ẑ_N × Ĥ. φ0 follows from R_PN0 = R3(ψ0) R1(θ0) R3(φ0) R_HN.
  const Eigen::Matrix3d R_HN = h_frame_from_inertial(h_N_);
  q_HN_ = quaternion_from_body_from_inertial(R_HN);
  q_BP_ = quaternion_from_body_from_inertial(R_PB.transpose());
  R_BP_ = R_PB.transpose();
  const double theta0 = std::atan2(std::hypot(ii * w[0], is * w[1]), il * w[2]);
  const double psi0 = std::atan2(ii * w[0], is * w[1]);
  const Eigen::Matrix3d R_PN0 = R_PB * R_BN0;
  const Eigen::Matrix3d R31 =
      body_from_inertial(Eigen::Quaterniond(Eigen::AngleAxisd(theta0, Eigen::Vector3d::UnitX())) *
                         Eigen::Quaterniond(Eigen::AngleAxisd(psi0, Eigen::Vector3d::UnitZ())));
  const Eigen::Matrix3d M = R31.transpose() * R_PN0 * R_HN.transpose();  // = R3(φ0)
  const double phi0 = std::atan2(M(0, 1), M(0, 0));
  // Fold φ0 into the reference value of Π̄ so at() needs no extra term.
  const long j0 = static_cast<long>(std::floor(tau0_ / (2.0 * kk_)));
  const double u0 = tau0_ - 2.0 * kk_ * j0;
  double cn_u, dn_u;
  const double sn_u = jacobi(u0, cn_u, dn_u);
  pibar0_ = pibar(tau0_, sn_u, cn_u, u0, j0) + phi0 / c_phi_;
  // Table over one period of sn, cn, dn and Π(am(u)) (in [0, 2Π(K)]) with exact derivatives.
  // 256 intervals per unit of K keep the cubic-Hermite error ≲ 1e-11 up to the separatrix limit.
  n_table_ = 256 * static_cast<int>(std::ceil(std::max(2.0, kk_)));
  table_.resize(8 * (n_table_ + 1));
  for (int i = 0; i <= n_table_; ++i) {
    const double u = 2.0 * kk_ * i / n_table_;
    double c, d;
    const double sn = jacobi(u, c, d);
    double* t = &table_[8 * i];
    t[0] = sn;
    t[1] = c;
    t[2] = d;
    t[3] = i == n_table_ ? 2.0 * pi_k_ : pibar(u, sn, c, u, 0);
    t[4] = c * d;
    t[5] = -sn * d;
    t[6] = -k_ * k_ * sn * c;
    t[7] = 1.0 / (1.0 + n_ * sn * sn);
  }
}

// Boost's dn loses accuracy near u = K when k → 1 (dn(K) = k' is tiny); dn² = k'² + k² cn² has
// no cancellation, so dn is rebuilt from cn.
double TorqueFreeSolution::jacobi(double u, double& cn, double& dn) const {
  double d;
  const double sn = boost::math::jacobi_elliptic(k_, u, &cn, &d, Fast());
  dn = std::sqrt(kp2_ + k_ * k_ * cn * cn);
  return sn;
}

// Π̄(τ) = ∫_0^τ du/(1 + n sn²u) via the continuous amplitude (equivalent to thesis 2.23-2.24):
// with τ = 2jK + u, u in [0, 2K), Π̄ = 2j Π(K) + Π(am(u)), Π(am) for am in (π/2, π] by symmetry.
double TorqueFreeSolution::pibar(double /*tau*/, double sn_u, double cn_u, double u, long j) const {
  double am = std::atan2(sn_u, cn_u);  // in [0, π] for u in [0, 2K) up to rounding
  if (am < 0 && u > kk_) am += 2.0 * kPi;
  double p;
  if (am <= 0.5 * kPi) {
    p = am >= 0 ? boost::math::ellint_3(k_, -n_, am, Fast()) : -boost::math::ellint_3(k_, -n_, -am, Fast());
  } else {
    p = 2.0 * pi_k_ - boost::math::ellint_3(k_, -n_, kPi - am, Fast());
  }
  return 2.0 * static_cast<double>(j) * pi_k_ + p;
}

AttitudeState TorqueFreeSolution::assemble(double t_s, long j, double sn_u, double cn_u, double dn, double pibar_tau) const {
  AttitudeState s;
  const double sgn = (j & 1) ? -1.0 : 1.0;
  const double sn = sgn * sn_u, cn = sgn * cn_u;
  Eigen::Vector3d w;  // thesis P components
  if (is_lam(mode_)) w << a1_ * sn, a2_ * cn, a3_ * dn;
  else w << a1_ * sn, a2_ * dn, a3_ * cn;
  const double hx = i1_ * w[0], hy = i2_ * w[1], hz = i3_ * w[2];
  // Half-angle sines and cosines of θ in [0, π] and ψ in (−π, π] straight from H_B (2.13-2.15),
  // without atan2 and sin/cos: cos θ = h_z/H, tan ψ = h_x/h_y.
  const double hxy2 = hx * hx + hy * hy;  // magnitudes ~H: no overflow, and sqrt is far cheaper than hypot
  const double hxy = std::sqrt(hxy2), hn = std::sqrt(hxy2 + hz * hz);
  const double ct = hz / hn, st = hxy / hn;
  double ch, sh;  // cos(θ/2), sin(θ/2)
  if (ct >= 0) { ch = std::sqrt(0.5 * (1 + ct)); sh = st / (2 * ch); }
  else { sh = std::sqrt(0.5 * (1 - ct)); ch = st / (2 * sh); }
  double cp = 1, sp = 0;  // cos(ψ/2), sin(ψ/2); ψ = 0 when b3 ∥ H
  if (hxy > 0) {
    const double cps = hy / hxy, sps = hx / hxy;
    if (cps >= 0) { cp = std::sqrt(0.5 * (1 + cps)); sp = sps / (2 * cp); }
    else { sp = std::copysign(std::sqrt(0.5 * (1 - cps)), sps); cp = sps / (2 * sp); }
  }
  const double phi = h_ / i3_ * t_s - c_phi_ * (pibar_tau - pibar0_);
  const Eigen::Quaterniond q3phi(std::cos(0.5 * phi), 0, 0, std::sin(0.5 * phi));
  const Eigen::Quaterniond q1th(ch, sh, 0, 0);
  const Eigen::Quaterniond q3psi(cp, 0, 0, sp);
  s.q_BN = q_HN_ * q3phi * q1th * q3psi * q_BP_;
  s.omega_B_radps = R_BP_ * w;
  return s;
}

AttitudeState TorqueFreeSolution::at_direct(double t_s) const {
  if (mode_ == TumbleMode::uniform) return at(t_s);
  const double tau = tau0_ + rate_ * t_s;
  const long j = static_cast<long>(std::floor(tau / (2.0 * kk_)));
  const double u = tau - 2.0 * kk_ * static_cast<double>(j);
  double cn_u, dn;
  const double sn_u = jacobi(u, cn_u, dn);
  return assemble(t_s, j, sn_u, cn_u, dn, pibar(tau, sn_u, cn_u, u, j));
}

AttitudeState TorqueFreeSolution::at(double t_s) const {
  if (mode_ == TumbleMode::uniform) {
    AttitudeState s;
    s.q_BN = rotate_by_body_rate(q0_BN_, omega0_B_, t_s);
    s.omega_B_radps = omega0_B_;
    return s;
  }
  const double tau = tau0_ + rate_ * t_s;
  const long j = static_cast<long>(std::floor(tau / (2.0 * kk_)));
  const double u = tau - 2.0 * kk_ * static_cast<double>(j);
  const double h = 2.0 * kk_ / n_table_;
  const int i = std::min(n_table_ - 1, std::max(0, static_cast<int>(u / h)));
  const double x = u / h - i;
  const double x2 = x * x, x3 = x2 * x;
  const double h00 = 2 * x3 - 3 * x2 + 1, h10 = (x3 - 2 * x2 + x) * h, h01 = 3 * x2 - 2 * x3, h11 = (x3 - x2) * h;
  const double* a = &table_[8 * i];
  const double* b = a + 8;
  double v[4];
  for (int c = 0; c < 4; ++c) v[c] = h00 * a[c] + h10 * a[4 + c] + h01 * b[c] + h11 * b[4 + c];
  return assemble(t_s, j, v[0], v[1], v[2], 2.0 * static_cast<double>(j) * pi_k_ + v[3]);
}

}  // namespace glint
