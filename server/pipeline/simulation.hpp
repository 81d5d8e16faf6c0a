#pragma once
// The light-curve pipeline: one scenario in, one LightCurveRow per epoch out. Everything that
// does not change per epoch (model, BVHs, orbit, attitude history, bands) is built once in the
// constructor; compute_row() is const and thread-safe, so the CLI, surveys and the HTTP
// service all drive the same object with their own threads and sinks.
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
  int threads = 0;  ///< render threads inside one epoch (0 = all)
};

/// Wall-clock seconds spent per stage, summed over worker threads.
struct StageTimes {
  double geometry_s = 0, attitude_s = 0, render_s = 0, photometry_s = 0;
};

class Simulation {
 public:
  /// Checks the scenario's references and builds everything; InputError for bad input.
  Simulation(const Scenario& scenario, const SimulationOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  std::size_t epoch_count() const { return scenario_.time.offsets_s.size(); }
  const LightCurveLayout& layout() const { return layout_; }
  const std::vector<render::Band>& bands() const { return bands_; }
  const Scenario& scenario() const { return scenario_; }
  const render::Model& model() const { return *model_; }
  /// Sub-samples per exposure in use (1 without exposure).
  int exposure_samples() const { return exposure_samples_; }

  /// Row `index` (thread-safe; a pure function of the scenario and index).
  LightCurveRow compute_row(std::size_t index) const;

  /// One rendered view of epoch `index` at its instant (no exposure averaging), with images.
  struct Frame {
    render::RenderResult result;
    Eigen::Vector3d sun_dir_body, obs_dir_body;
    double phase_angle_deg = 0.0;
    // what a debug view (glint render --view) draws and annotates
    render::Pose pose;
    render::JointAngles angles;
    Eigen::Vector3d omega_body_radps = Eigen::Vector3d::Zero();
    double range_m = 0.0;
  };
  const render::MaterialLibrary& materials() const { return *materials_; }
  Frame render_frame(std::size_t index, render::FrameImages* images) const;
  StageTimes stage_times() const;

 private:
  struct View;  // geometry + attitude + pose of one instant
  View view_at(const Epoch& t_obs, double t_s) const;
  render::ViewGeometry view_geometry(const View& v) const;
  render::JointAngles joint_angles_at(double t_s, const Eigen::Vector3d& sun_dir_body) const;

  Scenario scenario_;
  SimulationOptions options_;
  std::vector<render::Band> bands_;
  LightCurveLayout layout_;
  std::unique_ptr<render::Model> model_;
  std::unique_ptr<render::MaterialLibrary> materials_;
  std::unique_ptr<render::RenderEngine> engine_;
  std::shared_ptr<GeometryCalculator> geometry_;
  std::shared_ptr<AttitudeSource> attitude_;
  std::unique_ptr<RigidBody> body_;
  render::JointAngles base_angles_;
  int exposure_samples_ = 1;
  mutable std::atomic<std::uint64_t> ns_geometry_{0}, ns_attitude_{0}, ns_render_{0}, ns_photometry_{0};
};

}  // namespace glint::server
