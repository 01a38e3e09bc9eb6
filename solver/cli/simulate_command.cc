#include "solver/cli/simulate_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <unistd.h>

#include "common/errors.h"
#include "common/interrupt.h"
#include "common/limits.h"
#include "solver/cli/flexible_report.h"
#include "solver/assemble/system.h"
#include "solver/integrate/simulate.h"
#include "solver/io/run_writer.h"
#include "solver/solve/initial_assembly.h"
#include "solver/spec/load_scene.h"

namespace gimbal {

namespace {

// A number of the command line: the whole text, finite.
bool parse_finite(const std::string& text, double* v) {
  char* end = nullptr;
  *v = std::strtod(text.c_str(), &end);
  return !text.empty() && end != text.c_str() && *end == '\0' && std::isfinite(*v);
}

// The time to simulate to: --end-time (finite, > 0) or the scene's, within limits::kMaxFrames.
double end_time_of(const SimulateArgs& args, const Model& model) {
  const double end_time = args.end_time.value_or(model.simulation.end_time);
  if (args.end_time && !(std::isfinite(end_time) && end_time > 0)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "gimbal simulate: --end-time %g: expected a finite time > 0 (s)", end_time);
    throw InputError(buf);
  }
  const double frames = limits::frame_count(end_time, model.simulation.frame_rate);
  if (frames > static_cast<double>(limits::kMaxFrames)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "gimbal simulate: --end-time %g: %.3g frames at the scene's frame_rate %g; at most %ld",
                  end_time, frames, model.simulation.frame_rate, limits::kMaxFrames);
    throw InputError(buf);
  }
  return end_time;
}

void print_error(const std::string& what) {
  std::fprintf(stderr, "%s", what.c_str());
  if (what.empty() || what.back() != '\n') std::fprintf(stderr, "\n");
}

}  // namespace

std::vector<std::pair<std::string, double>> parse_sets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    double v = 0;
    if (eq == std::string::npos || eq == 0 || !parse_finite(s.substr(eq + 1), &v))
      throw InputError("--set " + s + ": expected name=number (a finite number), e.g. --set crank_speed=6.28");
    out.emplace_back(s.substr(0, eq), v);
  }
  return out;
}

void add_simulate_options(CLI::App* cmd, SimulateArgs* args) {
  cmd->add_option("scene", args->scene, "scene file (YAML)")->required();
  cmd->add_option("-o,--output", args->out_dir, "run directory to write")->required();
  cmd->add_option("--set", args->sets, "override a scene parameter: name=value");
  cmd->add_option_function<std::string>(
      "--end-time",
      [args](const std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0') throw CLI::ValidationError("--end-time", "expected a time (s), not \"" + text + "\"");
        args->end_time = v;  // checked against the scene in run_simulate
      },
      "simulate to this time instead (s)");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress output");
}

int run_simulate(const SimulateArgs& args) {
  Model model;
  double end_time = 0;
  try {
    model = load_scene(args.scene, parse_sets(args.sets));
    end_time = end_time_of(args, model);
  } catch (const InputError& e) {
    print_error(e.what());
    return 2;
  }
  for (const auto& w : model.warnings) std::fprintf(stderr, "%s\n", w.c_str());  // the scene still runs
  std::unique_ptr<RunWriter> writer;
  try {
    writer = std::make_unique<RunWriter>(model, args.out_dir);
  } catch (const InputError& e) {
    print_error("gimbal simulate: " + std::string(e.what()));
    return 2;
  }
  SimulateOptions options;
  options.end_time = end_time;
  options.progress = !args.quiet && isatty(2);
  options.stop = interrupt_flag();  // SIGINT, SIGTERM: simulate() returns after the step or frame
  SimulationResult r;
  try {
    r = simulate(model, options, writer.get());
  } catch (const RunWriteError& e) {
    const RunEnd end{"failed", writer->last_time(), "", e.what()};
    const std::string why = writer->write_summary(r, end_time, &end);
    std::fprintf(stderr, "%sgimbal simulate: %s\n  the %d frames up to t = %.6g s are complete in %s%s\n",
                 options.progress ? "\n" : "", e.what(), writer->frames_written(), end.t, args.out_dir.c_str(),
                 why.empty() ? "" : ("; summary.json could not be written: " + why).c_str());
    return 3;
  } catch (const InputError& e) {
    print_error("gimbal simulate: " + std::string(e.what()));
    return 2;
  }
  if (r.interrupted) {
    const RunEnd end{"interrupted", writer->last_time(), interrupt_signal_name(), ""};
    const std::string why = writer->write_summary(r, end_time, &end);
    std::fprintf(stderr, "%sgimbal simulate: %s: simulation interrupted by %s at t = %.6g s; the %d frames up to then "
                 "are complete in %s%s\n",
                 options.progress ? "\n" : "", args.scene.c_str(), interrupt_signal_name().c_str(), end.t,
                 writer->frames_written(), args.out_dir.c_str(),
                 why.empty() ? "" : (" (summary.json could not be written: " + why + ")").c_str());
    return interrupt_exit_code() ? interrupt_exit_code() : 130;
  }
  const std::string why = writer->write_summary(r, end_time);
  if (!why.empty()) {
    std::fprintf(stderr, "gimbal simulate: %s/summary.json: write failed: %s\n", args.out_dir.c_str(), why.c_str());
    return 3;
  }
  if (!r.ok) {
    std::fprintf(stderr, "gimbal simulate: %s: the simulation failed at t = %.6g s: %s\n"
                 "  %d frames up to the failure are in %s\n",
                 args.scene.c_str(), r.failed_at, r.error.c_str(), r.frames, args.out_dir.c_str());
    return 3;
  }
  if (!args.quiet)
    std::fprintf(stderr, "gimbal simulate: %s: %d frames, %ld steps, %ld evaluations, %ld repartitions, %.3f s -> %s\n",
                 model.name.c_str(), r.frames, r.steps, r.rhs_evaluations, r.repartitions, r.wall_time_s,
                 args.out_dir.c_str());
  return 0;
}

int run_check(const std::string& scene, const std::vector<std::string>& sets) {
  try {
    const Model model = load_scene(scene, parse_sets(sets));
    for (const auto& w : model.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    MultibodySystem sys(model);
    VecX q, qd;
    initial_coordinates(model, &q, &qd);
    sys.set_state(0, q, qd, VecX());
    sys.evaluate_constraints(false, false);
    const double initial_error = sys.num_rows() ? sys.Phi().cwiseAbs().maxCoeff() : 0.0;
    std::vector<RedundantConstraint> redundant;
    AssemblyReport report;
    std::printf("scene: %s (%s)\n", model.name.c_str(), scene.c_str());
    // extra states: the scene's own (states:) and the force elements' (tire slip, friction bristles,
    // plug-ins), as integrated
    std::printf("bodies: %zu   joints: %zu   forces: %zu   extra states: %d\n", model.bodies.size(),
                model.joints.size(), model.forces.size(), sys.num_states());
    print_flexible_bodies(model, stdout);
    std::printf("coordinates: %d   constraint rows: %d (joints, drivers, Euler-parameter normalization)\n",
                sys.num_coords(), sys.num_rows());
    std::printf("initial assembly error: max |Phi| = %.3g\n", initial_error);
    try {
      assemble_initial_state(&sys, 0, &q, &qd, &redundant, &report);
    } catch (const SimulationError& e) {
      std::printf("assembly: FAILED: %s\n", e.what());
      return 3;
    }
    std::printf("redundant constraints: %zu\n", redundant.size());
    for (const auto& r : redundant) std::printf("  joint '%s' %s (row %d): removed\n", r.joint.c_str(), r.equation.c_str(), r.row);
    std::printf("independent constraint rows: %d   degrees of freedom: %d\n", sys.num_rows(),
                sys.num_coords() - sys.num_rows());
    std::printf("assembly: %d iterations, largest body move %.3g m\n", report.iterations, report.max_body_move);
    for (const auto& [name, d] : report.moved) std::printf("  body '%s' moved %.3g m\n", name.c_str(), d);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s", e.what());
    return 2;
  }
}

void add_solver_commands(CLI::App& app, int* exit_code) {
  static SimulateArgs sim;
  auto* s = app.add_subcommand("simulate", "simulate a scene into a run directory");
  add_simulate_options(s, &sim);
  s->callback([exit_code]() { *exit_code = run_simulate(sim); });

  static std::string check_scene;
  static std::vector<std::string> check_sets;
  auto* c = app.add_subcommand("check", "load and compile a scene, report its structure, do not simulate");
  c->add_option("scene", check_scene, "scene file (YAML)")->required();
  c->add_option("--set", check_sets, "override a scene parameter: name=value");
  c->callback([exit_code]() { *exit_code = run_check(check_scene, check_sets); });
}

}  // namespace gimbal
