#pragma once
// Each `glint` subcommand registers itself on the root app from its own file (cmd_<name>.cpp)
// and returns the function that runs it. main() runs the chosen one after parsing, so global
// flags (-v, --quiet) are in force first. A run throws InputError for bad input (exit code 2).
#include <CLI/CLI.hpp>

#include <functional>

namespace glint::cli {

struct GlobalOptions;

struct Command {
  CLI::App* cli = nullptr;
  std::function<void()> run;
};

Command add_validate_command(CLI::App& app, const GlobalOptions& global);
Command add_simulate_command(CLI::App& app, const GlobalOptions& global);
Command add_bands_command(CLI::App& app, const GlobalOptions& global);
Command add_plot_command(CLI::App& app, const GlobalOptions& global);
Command add_models_command(CLI::App& app, const GlobalOptions& global);
Command add_geometry_command(CLI::App& app, const GlobalOptions& global);
Command add_attitude_command(CLI::App& app, const GlobalOptions& global);
Command add_render_command(CLI::App& app, const GlobalOptions& global);
Command add_analyze_command(CLI::App& app, const GlobalOptions& global);
Command add_survey_command(CLI::App& app, const GlobalOptions& global);
Command add_serve_command(CLI::App& app, const GlobalOptions& global);  ///< server/service/cmd_serve.cpp

}  // namespace glint::cli
