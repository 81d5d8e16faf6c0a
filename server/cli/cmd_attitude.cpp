// glint attitude <scenario.json>: the attitude history of a scenario, one row per epoch with q_BN,
// ω_B, H in GCRS and the tumbling elements (issue 4 output contract). The scenario is the same
// one `glint simulate` runs: the model's (or object.inertia_kgm2's) inertia, the SGP4 orbit,
// the Sun and the Earth shadow drive the torques.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/attitude/tumbling_elements.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"
#include "dynamics/core/progress.hpp"
#include "dynamics/util/json_reader.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/output_file.hpp"
#include "server/cli/global_options.hpp"
#include "renderer/model/articulation.hpp"
#include "server/pipeline/attitude_setup.hpp"
#include "server/pipeline/scenario_objects.hpp"
#include "server/scenario/scenario_check.hpp"

namespace glint::cli {
namespace {

struct AttitudeCommandOptions {
  std::string scenario;
  OutputOptions output;
};

std::string num(double v, int digits = 15) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

void run_attitude(const AttitudeCommandOptions& opt, const GlobalOptions& global) {
  const std::string assets = assets_dir(global);
  const server::Scenario scenario = server::load_scenario_file(opt.scenario);
  // Not the dense-history budget: this command streams the propagation.
  server::check_object_references(scenario, assets);
  server::check_curve_references(scenario, assets);
  const render::Model model = server::load_configured_model(scenario.object, assets);
  server::AttitudeSetup setup =
      server::make_attitude_setup(scenario, model, render::default_angles(model), server::make_orbit(scenario.orbit));
  const RigidBody& body = setup.body;
  const auto& env = setup.environment;
  const AttitudeConfig& cfg = setup.config;
  const Epoch start = scenario.time.start;
  const std::vector<double>& times = scenario.time.offsets_s;
  const double duration = times.back();

  // Progress in whole simulated seconds of propagation.
  Progress::Options popt;
  popt.mode = global.quiet ? Progress::Mode::quiet : Progress::Mode::automatic;
  popt.unit = "simulated s";
  Progress bar("propagate", static_cast<std::uint64_t>(std::ceil(duration)), popt);
  std::uint64_t ticked = 0;
  auto progress = [&](double t) {
    auto now = static_cast<std::uint64_t>(std::max(0.0, std::floor(t)));
    if (now > ticked) bar.tick(now - ticked), ticked = now;
  };
  std::vector<AttitudeState> states;
  if (cfg.model == "perturbed") {
    // Stream the propagation onto the output epochs (no dense storage: long spans stay small;
    // RKF78 works too).
    InitialAttitude init = cfg.initial;
    if (init.elements) init = resolve_elements(*init.elements, body, env.get(), start);
    AttitudePropagator prop(body, make_torques(cfg, body, start, duration, setup.facets, assets), cfg.dissipation,
                            cfg.integrator, env, start);
    PropagatorState x0;
    x0.q_BN = init.q0_BN;
    x0.omega_B = init.omega0_B_radps;
    prop.run(x0, duration, times, [&](double, const PropagatorState& x) {
      AttitudeState a;
      a.q_BN = x.q_BN;
      a.omega_B_radps = x.omega_B;
      states.push_back(a);
    }, nullptr, progress);
    const PropagationStats& st = prop.stats();
    log::info("attitude: " + std::to_string(st.accepted_steps) + " steps, " + std::to_string(st.rejected_steps) +
              " rejected, " + std::to_string(st.rhs_calls) + " function calls");
  } else {
    const auto source = make_attitude_source(cfg, body, env, start, duration, setup.facets, assets);
    for (double t : times) states.push_back(source->at(start + t));
  }

  OutputFile output(opt.output.out, "--out");  // temp file + rename: an error never truncates an earlier file
  std::ostream& out = output.open();
  const std::vector<std::string> cols = {"epoch_utc", "t_s", "q_w", "q_x", "q_y", "q_z", "omega_x_radps", "omega_y_radps",
                                         "omega_z_radps", "h_gcrs_x", "h_gcrs_y", "h_gcrs_z", "kinetic_energy_j", "id_kgm2",
                                         "omega_e_radps", "alpha_deg", "beta_deg", "mode", "p_phi_s", "p_psi_s",
                                         "p_psi_over_p_phi"};
  const bool json = opt.output.format == "json";
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  if (!json) {
    for (size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
    out << "\n";
  }
  for (size_t k = 0; k < times.size(); ++k) {
    const double t_s = times[k];
    const Epoch t = start + t_s;
    const AttitudeState& a = states[k];
    const EnvironmentSample e = env->at(t);
    const TumblingElements el = tumbling_elements(body, a, t, e.r_sun_gcrs_m - e.r_sat_gcrs_m);
    const double deg = 180.0 / M_PI;
    const std::vector<std::string> vals = {
        format_iso8601_utc(t, 3), num(t_s), num(a.q_BN.w()), num(a.q_BN.x()), num(a.q_BN.y()), num(a.q_BN.z()),
        num(a.omega_B_radps.x()), num(a.omega_B_radps.y()), num(a.omega_B_radps.z()), num(el.h_gcrs_kgm2ps.x()),
        num(el.h_gcrs_kgm2ps.y()), num(el.h_gcrs_kgm2ps.z()), num(el.kinetic_energy_j), num(el.i_d_kgm2),
        num(el.omega_e_radps), num(el.alpha_rad * deg), num(el.beta_rad * deg), to_string(el.mode), num(el.p_phi_s),
        num(el.p_psi_s), num(el.p_psi_s / el.p_phi_s)};
    if (json) {
      nlohmann::ordered_json row;
      for (size_t i = 0; i < cols.size(); ++i) {
        if (i == 0 || cols[i] == "mode") row[cols[i]] = vals[i];
        else {
          const double v = std::strtod(vals[i].c_str(), nullptr);
          row[cols[i]] = std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);  // inf → null
        }
      }
      rows.push_back(row);
    } else {
      for (size_t i = 0; i < vals.size(); ++i) out << (i ? "," : "") << vals[i];
      out << "\n";
    }
  }
  if (json) out << nlohmann::ordered_json{{"attitude", rows}}.dump(1) << "\n";
  output.commit();
}

}  // namespace

Command add_attitude_command(CLI::App& app, const GlobalOptions& global) {
  auto opt = std::make_shared<AttitudeCommandOptions>();
  CLI::App* sub = app.add_subcommand("attitude", "Attitude history and tumbling elements of a scenario");
  sub->add_option("scenario", opt->scenario, "Scenario JSON (docs/scenario.md, docs/attitude.md)")->required();
  add_output_options(*sub, opt->output);
  return {sub, [opt, &global] { run_attitude(*opt, global); }};
}

}  // namespace glint::cli
