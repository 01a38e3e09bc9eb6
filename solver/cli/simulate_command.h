#pragma once
// `gimbal simulate` and `gimbal check`: scene file -> run directory (docs/cli.md).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace gimbal {

struct SimulateArgs {
  std::string scene;
  std::string out_dir;
  std::vector<std::string> sets;   // --set name=value
  std::optional<double> end_time;  // --end-time (must be finite and > 0); none: the scene's
  bool quiet = false;
};

// Registers scene, -o, --set, --end-time and -q on cmd (simulate and run).
void add_simulate_options(CLI::App* cmd, SimulateArgs* args);

// Runs the solver stage; returns the process exit code (0, 2 or 3; 130 or 143 when SIGINT or
// SIGTERM stopped it, docs/cli.md) after printing any error.
int run_simulate(const SimulateArgs& args);
int run_check(const std::string& scene, const std::vector<std::string>& sets);

// Registers `simulate` and `check` on app; each sets *exit_code when it runs.
void add_solver_commands(CLI::App& app, int* exit_code);

// Parses "name=value" pairs of --set into overrides; throws InputError on a malformed one.
std::vector<std::pair<std::string, double>> parse_sets(const std::vector<std::string>& sets);

}  // namespace gimbal
