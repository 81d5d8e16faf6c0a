#pragma once
// The scenario's "attitude" section (docs/attitude.md) and the factory that turns it into an
// AttitudeSource. Strict: unknown keys are rejected, errors name the JSON pointer.
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/attitude/attitude_source.hpp"
#include "dynamics/attitude/rigid_body.hpp"
#include "dynamics/propagation/attitude_propagator.hpp"
#include "dynamics/torques/srp.hpp"

namespace glint {

/// Initial state from tumbling elements (thesis §2.3, §4.1).
struct TumblingElementsInput {
  std::string mode;                     ///< "LAM+", "LAM-", "SAM+", "SAM-"
  std::optional<double> id_kgm2, id_over_is, period_ratio;   ///< exactly one
  std::optional<double> omega_e_radps, p_e_s, p_psi_s, p_phi_s;  ///< exactly one
  std::optional<double> ra_deg, dec_deg;       ///< pole in GCRS, or
  std::optional<double> alpha_deg, beta_deg;   ///< pole in the sun-tracking frame O
  double phi0_deg = 0;        ///< precession angle about H from x̂_H = ẑ_N × Ĥ
  double polhode_phase = 0;   ///< fraction of P_ψ since ω crossed the b1 = 0 plane (τ = 0)
  std::string pointer;        ///< JSON pointer of the elements object, for errors
};

struct InitialAttitude {
  Eigen::Quaterniond q0_BN{1, 0, 0, 0};
  Eigen::Vector3d omega0_B_radps = Eigen::Vector3d::Zero();
  std::optional<TumblingElementsInput> elements;  ///< when given, q0/ω0 are derived from it
};

/// The attitude models (scenario "attitude.model"), parsed once into this enum.
enum class AttitudeModel { torque_free, perturbed, tabulated, pointing };
/// "torque_free", "perturbed", "tabulated", "pointing": the names in enumerator order.
const std::vector<std::string>& attitude_model_names();
std::string_view to_string(AttitudeModel model);

/// The gravity-gradient torque model; none when the section is absent.
enum class GravityGradientModel { none, point_mass, geopotential };
/// "point_mass", "geopotential": the names a scenario may give (none is the absence).
const std::vector<std::string>& gravity_gradient_model_names();
std::string_view to_string(GravityGradientModel model);  ///< "none" for none

struct TorquesConfig {
  GravityGradientModel gravity_gradient = GravityGradientModel::none;
  int geopotential_degree = 12;
  bool srp = false;
  double solar_constant_wpm2 = 1361.0;
  bool eddy_current = false;
  Eigen::Matrix3d magnetic_tensor = Eigen::Matrix3d::Zero();  ///< [kg⁻¹·m²·s³·A²] in B
  bool aerodynamic = false;
  double c_d = 2.2;
  bool aero_rotation_terms = true;
};

struct AttitudeConfig {
  AttitudeModel model = AttitudeModel::torque_free;
  InitialAttitude initial;
  TorquesConfig torques;
  DissipationConfig dissipation;
  IntegratorConfig integrator;
  std::string file;                                   ///< tabulated
  PointingSource::Law law = PointingSource::Law::inertial;  ///< pointing
  Eigen::Quaterniond q_inertial{1, 0, 0, 0};          ///< pointing inertial
  Eigen::Vector3d boresight_body = Eigen::Vector3d::UnitZ(), secondary_body = Eigen::Vector3d::UnitX();
  std::string pointer;  ///< JSON pointer of the attitude section (the caller's), for errors
};

AttitudeConfig parse_attitude_config(const nlohmann::json& attitude, const std::string& pointer);

/// A 3×3 matrix from a JSON array of three rows of three numbers.
Eigen::Matrix3d parse_matrix3(const nlohmann::json& value, const std::string& pointer);

/// q0, ω0 from tumbling elements; `env` is needed for α/β (the Sun at `start`).
InitialAttitude resolve_elements(const TumblingElementsInput& el, const RigidBody& body, const OrbitEnvironment* env,
                                 const Epoch& start);

/// Refuses (InputError "budget_exceeded" at cfg.pointer) a perturbed run whose stored dense
/// history would exceed kMaxDenseSteps (docs/limits.md); no-op for other models.
void check_dense_budget(const AttitudeConfig& cfg, double omega_radps, double span_s);
/// Builds the source. For "perturbed" the propagation runs here over [start, start + span_s].
/// Geopotential and IGRF files are read from `assets_dir`. `progress` gets the propagated time.
std::shared_ptr<AttitudeSource> make_attitude_source(const AttitudeConfig& cfg, const RigidBody& body,
                                                     std::shared_ptr<const OrbitEnvironment> env, const Epoch& start,
                                                     double span_s, const std::vector<SrpFacet>& facets,
                                                     const std::string& assets_dir = "",
                                                     const std::function<void(double)>& progress = {});

/// The torque models of a perturbed configuration (exposed for benchmarks and tests).
std::vector<std::shared_ptr<const TorqueModel>> make_torques(const AttitudeConfig& cfg, const RigidBody& body,
                                                            const Epoch& start, double span_s,
                                                            const std::vector<SrpFacet>& facets,
                                                            const std::string& assets_dir);

}  // namespace glint
