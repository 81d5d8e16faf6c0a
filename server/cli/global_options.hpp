#pragma once
// Flags shared by every subcommand, with one meaning everywhere.
#include <CLI/CLI.hpp>

#include <string>

namespace glint::cli {

struct GlobalOptions {
  int verbosity = 0;     ///< -v: more log lines
  bool quiet = false;    ///< --quiet: errors only, no progress
  std::string assets_dir;  ///< --assets: asset folder (default: the source tree's assets/ or $GLINT_ASSETS)
};

/// Per-command output flags (--out, --format); each command adds the ones it uses.
struct OutputOptions {
  std::string out;              ///< --out: file or folder; empty means stdout
  std::string format = "csv";   ///< --format csv|json
};

void add_output_options(CLI::App& cmd, OutputOptions& opts, bool with_format = true);
/// --threads (0 = all cores) and --seed on a command that uses them.
void add_compute_options(CLI::App& cmd, int& threads, std::uint64_t& seed);

/// Accepts exactly the decimal integers 0 … 2^64 − 1 (no sign, no wrap-around).
CLI::Validator unsigned_64();
/// Accepts finite decimal numbers only (no nan, no inf).
CLI::Validator finite_number();

/// The assets folder: --assets, else $GLINT_ASSETS, else <source>/assets; InputError if it is not a folder.
std::string assets_dir(const GlobalOptions& global);

}  // namespace glint::cli
