#include "solver/cli/simulate_command.h"

#include <cstdio>
#include <cstdlib>

#include <unistd.h>

#include "common/errors.h"
#include "solver/cli/flexible_report.h"
#include "solver/assemble/system.h"
#include "solver/integrate/simulate.h"
#include "solver/io/run_writer.h"
#include "solver/solve/initial_assembly.h"
#include "solver/spec/load_scene.h"

namespace gimbal {

std::vector<std::pair<std::string, double>> parse_sets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0 : std::strtod(s.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || end == s.c_str() + eq + 1 || *end != '\0')
      throw InputError("--set " + s + ": expected name=number, e.g. --set crank_speed=6.28");
    out.emplace_back(s.substr(0, eq), v);
  }
  return out;
}

int run_simulate(const SimulateArgs& args) {
  Model model;
  try {
    model = load_scene(args.scene, parse_sets(args.sets));
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s", e.what());
    if (std::string(e.what()).empty() || std::string(e.what()).back() != '\n') std::fprintf(stderr, "\n");
    return 2;
  }
  for (const auto& w : model.warnings) std::fprintf(stderr, "%s\n", w.c_str());  // the scene still runs
  const double end_time = args.end_time >= 0 ? args.end_time : model.simulation.end_time;
  try {
    RunWriter writer(model, args.out_dir);
    SimulateOptions options;
    options.end_time = end_time;
    options.progress = !args.quiet && isatty(2);
    const SimulationResult r = simulate(model, options, &writer);
    writer.write_summary(r, end_time);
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
  } catch (const InputError& e) {
    std::fprintf(stderr, "gimbal simulate: %s\n", e.what());
    return 2;
  }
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
    std::printf("bodies: %zu   joints: %zu   forces: %zu   extra states: %zu\n", model.bodies.size(),
                model.joints.size(), model.forces.size(), model.states.size());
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
  s->add_option("scene", sim.scene, "scene file (YAML)")->required();
  s->add_option("-o,--output", sim.out_dir, "run directory to write")->required();
  s->add_option("--set", sim.sets, "override a scene parameter: name=value");
  s->add_option("--end-time", sim.end_time, "simulate to this time instead (s)");
  s->add_flag("-q,--quiet", sim.quiet, "no progress output");
  s->callback([exit_code]() { *exit_code = run_simulate(sim); });

  static std::string check_scene;
  static std::vector<std::string> check_sets;
  auto* c = app.add_subcommand("check", "load and compile a scene, report its structure, do not simulate");
  c->add_option("scene", check_scene, "scene file (YAML)")->required();
  c->add_option("--set", check_sets, "override a scene parameter: name=value");
  c->callback([exit_code]() { *exit_code = run_check(check_scene, check_sets); });
}

}  // namespace gimbal
