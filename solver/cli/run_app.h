#pragma once
// Parses the command line and runs the chosen subcommand, mapping what escapes to the exit codes
// of docs/run_directory.md: bad arguments and unexpected errors are 2; otherwise the code the
// subcommand left in *exit_code. Shared by the gimbal program and the render tests' driver.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

namespace gimbal {

inline int parse_and_run(CLI::App& app, int argc, char** argv, const int* exit_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gimbal: error: %s\n", e.what());
    return 2;
  }
  return *exit_code;
}

}  // namespace gimbal
