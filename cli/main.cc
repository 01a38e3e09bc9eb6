// gimbal: one program, subcommands of both stages. Exit codes: 0 success, 2 bad input,
// 3 simulation failed, 4 rendering or encoding failed (docs/run_directory.md).
#include <string>

#include <CLI/CLI.hpp>

#include "common/interrupt.h"
#include "solver/cli/run_app.h"
#include "solver/cli/simulate_command.h"
#include "sweep/cli/sweep_command.h"
#ifdef GIMBAL_HAVE_RENDER
#include "render/cli/render_commands.h"
#endif

int main(int argc, char** argv) {
  gimbal::install_interrupt_handlers();  // SIGINT, SIGTERM: stop at the next frame (docs/cli.md)
  CLI::App app{"gimbal: dynamics of large mechanical systems, with headless animated graphics"};
  app.require_subcommand(1);
  int exit_code = 0;
  gimbal::add_solver_commands(app, &exit_code);
  gimbal::add_sweep_commands(app, &exit_code);

  // gimbal run: simulate, then (with the render stage) render, encode, strip and plot.
  gimbal::SimulateArgs run_args;
  auto* run = app.add_subcommand("run", "simulate, render, encode, strip and plot in one go");
  gimbal::add_simulate_options(run, &run_args);
  run->callback([&]() {
    exit_code = gimbal::run_simulate(run_args);
#ifdef GIMBAL_HAVE_RENDER
    // A failed simulation (3) still renders the frames it has, then reports the failure; an
    // interrupted one (130, 143) stops here.
    if ((exit_code == 0 || exit_code == 3) && !gimbal::interrupt_requested()) {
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
