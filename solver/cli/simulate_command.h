#pragma once
// `gimbal simulate` and `gimbal check`: scene file -> run directory (docs/cli.md).
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace gimbal {

struct SimulateArgs {
  std::string scene;
  std::string out_dir;
  std::vector<std::string> sets;   // --set name=value
  double end_time = -1;            // --end-time; < 0: the scene's
  bool quiet = false;
};

// Runs the solver stage; returns the process exit code (0, 2 or 3) after printing any error.
int run_simulate(const SimulateArgs& args);
int run_check(const std::string& scene, const std::vector<std::string>& sets);

// Registers `simulate` and `check` on app; each sets *exit_code when it runs.
void add_solver_commands(CLI::App& app, int* exit_code);

// Parses "name=value" pairs of --set into overrides; throws InputError on a malformed one.
std::vector<std::pair<std::string, double>> parse_sets(const std::vector<std::string>& sets);

}  // namespace gimbal
