#include "server/cli/global_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "glint/version.hpp"

namespace glint::cli {

void add_output_options(CLI::App& cmd, OutputOptions& opts, bool with_format) {
  cmd.add_option("--out,-o", opts.out, "Output file or folder (default: standard output)");
  if (with_format)
    cmd.add_option("--format", opts.format, "Output format")->check(CLI::IsMember({"csv", "json"}))->capture_default_str();
}

void add_compute_options(CLI::App& cmd, int& threads, std::uint64_t& seed) {
  cmd.add_option("--threads", threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd.add_option("--seed", seed, "Random seed (results are a pure function of it)")->check(unsigned_64())->capture_default_str();
}

CLI::Validator finite_number() {
  // "nan" would otherwise read as "not given" (the unset value), and "inf" as a coordinate.
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
          return "expected a finite number, found '" + printable(text) + "'";
        return std::string();
      },
      "NUMBER");
}

CLI::Validator unsigned_64() {
  // CLI11 would wrap "-1" to 2^64 - 1; only plain decimal digits in range are a seed.
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || text[0] == '-' || text[0] == '+' || ec != std::errc() || ptr != end)
          return "expected an integer in [0, 18446744073709551615], found '" + printable(text) + "'";
        return std::string();
      },
      "UINT64");
}

std::string assets_dir(const GlobalOptions& global) {
  std::string dir, where;
  if (!global.assets_dir.empty()) dir = global.assets_dir, where = "--assets";
  else if (const char* env = std::getenv("GLINT_ASSETS"); env && *env) dir = env, where = "GLINT_ASSETS";
  else dir = std::string(kSourceDir) + "/assets", where = "assets";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(ErrorCode::file_not_found, where, "the assets folder '" + printable(dir) + "' does not exist or is not a folder");
  return dir;
}

}  // namespace glint::cli
