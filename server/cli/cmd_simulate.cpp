// glint simulate: a scenario in, a calibrated light curve out (lightcurve.csv/json/png).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"
#include "server/cli/commands.hpp"
#include "glint/version.hpp"
#include "server/cli/global_options.hpp"
#include "server/cli/output_folder.hpp"
#include "server/pipeline/run_simulation.hpp"
#include "server/pipeline/simulation.hpp"
#include "server/scenario/scenario.hpp"
#include "server/scenario/scenario_variant.hpp"
#include "server/scenario/work_budget.hpp"

namespace glint::cli {
namespace {
struct SimulateArgs {
  std::string scenario;
  std::string out = "out";
  int threads = 0;
  std::uint64_t seed = 0;
  bool seed_set = false;
  bool force = false;
};
}  // namespace

Command add_simulate_command(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate a light curve: writes lightcurve.csv, lightcurve.json, lightcurve.png");
  sub->add_option("scenario", a->scenario, "Scenario JSON file (docs/scenario.md)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out,-o", a->out, "Output folder")->capture_default_str();
  sub->add_option("--threads", a->threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 1024))->capture_default_str();
  auto* seed = sub->add_option("--seed", a->seed, "Override the scenario's render seed")->check(unsigned_64());
  sub->add_flag("--force", a->force, "Run even beyond the compute budget (docs/limits.md)");
  auto run = [a, seed, &global]() {
    // An empty --out would put the CSV here but the plot at /lightcurve.png (issue #11, item 8).
    if (a->out.empty()) throw InputError(ErrorCode::invalid_value, "--out", "expected an output folder, found an empty string");
    server::Scenario s = server::load_scenario_file(a->scenario);
    if (seed->count()) s = server::derive_scenario(s, {{"render", {{"seed", a->seed}}}});
    if (!a->force) server::check_work_budget(server::estimate_work(s));
    if (s.outputs.frames_every > 0 || s.outputs.overlay_every > 0) {
      std::error_code ec;
      const std::string frames = a->out + "/frames";
      if (std::filesystem::exists(frames, ec) && !std::filesystem::is_directory(frames, ec))
        throw InputError(ErrorCode::io_error, "--out", "'" + frames + "' exists and is not a folder; frames cannot be written there");
    }
    // One run per folder at a time; earlier outputs go before this run writes (manifest.json
    // then names exactly this run's files).
    // The scenario is checked (and everything built, once) first, so a bad one never costs
    // the earlier results. Epochs run in parallel, each rendering single-threaded (run_curve).
    OutputFolder folder(a->out, "--out");
    const server::Simulation sim(s, server::SimulationOptions{assets_dir(global), 1});
    folder.supersede();
    server::RunOptions opt;
    opt.out_dir = a->out;
    opt.threads = a->threads;
    opt.progress = global.quiet ? Progress::Mode::quiet : Progress::Mode::automatic;
    server::RunReport r = server::run_simulation(sim, opt);
    folder.write_manifest(kVersion);
    log::info("simulate: ", r.epochs, " epochs in ", r.wall_s, " s (", r.epochs / std::max(1e-9, r.wall_s - r.setup_s),
              " epochs/s after ", r.setup_s, " s set-up; geometry ", r.stages.geometry_s, " s, attitude ", r.stages.attitude_s,
              " s, render ", r.stages.render_s, " s summed over ", r.threads, " threads) -> ", a->out);
  };
  return {sub, run};
}

}  // namespace glint::cli
