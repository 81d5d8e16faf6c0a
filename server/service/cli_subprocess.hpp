#pragma once
// Runs the `glint` executable itself for a table command (`glint geometry|attitude --scenario`),
// so the HTTP tables are byte for byte the CLI's. Standard output and error go to files in
// `work_dir`; the child is killed past `timeout_s`. The child's signal mask is cleared (the
// server blocks SIGTERM/SIGINT in its threads).
#include <string>
#include <vector>

namespace glint::service {

struct CliResult {
  int exit_code = -1;   ///< -1 when killed (timeout) or not started
  bool timed_out = false;
  std::string out, err;
};

CliResult run_glint_cli(const std::string& executable, const std::vector<std::string>& args, const std::string& work_dir,
                        double timeout_s);

}  // namespace glint::service
