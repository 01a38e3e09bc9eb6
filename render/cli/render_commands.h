#pragma once
// `gimbal render | encode | strip | plot | diff` (docs/cli.md). Implemented in render/cli/.
#include <filesystem>

#include <CLI/CLI.hpp>

namespace gimbal {

// Registers the render-stage subcommands on app; each sets *exit_code (0, 2 or 4) when it runs.
void add_render_commands(CLI::App& app, int* exit_code);

// For `gimbal run`: renders the scene's default views of run_dir, encodes them to mp4, writes
// strip.png and the scene's plots. Returns the exit code (0, 2 or 4) after printing any error.
int render_defaults(const std::filesystem::path& run_dir, bool quiet);

}  // namespace gimbal
