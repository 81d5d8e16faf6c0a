#include "server/pipeline/simulation.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "dynamics/core/constants.hpp"
#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/attitude/attitude_source.hpp"
#include "dynamics/attitude/quaternion.hpp"
#include "dynamics/attitude/rigid_body.hpp"
#include "dynamics/attitude/tumbling_elements.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/geometry/geometry.hpp"
#include "dynamics/orbit/orbit_propagator.hpp"
#include "dynamics/orbit/tle.hpp"
#include "dynamics/site/site.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/model/facets.hpp"
#include "renderer/model/load_model.hpp"
#include "renderer/model/mass_properties.hpp"
#include "renderer/photometry/magnitude.hpp"
#include "server/output/visibility.hpp"
#include "server/pipeline/attitude_setup.hpp"
#include "server/pipeline/scenario_objects.hpp"
#include "server/scenario/scenario_check.hpp"

namespace glint::server {
namespace {

constexpr double kRad2Deg = 180.0 / kPi;
// Render-sample index space per epoch: exposure sub-sample k of epoch i renders as i·K + k.
constexpr std::uint64_t kSubsampleStride = 1024;

struct StageTimer {
  std::atomic<std::uint64_t>& sink;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~StageTimer() {
    sink += static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
  }
};

std::array<double, 3> to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

struct Simulation::View {
  EpochGeometry geometry;
  AttitudeState attitude;
  Eigen::Matrix3d body_from_gcrs;
  Eigen::Vector3d sun_dir_body, obs_dir_body;
  render::JointAngles angles;
  render::Pose pose;
};

render::ViewGeometry Simulation::view_geometry(const View& v) const {
  render::ViewGeometry vg{v.sun_dir_body, v.obs_dir_body, std::nullopt};
  if (scenario_.render.earthshine) {
    const Eigen::Vector3d to_earth_gcrs = -v.geometry.r_sat_emit_gcrs_m;
    vg.earth = render::EarthshineGeometry{(v.body_from_gcrs * to_earth_gcrs).normalized(), to_earth_gcrs.norm()};
  }
  return vg;
}

Simulation::Simulation(const Scenario& scenario, const SimulationOptions& options)
    : scenario_(scenario), options_(options) {
  const auto t0 = std::chrono::steady_clock::now();
  ScenarioReferences refs = check_scenario_references(scenario_, options_.assets_dir);
  assets_ = build_object_assets(scenario_, std::move(refs.object), options_.threads);
  build_curve(std::move(refs.curve));
  setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Simulation::Simulation(const Scenario& scenario, std::shared_ptr<const ObjectAssets> assets, const SimulationOptions& options)
    : scenario_(scenario), options_(options), assets_(std::move(assets)) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!assets_) throw InternalError("Simulation: no object assets");
  if (!assets_->fits(scenario_))
    throw InternalError("Simulation: the object assets were built from other /object or /render sections");
  build_curve(check_curve_references(scenario_, options_.assets_dir));
  setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Simulation::build_curve(CurveReferences curve) {
  const render::Model& model = assets_->model;
  geometry_ = std::make_shared<GeometryCalculator>(curve.orbit, curve.site);

  // Attitude over the whole span. The initial state is at start_utc; analytic sources evaluate
  // anywhere, numerical ones integrate [start, start + span] (the emission time of the first
  // epoch is τ earlier: PerturbedSource accepts that small margin, see docs/decisions.md).
  // A decaying orbit: the attitude runs up to the last epoch the orbit reaches.
  computable_epochs_ = curve.decay_index.value_or(epoch_count());
  if (computable_epochs_ == 0) throw InternalError("Simulation: the reference checks let through an orbit that decays before the first epoch");
  AttitudeSetup setup = make_attitude_setup(scenario_, model, assets_->base_angles, curve.orbit);
  const double span_s = scenario_.time.offsets_s[computable_epochs_ - 1] + 0.5 * scenario_.time.exposure_s + 1.0;
  body_ = std::make_unique<RigidBody>(setup.body);
  attitude_ = make_attitude_source(setup.config, *body_, setup.environment, scenario_.time.start, span_s, setup.facets,
                                   options_.assets_dir);

  exposure_samples_ = choose_exposure_samples(scenario_.time, attitude_->at(scenario_.time.start).omega_B_radps.norm());

  layout_.bands = scenario_.render.bands;
  layout_.extra_columns = {"light_time_s", "sun_el_deg", "omega_e_radps", "id_kgm2", "alpha_deg", "beta_deg", "p_phi_s", "p_psi_s"};
  for (const auto& j : model.joints) layout_.extra_columns.push_back("joint_" + j.name + "_deg");
}

Simulation::~Simulation() = default;

LightCurveRow Simulation::decayed_row(std::size_t index, const Epoch& t_obs, double t_s) const {
  const double none = std::numeric_limits<double>::quiet_NaN();  // written as empty cells
  LightCurveRow row;
  row.index = index;
  row.epoch = t_obs;
  row.t_s = t_s;
  row.flags = kFlagDecayed;
  row.phase_angle_deg = row.range_m = row.az_deg = row.el_deg = row.sunlit_fraction = none;
  row.sun_dir_body = row.obs_dir_body = {none, none, none};
  row.q_BN = {none, none, none, none};
  row.omega_body_rad_s = {none, none, none};
  row.extra.assign(layout_.extra_columns.size(), none);
  row.bands.resize(assets_->bands.size());
  return row;
}

render::JointAngles Simulation::joint_angles_at(double t_s, const Eigen::Vector3d& sun_dir_body) const {
  return render::articulate(assets_->model, assets_->base_angles, t_s, sun_dir_body);
}

Simulation::View Simulation::view_at(const Epoch& t_obs, double t_s) const {
  View v;
  {
    StageTimer timer{ns_geometry_};
    v.geometry = geometry_->at(t_obs);
  }
  {
    StageTimer timer{ns_attitude_};
    v.attitude = attitude_->at(v.geometry.t_emit);
    v.body_from_gcrs = body_from_inertial(v.attitude.q_BN);
    v.sun_dir_body = (v.body_from_gcrs * v.geometry.sat_to_sun_gcrs).normalized();
    v.obs_dir_body = (v.body_from_gcrs * v.geometry.sat_to_obs_gcrs).normalized();
    // Joint tables are on the light curve's t_s axis (docs/scenario.md): looked up at t_s.
    v.angles = joint_angles_at(t_s, v.sun_dir_body);
    v.pose = render::pose_model(assets_->model, v.angles);
  }
  return v;
}

LightCurveRow Simulation::compute_row(std::size_t index) const {
  const double t_s = scenario_.time.offsets_s.at(index);
  const Epoch t_obs = scenario_.time.start + t_s;
  if (index >= computable_epochs_) return decayed_row(index, t_obs, t_s);
  View centre = view_at(t_obs, t_s);
  const EpochGeometry& g = centre.geometry;

  LightCurveRow row;
  row.index = index;
  row.epoch = t_obs;
  row.t_s = t_s;
  row.phase_angle_deg = g.phase_angle_rad * kRad2Deg;
  row.range_m = g.range_m;
  row.az_deg = g.az_rad * kRad2Deg;
  row.el_deg = g.el_rad * kRad2Deg;
  if (std::isfinite(g.airmass)) row.airmass = g.airmass;
  row.sunlit_fraction = g.sunlit_fraction;
  row.sun_dir_body = to_array(centre.sun_dir_body);
  row.obs_dir_body = to_array(centre.obs_dir_body);
  Eigen::Vector4d q = to_wxyz(centre.attitude.q_BN);
  row.q_BN = {q[0], q[1], q[2], q[3]};
  row.omega_body_rad_s = to_array(centre.attitude.omega_B_radps);

  const ObservingSpec& obs = scenario_.observing;
  row.flags = visibility_flags(g.sunlit_fraction, row.el_deg, g.sun_el_rad * kRad2Deg,
                               VisibilityLimits{obs.min_elevation_deg, obs.max_sun_elevation_deg});

  // Tumbling elements and joint angles (extra columns, in layout order).
  TumblingElements te = tumbling_elements(*body_, centre.attitude, g.t_emit, g.sat_to_sun_gcrs);
  row.extra = {g.light_time_s, g.sun_el_rad * kRad2Deg, te.omega_e_radps, te.i_d_kgm2, te.alpha_rad * kRad2Deg,
               te.beta_rad * kRad2Deg, te.p_phi_s, te.p_psi_s};
  for (double a : centre.angles) row.extra.push_back(a * kRad2Deg);

  const std::vector<render::Band>& bands = assets_->bands;
  row.bands.resize(bands.size());
  if (row.flags & kUnobservableFlags) return row;  // kept and flagged; nothing to render

  // Irradiance averaged over the exposure: sub-sample k at the centre of the k-th slice.
  const int n_sub = exposure_samples_;
  std::vector<double> sum(bands.size(), 0.0), var(bands.size(), 0.0), sum_unshadowed(bands.size(), 0.0);
  std::uint64_t samples = 0;
  for (int k = 0; k < n_sub; ++k) {
    View sub_view;
    const View* v = &centre;
    if (n_sub > 1) {
      double dt = ((k + 0.5) / n_sub - 0.5) * scenario_.time.exposure_s;
      sub_view = view_at(t_obs + dt, t_s + dt);
      v = &sub_view;
    }
    render::RenderResult r;
    {
      StageTimer timer{ns_render_};
      r = assets_->engine->render(v->pose, view_geometry(*v), render::SampleKey{options_.curve_index, index * kSubsampleStride + k},
                                  nullptr);
    }
    if (r.noise_target_missed) row.flags |= kFlagNoiseTargetMissed;
    // Scale to the centre's ranges so one magnitude formula applies to the average.
    const EpochGeometry& gk = v->geometry;
    double w = gk.sunlit_fraction * std::pow(g.range_m / gk.range_m, 2) * std::pow(g.sun_distance_m / gk.sun_distance_m, 2);
    for (std::size_t b = 0; b < bands.size(); ++b) {
      sum[b] += w * r.bands[b].intensity_m2;
      var[b] += std::pow(w * r.bands[b].sigma_m2, 2);
      sum_unshadowed[b] += r.bands[b].intensity_m2;
      samples += r.bands[b].samples;
    }
  }

  StageTimer timer{ns_photometry_};
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const double sigma = std::sqrt(var[b]) / n_sub;
    render::PhotometryInput in;
    in.intensity_m2 = sum[b] / n_sub;
    in.intensity_sigma_m2 = sigma;
    in.range_m = g.range_m;
    in.sun_distance_m = g.sun_distance_m;
    in.sunlit_fraction = 1.0;  // ν is already inside the intensity, per sub-sample
    if (obs.extinction && row.airmass) in.airmass = *row.airmass;
    // The per-band rule (visibility.hpp): a band without signal adds no_signal, the others keep theirs.
    BandSample& s = row.bands[b];
    s = make_band_sample(bands[b], in, true, row.flags);
    s.intensity_m2 = sum_unshadowed[b] / n_sub;  // fully sunlit, as the column contract says
  }
  return row;
}

Simulation::Frame Simulation::render_frame(std::size_t index, render::FrameImages* images) const {
  return frame_of(index, images, true);
}

Simulation::Frame Simulation::frame_at(std::size_t index) const { return frame_of(index, nullptr, false); }

Simulation::Frame Simulation::frame_of(std::size_t index, render::FrameImages* images, bool render) const {
  const double t_s = scenario_.time.offsets_s.at(index);
  if (index >= computable_epochs_)
    throw ComputeError(ErrorCode::sgp4_decayed, "epoch " + std::to_string(index) + " (" + format_iso8601_utc(scenario_.time.start + t_s) +
                                                    "): the orbit has decayed; there is nothing to render");
  View v = view_at(scenario_.time.start + t_s, t_s);
  Frame f;
  if (render)
    f.result = assets_->engine->render(v.pose, view_geometry(v),
                                       render::SampleKey{options_.curve_index, index * kSubsampleStride}, images);
  f.sun_dir_body = v.sun_dir_body;
  f.obs_dir_body = v.obs_dir_body;
  f.phase_angle_deg = v.geometry.phase_angle_rad * kRad2Deg;
  f.pose = v.pose;
  f.angles = v.angles;
  f.omega_body_radps = v.attitude.omega_B_radps;
  f.range_m = v.geometry.range_m;
  f.epoch = scenario_.time.start + t_s;
  return f;
}

StageTimes Simulation::stage_times() const {
  return {ns_geometry_ * 1e-9, ns_attitude_ * 1e-9, ns_render_ * 1e-9, ns_photometry_ * 1e-9};
}

}  // namespace glint::server
