#include "server/pipeline/simulation.hpp"

#include <chrono>
#include <cmath>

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
#include "server/pipeline/attitude_setup.hpp"
#include "server/pipeline/scenario_objects.hpp"
#include "server/scenario/scenario_check.hpp"

namespace glint::server {
namespace {

constexpr double kRad2Deg = 180.0 / M_PI;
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
  check_scenario_references(scenario_, options_.assets_dir);
  auto all_bands = render::load_bands(options_.assets_dir);
  for (std::size_t i = 0; i < scenario_.render.bands.size(); ++i)
    bands_.push_back(render::find_band(all_bands, scenario_.render.bands[i], "/render/bands/" + std::to_string(i)));

  // Object: model with the scenario's articulation and material overrides.
  model_ = std::make_unique<render::Model>(load_configured_model(scenario_.object, options_.assets_dir));
  base_angles_ = render::default_angles(*model_);
  materials_ = std::make_unique<render::MaterialLibrary>(load_materials_for(*model_, scenario_.object, options_.assets_dir));
  engine_ = make_engine(*model_, *materials_, scenario_.render, options_.threads);

  // Orbit and site.
  auto orbit = make_orbit(scenario_.orbit);
  geometry_ = std::make_shared<GeometryCalculator>(orbit, make_site(scenario_.observer, options_.assets_dir));

  // Attitude over the whole span. The initial state is at start_utc; analytic sources evaluate
  // anywhere, numerical ones integrate [start, start + span] (the emission time of the first
  // epoch is τ earlier: PerturbedSource accepts that small margin, see docs/decisions.md).
  AttitudeSetup setup = make_attitude_setup(scenario_, *model_, base_angles_, orbit);
  const double span_s = scenario_.time.offsets_s.back() + 0.5 * scenario_.time.exposure_s + 1.0;
  body_ = std::make_unique<RigidBody>(setup.body);
  attitude_ = make_attitude_source(setup.config, *body_, setup.environment, scenario_.time.start, span_s, setup.facets,
                                   options_.assets_dir);

  exposure_samples_ = choose_exposure_samples(scenario_.time, attitude_->at(scenario_.time.start).omega_B_radps.norm());

  layout_.bands = scenario_.render.bands;
  layout_.extra_columns = {"light_time_s", "sun_el_deg", "omega_e_radps", "id_kgm2", "alpha_deg", "beta_deg", "p_phi_s", "p_psi_s"};
  for (const auto& j : model_->joints) layout_.extra_columns.push_back("joint_" + j.name + "_deg");
}

Simulation::~Simulation() = default;

render::JointAngles Simulation::joint_angles_at(double t_s, const Eigen::Vector3d& sun_dir_body) const {
  return render::articulate(*model_, base_angles_, t_s, sun_dir_body);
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
    v.pose = render::pose_model(*model_, v.angles);
  }
  return v;
}

LightCurveRow Simulation::compute_row(std::size_t index) const {
  const double t_s = scenario_.time.offsets_s.at(index);
  const Epoch t_obs = scenario_.time.start + t_s;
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
  if (g.sunlit_fraction <= 0.0) row.flags |= kFlagUmbra;
  else if (g.sunlit_fraction < 1.0) row.flags |= kFlagPenumbra;
  if (g.el_rad < 0.0) row.flags |= kFlagBelowHorizon;
  else if (g.el_rad * kRad2Deg < obs.min_elevation_deg) row.flags |= kFlagBelowMinElevation;
  if (g.sun_el_rad * kRad2Deg > obs.max_sun_elevation_deg) row.flags |= kFlagDaylight;

  // Tumbling elements and joint angles (extra columns, in layout order).
  TumblingElements te = tumbling_elements(*body_, centre.attitude, g.t_emit, g.sat_to_sun_gcrs);
  row.extra = {g.light_time_s, g.sun_el_rad * kRad2Deg, te.omega_e_radps, te.i_d_kgm2, te.alpha_rad * kRad2Deg,
               te.beta_rad * kRad2Deg, te.p_phi_s, te.p_psi_s};
  for (double a : centre.angles) row.extra.push_back(a * kRad2Deg);

  row.bands.resize(bands_.size());
  if (row.flags & kUnobservableFlags) return row;  // kept and flagged; nothing to render

  // Irradiance averaged over the exposure: sub-sample k at the centre of the k-th slice.
  const int n_sub = exposure_samples_;
  std::vector<double> sum(bands_.size(), 0.0), var(bands_.size(), 0.0), sum_unshadowed(bands_.size(), 0.0);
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
      r = engine_->render(v->pose, view_geometry(*v), index * kSubsampleStride + k, nullptr);
    }
    // Scale to the centre's ranges so one magnitude formula applies to the average.
    const EpochGeometry& gk = v->geometry;
    double w = gk.sunlit_fraction * std::pow(g.range_m / gk.range_m, 2) * std::pow(g.sun_distance_m / gk.sun_distance_m, 2);
    for (std::size_t b = 0; b < bands_.size(); ++b) {
      sum[b] += w * r.bands[b].intensity_m2;
      var[b] += std::pow(w * r.bands[b].sigma_m2, 2);
      sum_unshadowed[b] += r.bands[b].intensity_m2;
      samples += r.bands[b].samples;
    }
  }

  StageTimer timer{ns_photometry_};
  bool any_signal = false;
  for (std::size_t b = 0; b < bands_.size(); ++b) {
    double intensity = sum[b] / n_sub;
    double sigma = std::sqrt(var[b]) / n_sub;
    BandSample& s = row.bands[b];
    s.intensity_m2 = sum_unshadowed[b] / n_sub;  // fully sunlit, as the column contract says
    s.intensity_sigma_m2 = sigma;
    render::PhotometryInput in;
    in.intensity_m2 = intensity;
    in.intensity_sigma_m2 = sigma;
    in.range_m = g.range_m;
    in.sun_distance_m = g.sun_distance_m;
    in.sunlit_fraction = 1.0;  // ν is already inside `intensity`, per sub-sample
    if (obs.extinction && row.airmass) in.airmass = *row.airmass;
    if (auto m = render::apparent_magnitude(bands_[b], in)) {
      s.mag = m->mag;
      s.mag_sigma = m->sigma_mag;
      if (obs.extinction) s.extinction_mag = m->extinction_mag;
      any_signal = true;
    }
  }
  if (!any_signal) {
    row.flags |= kFlagNoSignal;
    for (auto& s : row.bands) s.mag.reset(), s.mag_sigma.reset(), s.extinction_mag.reset();
  }
  return row;
}

Simulation::Frame Simulation::render_frame(std::size_t index, render::FrameImages* images) const {
  const double t_s = scenario_.time.offsets_s.at(index);
  View v = view_at(scenario_.time.start + t_s, t_s);
  Frame f;
  f.result = engine_->render(v.pose, view_geometry(v), index * kSubsampleStride, images);
  f.sun_dir_body = v.sun_dir_body;
  f.obs_dir_body = v.obs_dir_body;
  f.phase_angle_deg = v.geometry.phase_angle_rad * kRad2Deg;
  return f;
}

StageTimes Simulation::stage_times() const {
  return {ns_geometry_ * 1e-9, ns_attitude_ * 1e-9, ns_render_ * 1e-9, ns_photometry_ * 1e-9};
}

}  // namespace glint::server
