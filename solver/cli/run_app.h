#pragma once
// Parses the command line and runs the chosen subcommand, mapping what escapes to the exit codes
// of docs/cli.md: bad arguments and unexpected errors are 2; 128 + signal after SIGINT or SIGTERM;
// otherwise the code the subcommand left in *exit_code. Shared by the gimbal program and the
// render tests' driver.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/diagnostics.h"
#include "common/interrupt.h"

namespace gimbal {

inline int parse_and_run(CLI::App& app, int argc, char** argv, const int* exit_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // An unknown command: say which there are, and the nearest.
    if (argc > 1 && argv[1][0] != '-' && e.get_exit_code() != 0) {
      std::vector<std::string> names;
      for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
      if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        std::fprintf(stderr, "gimbal: unknown command '%s'%s; the commands are %s\n", argv[1],
                     did_you_mean(argv[1], names).c_str(), list.c_str());
        return 2;
      }
    }
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gimbal: error: %s\n", e.what());
    return 2;
  }
  // A command that a signal asked to stop exits 128 + signal, also when it got to its end.
  if (interrupt_requested() && *exit_code != 2) return interrupt_exit_code();
  return *exit_code;
}

}  // namespace gimbal
