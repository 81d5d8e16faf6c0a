#pragma once
// The light-curve pipeline: one scenario in, one LightCurveRow per epoch out. The object assets
// (model, materials, bands, render engine with its BVHs) are shared by every curve of the same
// object (object_assets.hpp); the per-curve state (orbit, site, attitude history, time grid)
// is built once in the constructor. compute_row() is const and thread-safe, so the CLI, surveys
// and the HTTP service all drive the same object with their own threads and sinks.
//
// Per epoch (t = reception time at the site):
//   geometry(t) → t_emit = t − τ → attitude q_BN(t_emit) → joint angles (fixed, table,
//   Sun-tracking) → Sun and observer directions in B → render per band → ν, ranges →
//   magnitudes. With an exposure, the irradiance is averaged over sub-samples in time.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/model/model.hpp"
#include "renderer/photometry/band.hpp"
#include "server/output/lightcurve_row.hpp"
#include "server/pipeline/object_assets.hpp"
#include "server/scenario/scenario.hpp"

namespace glint {
class GeometryCalculator;
class AttitudeSource;
class RigidBody;
namespace render {
class RenderEngine;
class MaterialLibrary;
struct ViewGeometry;
}  // namespace render
}  // namespace glint

namespace glint::server {

struct SimulationOptions {
  std::string assets_dir;
  int threads = 0;               ///< render threads inside one epoch (0 = all)
  std::uint64_t curve_index = 0;  ///< the curve's part of the sampling key (0 for a single curve)
};

/// Wall-clock seconds spent per stage, summed over worker threads.
struct StageTimes {
  double geometry_s = 0, attitude_s = 0, render_s = 0, photometry_s = 0;
};

class Simulation {
 public:
  /// Checks the scenario's references and builds everything, assets included; InputError for bad input.
  Simulation(const Scenario& scenario, const SimulationOptions& options);
  /// One curve over shared assets built from the same /object and /render sections
  /// (InternalError otherwise); checks and builds only the per-curve state.
  Simulation(const Scenario& scenario, std::shared_ptr<const ObjectAssets> assets, const SimulationOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  std::size_t epoch_count() const { return scenario_.time.offsets_s.size(); }
  /// Epochs the orbit reaches; from this index on the rows are flagged `decayed` (== epoch_count()
  /// when the orbit does not decay inside the span).
  std::size_t computable_epochs() const { return computable_epochs_; }
  const LightCurveLayout& layout() const { return layout_; }
  const std::vector<render::Band>& bands() const { return assets_->bands; }
  const Scenario& scenario() const { return scenario_; }
  const render::Model& model() const { return assets_->model; }
  const std::shared_ptr<const ObjectAssets>& assets() const { return assets_; }
  std::uint64_t curve_index() const { return options_.curve_index; }
  /// [s] building the assets (if this Simulation built them) and the per-curve state.
  double setup_s() const { return setup_s_; }
  /// Sub-samples per exposure in use (1 without exposure).
  int exposure_samples() const { return exposure_samples_; }

  /// Row `index` (thread-safe; a pure function of the scenario and index). A decayed epoch
  /// (index >= computable_epochs()) gives a row with only its time and the `decayed` flag.
  LightCurveRow compute_row(std::size_t index) const;

  /// One rendered view of epoch `index` at its instant (no exposure averaging), with images;
  /// ComputeError(sgp4_decayed) for a decayed epoch.
  struct Frame {
    render::RenderResult result;
    Eigen::Vector3d sun_dir_body, obs_dir_body;
    double phase_angle_deg = 0.0;
    // what a debug view (glint render --view) draws and annotates
    render::Pose pose;
    render::JointAngles angles;
    Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero();
    double range_m = 0.0;
    Epoch epoch;  ///< the frame's epoch (UTC)
  };
  const render::MaterialLibrary& materials() const { return assets_->materials; }
  Frame render_frame(std::size_t index, render::FrameImages* images) const;
  /// render_frame without the render (result left empty): the geometry, pose and rates of
  /// epoch `index`, what a debug view draws. Thread-safe.
  Frame frame_at(std::size_t index) const;
  /// The rigid body of the attitude dynamics (inertia at the base pose; I_d, modes).
  const RigidBody& body() const { return *body_; }
  StageTimes stage_times() const;

 private:
  struct View;  // geometry + attitude + pose of one instant
  View view_at(const Epoch& t_obs, double t_s) const;
  LightCurveRow decayed_row(std::size_t index, const Epoch& t_obs, double t_s) const;
  render::ViewGeometry view_geometry(const View& v) const;
  render::JointAngles joint_angles_at(double t_s, const Eigen::Vector3d& sun_dir_body) const;
  Frame frame_of(std::size_t index, render::FrameImages* images, bool render) const;

  void build_curve(CurveReferences curve);

  Scenario scenario_;
  SimulationOptions options_;
  std::shared_ptr<const ObjectAssets> assets_;
  LightCurveLayout layout_;
  std::shared_ptr<GeometryCalculator> geometry_;
  std::shared_ptr<AttitudeSource> attitude_;
  std::unique_ptr<RigidBody> body_;
  int exposure_samples_ = 1;
  std::size_t computable_epochs_ = 0;
  double setup_s_ = 0.0;
  mutable std::atomic<std::uint64_t> ns_geometry_{0}, ns_attitude_{0}, ns_render_{0}, ns_photometry_{0};
};

}  // namespace glint::server
