// glint: the command-line front end. Subcommands live in cmd_<name>.cpp; all of them call the
// same library code as the HTTP service.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <vector>

#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"
#include "dynamics/util/input_file.hpp"
#include "glint/version.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"
#include "dynamics/util/temp_files.hpp"

int main(int argc, char** argv) {
  using namespace glint;
  install_signal_cleanup();  // SIGINT/SIGTERM/SIGHUP: remove temporary outputs, exit 130/143/129
  CLI::App app{"Glint: ray-traced photometric light curves of satellites and space debris"};
  app.set_version_flag("--version", std::string("glint ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough();
  cli::GlobalOptions global;
  app.add_flag("-v,--verbose", global.verbosity, "More log output (repeatable)");
  app.add_flag("--quiet,-q", global.quiet, "Only errors; no progress output");
  app.add_option("--assets", global.assets_dir, "Assets folder (default: $GLINT_ASSETS or the source tree's assets/)");

  std::vector<cli::Command> commands = {
      // one line per subcommand (keep sorted by name)
      cli::add_analyze_command(app, global),
      cli::add_attitude_command(app, global),
      cli::add_bands_command(app, global),
      cli::add_geometry_command(app, global),
      cli::add_models_command(app, global),
      cli::add_plot_command(app, global),
      cli::add_render_command(app, global),
      cli::add_serve_command(app, global),
      cli::add_simulate_command(app, global),
      cli::add_survey_command(app, global),
      cli::add_validate_command(app, global),
  };

  try {
    app.parse(argc, argv);
    log::set_level(global.quiet ? log::Level::error : global.verbosity > 0 ? log::Level::debug : log::Level::info);
    for (const auto& c : commands)
      if (c.cli->parsed()) c.run();
    // Output to a full disk or a closed pipe must not exit 0 (issue #11, item 5).
    std::cout.flush();
    if (!std::cout) throw ComputeError(ErrorCode::io_error, "writing standard output failed (disk full or the output closed?)");
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);  // prints help/version or the usage error
    return rc == 0 ? 0 : 2;
  } catch (const InputError& e) {
    std::cerr << "glint: error: " << printable(e.what()) << "\n";
    return 2;
  } catch (const ComputeError& e) {
    std::cerr << "glint: computation failed (" << e.code_name() << "): " << printable(e.what()) << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    // Exhaustion is a resource limit of this machine, not a bug (issue #11, item 21).
    std::cerr << "glint: computation failed (out_of_memory): not enough memory for this run; reduce its size "
                 "(epochs, resolution, span) or see docs/limits.md\n";
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    // The file system refused an operation on a user-given path (permissions, a file where a folder is needed).
    std::cerr << "glint: computation failed (io_error): " << printable(e.what()) << "\n";
    return 3;
  } catch (const InternalError& e) {
    std::cerr << "glint: internal error (a bug in Glint, please report it): " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "glint: internal error: " << printable(e.what()) << "\n";
    return 4;
  }
  return 0;
}
