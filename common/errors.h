#pragma once
// The error kinds of the CLI contract (docs/run_directory.md, "Exit codes").
#include <stdexcept>
#include <string>
#include <vector>

#include "common/source_loc.h"

namespace gimbal {

// One message at one place of an input file.
struct LocatedMessage {
  SourceLoc where;
  std::string message;
};

// Bad input: scene file, command-line arguments, files a command was pointed at. Exit code 2.
// An error raised with its places keeps them (`located`), so a caller that collects diagnostics
// (the scene loader) files each message at its own place instead of re-reading the text.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
  // what(): one "file:line:col: error: message" line per entry
  explicit InputError(std::vector<LocatedMessage> at);
  std::vector<LocatedMessage> located;  // empty when the error has no place in a file
};

// An InputError with one located message.
InputError input_error_at(const SourceLoc& where, const std::string& message);

// The simulation failed part-way (singular Jacobian, Newton failure, step-size underflow). Exit code 3.
struct SimulationError : std::runtime_error {
  SimulationError(double t, const std::string& what) : std::runtime_error(what), time(t) {}
  double time;  // simulated time at which it struck
};

// Rendering or encoding failed. Exit code 4.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A broken invariant inside Gimbal (a bug, never bad input): prints the C++ location and aborts.
[[noreturn]] void demand_failed(const char* condition, const char* file, int line);
#define GIMBAL_DEMAND(cond) \
  do { if (!(cond)) ::gimbal::demand_failed(#cond, __FILE__, __LINE__); } while (0)

}  // namespace gimbal
