// gimbal: one program, subcommands of both stages. Exit codes: 0 success, 2 bad input,
// 3 simulation failed, 4 rendering or encoding failed (docs/run_directory.md).
#include <string>

#include <CLI/CLI.hpp>

#include "solver/cli/run_app.h"
#include "solver/cli/simulate_command.h"
#include "sweep/cli/sweep_command.h"
#ifdef GIMBAL_HAVE_RENDER
#include "render/cli/render_commands.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"gimbal: dynamics of large mechanical systems, with headless animated graphics"};
  app.require_subcommand(1);
  int exit_code = 0;
  gimbal::add_solver_commands(app, &exit_code);
  gimbal::add_sweep_commands(app, &exit_code);

  // gimbal run: simulate, then (with the render stage) render, encode, strip and plot.
  gimbal::SimulateArgs run_args;
  auto* run = app.add_subcommand("run", "simulate, render, encode, strip and plot in one go");
  run->add_option("scene", run_args.scene, "scene file (YAML)")->required();
  run->add_option("-o,--output", run_args.out_dir, "run directory to write")->required();
  run->add_option("--set", run_args.sets, "override a scene parameter: name=value");
  run->add_option("--end-time", run_args.end_time, "simulate to this time instead (s)");
  run->add_flag("-q,--quiet", run_args.quiet, "no progress output");
  run->callback([&]() {
    exit_code = gimbal::run_simulate(run_args);
#ifdef GIMBAL_HAVE_RENDER
    // A failed simulation (3) still renders the frames it has, then reports the failure.
    if (exit_code == 0 || exit_code == 3) {
      const int render_code = gimbal::render_defaults(run_args.out_dir, run_args.quiet);
      if (exit_code == 0) exit_code = render_code;
    }
#endif
  });
#ifdef GIMBAL_HAVE_RENDER
  gimbal::add_render_commands(app, &exit_code);
#endif

  return gimbal::parse_and_run(app, argc, argv, &exit_code);
}
