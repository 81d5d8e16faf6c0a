#include "dynamics/attitude/attitude_config.hpp"

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <cmath>
#include <cstdio>

#include "dynamics/core/constants.hpp"
#include "dynamics/attitude/tumbling_elements.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/environment/geopotential.hpp"
#include "dynamics/environment/igrf.hpp"
#include "dynamics/torques/aerodynamic.hpp"
#include "dynamics/torques/eddy_current.hpp"
#include "dynamics/torques/gravity_gradient.hpp"
#include "dynamics/util/json_reader.hpp"

namespace glint {
namespace {

constexpr double kDeg = kPi / 180.0;

Eigen::Vector3d vec3(JsonReader& r, const std::string& key) {
  const auto v = r.get_numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Quaterniond quat(JsonReader& r, const std::string& key) {
  const auto v = r.get_numbers(key, 4);
  Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  if (std::abs(q.norm() - 1.0) > 1e-6)
    r.fail(key, ErrorCode::invalid_value, "expected a unit quaternion [w, x, y, z] (|q| = 1 ± 1e-6), found |q| = " + std::to_string(q.norm()));
  return q.normalized();
}

void parse_initial(JsonReader& r, AttitudeConfig& c) {
  if (r.has("elements")) {
    if (r.has("q0") || r.has("omega0_radps"))
      r.fail("elements", ErrorCode::conflicting_fields, "give either \"elements\" or \"q0\" + \"omega0_radps\", not both");
    JsonReader e = r.object("elements");
    TumblingElementsInput el;
    el.pointer = e.pointer();
    el.mode = e.get_enum("mode", {"LAM+", "LAM-", "SAM+", "SAM-"});
    const std::string id_key = e.one_of({"id_kgm2", "id_over_is", "period_ratio"});
    const double v = e.get_number(id_key, Range::positive());
    (id_key == "id_kgm2" ? el.id_kgm2 : id_key == "id_over_is" ? el.id_over_is : el.period_ratio) = v;
    const std::string rate_key = e.one_of({"omega_e_radps", "p_e_s", "p_psi_s", "p_phi_s"});
    const double rv = e.get_number(rate_key, Range::positive());
    (rate_key == "omega_e_radps" ? el.omega_e_radps : rate_key == "p_e_s" ? el.p_e_s : rate_key == "p_psi_s" ? el.p_psi_s : el.p_phi_s) = rv;
    JsonReader pole = e.object("pole");
    if (pole.has("ra_deg") || pole.has("dec_deg")) {
      el.ra_deg = pole.get_number("ra_deg", Range::closed(-360, 360));
      el.dec_deg = pole.get_number("dec_deg", Range::closed(-90, 90));
    } else {
      el.alpha_deg = pole.get_number("alpha_deg", Range::closed(-360, 360));
      el.beta_deg = pole.get_number("beta_deg", Range::closed(0, 180));
    }
    pole.finish();
    el.phi0_deg = e.get_number_or("phi0_deg", 0.0, Range::closed(-360, 360));
    el.polhode_phase = e.get_number_or("polhode_phase", 0.0, Range{0.0, 1.0, false, true});
    e.finish();
    c.initial.elements = el;
    return;
  }
  c.initial.q0_BN = quat(r, "q0");
  c.initial.omega0_B_radps = vec3(r, "omega0_radps");
}

void parse_torques(JsonReader& t, TorquesConfig& c) {
  if (auto g = t.opt_object("gravity_gradient")) {
    // Enumerator = index + 1: none is not a name a scenario can give.
    const auto kind = g->get_enum_as<int>("model", gravity_gradient_model_names());
    c.gravity_gradient = static_cast<GravityGradientModel>(kind + 1);
    if (c.gravity_gradient == GravityGradientModel::geopotential) c.geopotential_degree = static_cast<int>(g->get_int("degree", 0, 12));
    g->finish();
  }
  if (auto s = t.opt_object("srp")) {
    c.srp = true;
    c.solar_constant_wpm2 = s->get_number_or("solar_constant_wpm2", 1361.0, Range::positive());
    s->finish();
  }
  if (auto e = t.opt_object("eddy_current")) {
    c.eddy_current = true;
    // Optional: the object's model may carry its magnetic tensor (Envisat: paper eq. 28).
    if (e->has("magnetic_tensor")) c.magnetic_tensor = parse_matrix3(e->raw("magnetic_tensor"), e->at("magnetic_tensor"));
    e->finish();
  }
  if (auto a = t.opt_object("aerodynamic")) {
    c.aerodynamic = true;
    c.c_d = a->get_number_or("c_d", 2.2, Range::positive());
    c.aero_rotation_terms = a->get_bool_or("rotation_terms", true);
    a->finish();
  }
  t.finish();
}

void parse_dissipation(JsonReader& d, DissipationConfig& c) {
  if (auto s = d.opt_object("slug")) {
    SlugDamper slug;
    slug.pointer = s->pointer();
    slug.inertia_kgm2 = s->get_number("inertia_kgm2", Range::positive());
    slug.damping_kgm2ps = s->get_number("damping_kgm2ps", Range::non_negative());
    if (s->has("sigma0_radps")) slug.sigma0_B_radps = vec3(*s, "sigma0_radps");
    s->finish();
    c.slug = slug;
  }
  if (auto k = d.opt_object("kane_damper")) {
    KaneDamper kd;
    kd.pointer = k->pointer();
    kd.inertia_kgm2 = k->get_number("inertia_kgm2", Range::positive());
    kd.damping_kgm2ps = k->get_number("damping_kgm2ps", Range::non_negative());
    if (k->has("omega0_radps")) kd.omega0_B_radps = vec3(*k, "omega0_radps");
    k->finish();
    c.kane = kd;
  }
  d.finish();
}

void parse_integrator(JsonReader& i, IntegratorConfig& c) {
  c.pointer = i.pointer();
  c.method = i.opt_enum_as<IntegratorMethod>("method", integrator_method_names()).value_or(IntegratorMethod::dopri5);
  c.abs_tol = i.get_number_or("abs_tol", c.abs_tol, Range{1e-16, 1.0, false, false});
  c.rel_tol = i.get_number_or("rel_tol", c.rel_tol, Range{1e-16, 1.0, false, false});
  c.initial_step_s = i.get_number_or("initial_step_s", c.initial_step_s, Range::positive());
  c.max_step_s = i.get_number_or("max_step_s", 0.0, Range::non_negative());
  i.finish();
}

}  // namespace

const std::vector<std::string>& attitude_model_names() {
  static const std::vector<std::string> names{"torque_free", "perturbed", "tabulated", "pointing"};
  return names;
}

std::string_view to_string(AttitudeModel model) { return attitude_model_names()[static_cast<std::size_t>(model)]; }

const std::vector<std::string>& gravity_gradient_model_names() {
  static const std::vector<std::string> names{"point_mass", "geopotential"};
  return names;
}

std::string_view to_string(GravityGradientModel model) {
  return model == GravityGradientModel::none ? "none" : gravity_gradient_model_names()[static_cast<std::size_t>(model) - 1];
}

Eigen::Matrix3d parse_matrix3(const nlohmann::json& v, const std::string& pointer) {
  Eigen::Matrix3d m;
  if (!v.is_array() || v.size() != 3)
    throw InputError(ErrorCode::wrong_type, pointer, "expected a 3x3 matrix [[..],[..],[..]], found " + json_excerpt(v));
  for (int i = 0; i < 3; ++i) {
    const std::string row = pointer + "/" + std::to_string(i);
    if (!v[i].is_array() || v[i].size() != 3) throw InputError(ErrorCode::wrong_type, row, "expected a row of 3 numbers, found " + json_excerpt(v[i]));
    for (int j = 0; j < 3; ++j) m(i, j) = checked_number(v[i][j], row + "/" + std::to_string(j), Range{});
  }
  return m;
}

AttitudeConfig parse_attitude_config(const nlohmann::json& attitude, const std::string& pointer) {
  require_object(attitude, pointer);
  JsonReader r(attitude, pointer);
  AttitudeConfig c;
  c.pointer = pointer;
  c.model = r.get_enum_as<AttitudeModel>("model", attitude_model_names());
  // Where the integrator's errors point when the scenario gives no "integrator" object.
  c.integrator.pointer = r.at("integrator");
  if (c.model == AttitudeModel::torque_free || c.model == AttitudeModel::perturbed) {
    parse_initial(r, c);
    if (c.model == AttitudeModel::perturbed) {
      if (auto t = r.opt_object("torques")) parse_torques(*t, c.torques);
      if (auto d = r.opt_object("dissipation")) parse_dissipation(*d, c.dissipation);
      if (auto i = r.opt_object("integrator")) parse_integrator(*i, c.integrator);
    }
  } else if (c.model == AttitudeModel::tabulated) {
    c.file = r.get_string("file");
  } else {
    c.law = r.get_enum_as<PointingSource::Law>("law", pointing_law_names());
    if (c.law == PointingSource::Law::inertial) {
      c.q_inertial = quat(r, "q_bn");
    } else {
      if (r.has("boresight_body")) c.boresight_body = vec3(r, "boresight_body");
      if (r.has("secondary_body")) c.secondary_body = vec3(r, "secondary_body");
      if (c.boresight_body.norm() == 0 || c.boresight_body.normalized().cross(c.secondary_body.normalized()).norm() < 1e-6)
        r.fail("secondary_body", ErrorCode::invalid_value, "boresight_body and secondary_body must be non-zero and not parallel");
    }
  }
  r.finish();
  return c;
}

InitialAttitude resolve_elements(const TumblingElementsInput& el, const RigidBody& body, const OrbitEnvironment* env,
                                 const Epoch& start) {
  const std::string& at = el.pointer;
  const double il = body.i_long(), ii = body.i_intermediate(), is = body.i_short();
  const bool lam = el.mode[0] == 'L';
  const double s = el.mode[3] == '+' ? 1.0 : -1.0;
  double id;
  if (el.period_ratio) id = id_from_period_ratio(il, ii, is, *el.period_ratio, lam, at + "/period_ratio");
  else id = el.id_kgm2 ? *el.id_kgm2 : *el.id_over_is * is;
  const bool ok = lam ? (id >= il && id < ii * (1 - 1e-9)) : (id > ii * (1 + 1e-9) && id <= is);
  if (!ok) {
    std::ostringstream os;
    os << "I_d = " << id << " kg m^2 is not in the " << (lam ? "LAM range [I_l, I_i) = [" : "SAM range (I_i, I_s] = (") << (lam ? il : ii)
       << ", " << (lam ? ii : is) << (lam ? ")" : "]") << " of this body (mode " << el.mode << ")";
    throw InputError(ErrorCode::inconsistent_elements, at, os.str());
  }
  double we;
  if (el.omega_e_radps) we = *el.omega_e_radps;
  else if (el.p_e_s) we = 2 * kPi / *el.p_e_s;
  else {
    const TumblingPeriods unit = tumbling_periods(il, ii, is, id, 1.0, lam);
    we = el.p_psi_s ? unit.p_psi_s / *el.p_psi_s : unit.p_phi_s / *el.p_phi_s;
  }
  // Pole direction in GCRS.
  Eigen::Vector3d h_N;
  if (el.ra_deg) {
    const double ra = *el.ra_deg * kDeg, dec = *el.dec_deg * kDeg;
    h_N = {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
  } else {
    if (!env) throw InputError(ErrorCode::invalid_value, at + "/pole", "alpha/beta poles need an orbit (the Sun direction)");
    const EnvironmentSample e = env->at(start);
    const double a = *el.alpha_deg * kDeg, b = *el.beta_deg * kDeg;
    const Eigen::Vector3d h_O(std::cos(a) * std::sin(b), std::sin(a) * std::sin(b), std::cos(b));
    h_N = sun_tracking_from_gcrs(start, e.r_sun_gcrs_m - e.r_sat_gcrs_m).transpose() * h_O;
  }
  // ω in the thesis frame at τ0 = 4K · phase (2.16-2.18 / 2.25-2.27 with the mode's sign).
  const double k2 = lam ? (is - ii) * (id - il) / ((ii - il) * (is - id)) : (ii - il) * (is - id) / ((is - ii) * (id - il));
  const double k = std::sqrt(std::max(0.0, std::min(1.0, k2)));
  const double tau0 = 4.0 * boost::math::ellint_1(k) * el.polhode_phase;
  double cn, dn;
  const double sn = boost::math::jacobi_elliptic(k, tau0, &cn, &dn);
  Eigen::Vector3d wp;
  if (lam)
    wp << s * we * std::sqrt(id * (id - il) / (ii * (ii - il))) * sn, we * std::sqrt(id * (id - il) / (is * (is - il))) * cn,
        s * we * std::sqrt(id * (is - id) / (il * (is - il))) * dn;
  else
    wp << we * std::sqrt(id * (is - id) / (ii * (is - ii))) * sn, s * we * std::sqrt(id * (id - il) / (is * (is - il))) * dn,
        s * we * std::sqrt(id * (is - id) / (il * (is - il))) * cn;
  const double theta = std::atan2(std::hypot(ii * wp[0], is * wp[1]), il * wp[2]);
  const double psi = std::atan2(ii * wp[0], is * wp[1]);
  const Eigen::Matrix3d R_HN = h_frame_from_inertial(h_N);
  auto R3 = [](double a) { Eigen::Matrix3d m; m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1; return m; };
  auto R1 = [](double a) { Eigen::Matrix3d m; m << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a); return m; };
  const Eigen::Matrix3d R_PN = R3(psi) * R1(theta) * R3(el.phi0_deg * kDeg) * R_HN;
  const Eigen::Matrix3d R_BP = body.principal_from_body().transpose();
  InitialAttitude out;
  out.q0_BN = quaternion_from_body_from_inertial(R_BP * R_PN);
  out.omega0_B_radps = R_BP * wp;
  return out;
}

std::vector<std::shared_ptr<const TorqueModel>> make_torques(const AttitudeConfig& cfg, const RigidBody& body, const Epoch& start,
                                                            double span_s, const std::vector<SrpFacet>& facets,
                                                            const std::string& assets_dir) {
  std::vector<std::shared_ptr<const TorqueModel>> t;
  const TorquesConfig& c = cfg.torques;
  const std::string at = cfg.pointer + "/torques";
  if (c.gravity_gradient == GravityGradientModel::point_mass) t.push_back(std::make_shared<PointMassGravityGradient>(body));
  if (c.gravity_gradient == GravityGradientModel::geopotential) {
    auto field = std::make_shared<const Geopotential>(
        c.geopotential_degree == 0 ? Geopotential::central()
                                   : Geopotential::load(assets_dir + "/geopotential/egm96_deg12.txt", c.geopotential_degree));
    t.push_back(std::make_shared<GeopotentialGravityGradient>(body, field));
  }
  if (c.srp) {
    if (facets.empty()) throw InputError(ErrorCode::invalid_value, at + "/srp", "SRP torque needs the object's facets (a shape model)");
    t.push_back(std::make_shared<SrpTorque>(facets, nullptr, c.solar_constant_wpm2));
  }
  if (c.eddy_current) {
    const Igrf igrf = Igrf::load(assets_dir + "/igrf/IGRF14.shc");
    if (c.magnetic_tensor.isZero())
      throw InputError(ErrorCode::missing_field, at + "/eddy_current/magnetic_tensor",
                       "the eddy-current torque needs a magnetic tensor [kg^-1 m^2 s^3 A^2]: give one here or use a model that has one");
    t.push_back(std::make_shared<EddyCurrentTorque>(c.magnetic_tensor, igrf, start, span_s));
  }
  if (c.aerodynamic) {
    if (facets.empty()) throw InputError(ErrorCode::invalid_value, at + "/aerodynamic", "aerodynamic torque needs the object's facets (a shape model)");
    std::vector<AeroFacet> af;
    for (const SrpFacet& f : facets) {
      // Facets without vertices: the second area moment of a point facet, A c cᵀ.
      af.push_back({f.normal_body, f.centroid_body_m, f.area_m2, f.area_m2 * f.centroid_body_m * f.centroid_body_m.transpose()});
    }
    t.push_back(std::make_shared<AerodynamicTorque>(af, c.c_d, c.aero_rotation_terms));
  }
  return t;
}

void check_dense_budget(const AttitudeConfig& cfg, double omega_radps, double span_s) {
  if (cfg.model != AttitudeModel::perturbed) return;
  const double steps = estimate_dense_steps(cfg.integrator, omega_radps, span_s);
  if (steps <= static_cast<double>(kMaxDenseSteps)) return;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "a perturbed run over %.6g s at |omega| = %.6g rad/s needs about %.3g integrator steps of stored history "
                "(~%.3g GB), over the dense-history budget of %zu steps (docs/limits.md); shorten the time span, loosen "
                "the integrator tolerances, or use `glint attitude`, which streams",
                span_s, omega_radps, steps, steps * 352e-9, kMaxDenseSteps);
  throw InputError(ErrorCode::budget_exceeded, cfg.pointer.empty() ? "attitude" : cfg.pointer, buf);
}

std::shared_ptr<AttitudeSource> make_attitude_source(const AttitudeConfig& cfg, const RigidBody& body,
                                                     std::shared_ptr<const OrbitEnvironment> env, const Epoch& start,
                                                     double span_s, const std::vector<SrpFacet>& facets,
                                                     const std::string& assets_dir, const std::function<void(double)>& progress) {
  if (cfg.model == AttitudeModel::tabulated) return TabulatedSource::load_csv(cfg.file);
  if (cfg.model == AttitudeModel::pointing)
    return std::make_shared<PointingSource>(cfg.law, env, cfg.q_inertial, cfg.boresight_body, cfg.secondary_body, cfg.pointer);
  InitialAttitude init = cfg.initial;
  if (init.elements) init = resolve_elements(*init.elements, body, env.get(), start);
  const std::string where = cfg.pointer + (cfg.initial.elements ? "/elements" : "/omega0_radps");
  if (cfg.model == AttitudeModel::torque_free)
    return std::make_shared<TorqueFreeSource>(TorqueFreeSolution(body, init.q0_BN, init.omega0_B_radps, where), start);
  check_dense_budget(cfg, init.omega0_B_radps.norm(), span_s);
  AttitudePropagator prop(body, make_torques(cfg, body, start, span_s, facets, assets_dir), cfg.dissipation, cfg.integrator, env, start);
  PropagatorState x0;
  x0.q_BN = init.q0_BN;
  x0.omega_B = init.omega0_B_radps;
  return std::make_shared<PerturbedSource>(prop, body, x0, start, span_s, progress);
}

}  // namespace glint
