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

#include "dynamics/core/constants.hpp"
#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/attitude/tumbling_elements.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"
#include "dynamics/core/progress.hpp"
#include "dynamics/util/json_reader.hpp"
#include "server/cli/commands.hpp"
#include "glint/version.hpp"
#include "server/cli/output_file.hpp"
#include "server/cli/global_options.hpp"
#include "server/output/table_writer.hpp"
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

void run_attitude(const AttitudeCommandOptions& opt, const GlobalOptions& global) {
  const std::string assets = assets_dir(global);
  const server::Scenario scenario = server::load_scenario_file(opt.scenario);
  // Not the dense-history budget: this command streams the propagation.
  server::ObjectReferences object = server::check_object_references(scenario, assets);
  server::CurveReferences curve = server::check_curve_references(scenario, assets);
  const render::Model& model = object.model;
  server::AttitudeSetup setup = server::make_attitude_setup(scenario, model, render::default_angles(model), curve.orbit);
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
  if (cfg.model == AttitudeModel::perturbed) {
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
  // The attitude table (server/output/table_writer.hpp), spelled as the light curve spells it.
  static const std::vector<std::string> cols = {
      "epoch_utc", "t_s", "q_w", "q_x", "q_y", "q_z", "omega_body_x_rad_s", "omega_body_y_rad_s", "omega_body_z_rad_s",
      "h_gcrs_x_kgm2ps", "h_gcrs_y_kgm2ps", "h_gcrs_z_kgm2ps", "kinetic_energy_j", "id_kgm2", "omega_e_radps", "alpha_deg",
      "beta_deg", "mode", "p_phi_s", "p_psi_s", "p_psi_over_p_phi"};
  const server::TableText table(opt.output.format == "json" ? server::TableFormat::json : server::TableFormat::csv,
                                "glint-attitude/1", cols);
  out << table.head();
  const double deg = 180.0 / kPi;
  std::string line;
  for (size_t k = 0; k < times.size(); ++k) {
    const double t_s = times[k];
    const Epoch t = start + t_s;
    const AttitudeState& a = states[k];
    const EnvironmentSample e = env->at(t);
    const TumblingElements el = tumbling_elements(body, a, t, e.r_sun_gcrs_m - e.r_sat_gcrs_m);
    line.clear();
    auto row = table.row(line, k);
    row.text(format_iso8601_utc(t, 6));
    row.number(t_s);
    for (double q : {a.q_BN.w(), a.q_BN.x(), a.q_BN.y(), a.q_BN.z()}) row.number(q);
    for (int i = 0; i < 3; ++i) row.number(a.omega_B_radps[i]);
    for (int i = 0; i < 3; ++i) row.number(el.h_gcrs_kgm2ps[i]);
    row.number(el.kinetic_energy_j);
    row.number(el.i_d_kgm2);
    row.number(el.omega_e_radps);
    row.number(el.alpha_rad * deg);
    row.number(el.beta_rad * deg);
    row.text(to_string(el.mode));
    row.number(el.p_phi_s);  // infinite (no precession) -> no value
    row.number(el.p_psi_s);
    row.number(el.p_psi_s / el.p_phi_s);
    row.end();
    out << line;
  }
  out << table.tail({{"glint_version", kVersion}, {"scenario", scenario.source}});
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
