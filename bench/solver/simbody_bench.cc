// The same two benchmark problems in Simbody 3.7 (bench/solver/bench_common.h), for the ratio in
// bench/solver/run.sh. Built only when find_package(Simbody) succeeds (Debian: libsimbody-dev).
//
// Chain: MobilizedBody::Ball (quaternion) mobilizers in a tree, so Simbody has no constraints at
// all. Four-bar: three Pin mobilizers ground-crank-coupler-rocker, closed by a Constraint::Ball from
// the rocker's free end to ground at (1,0,0). Integrator: RungeKuttaMersonIntegrator by default
// (--integrator rkm|rkf|rk3|cpodes), setAccuracy(tol), constraint tolerance = accuracy (Simbody's
// default), reports at 30 Hz through TimeStepper::stepTo with interpolation (Simbody's default).
//
//   simbody_bench chain   [--n 1,2,...,128] [--tol 1e-6,1e-9] [--repeat 3] [--end 5]
//   simbody_bench fourbar [--tol 1e-6,1e-9] [--repeat 3] [--end 10]
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "Simbody.h"
#include "bench/solver/bench_common.h"

namespace {

using namespace SimTK;

const char* kUsage =
    "usage: simbody_bench chain|fourbar [--n 1,2,4] [--tol 1e-6,1e-9] [--repeat K] [--end T] "
    "[--integrator rkm|rkf|rk3|cpodes]\n";

std::unique_ptr<Integrator> make_integrator(const MultibodySystem& sys, const std::string& name) {
  if (name.empty() || name == "rkm") return std::make_unique<RungeKuttaMersonIntegrator>(sys);
  if (name == "rkf") return std::make_unique<RungeKuttaFeldbergIntegrator>(sys);
  if (name == "rk3") return std::make_unique<RungeKutta3Integrator>(sys);
  if (name == "cpodes") return std::make_unique<CPodesIntegrator>(sys, CPodes::BDF, CPodes::Newton);
  std::fprintf(stderr, "unknown integrator %s\n%s", name.c_str(), kUsage);
  std::exit(2);
}

struct Outcome {
  double wall = 0, cpu = 0, max_dE = 0, E0 = 0, max_constraint = 0;
  long steps = 0, rhs = 0, projections = 0;
  bool ok = true;
  std::string error;
  // four-bar
  double crank_angle = 0, max_coupler_angle = 0;
  bool monotonic = true;
  int singular_passes = 0;
};

double z_angle(const Rotation& R) { return std::atan2(R.x()[1], R.x()[0]); }

Outcome run_chain_once(int n, double tol, double end_time, const std::string& integ_name, double omega) {
  const double t0 = bench::now_s(), c0 = bench::cpu_now_s();
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  Force::Gravity gravity(forces, matter, Vec3(0, 0, -bench::kGravity));
  const Body::Rigid body(MassProperties(bench::kChainMass, Vec3(0),
                                        Inertia(bench::kChainJxx, bench::kChainJyy, bench::kChainJzz)));
  std::vector<MobilizedBody::Ball> links;
  links.reserve(n);
  for (int k = 0; k < n; ++k) {
    MobilizedBody& parent = k == 0 ? static_cast<MobilizedBody&>(matter.updGround()) : links.back();
    const Vec3 at_parent = k == 0 ? Vec3(0) : Vec3(0.5 * bench::kChainLength, 0, 0);
    links.emplace_back(parent, Transform(at_parent), body, Transform(Vec3(-0.5 * bench::kChainLength, 0, 0)));
  }
  system.realizeTopology();
  State s = system.getDefaultState();
  // Rigid rotation about +z: the first ball turns at 0.1 rad/s, every other relative rate is 0.
  links[0].setUToFitAngularVelocity(s, Vec3(0, 0, omega));
  system.realize(s, Stage::Velocity);

  auto integ = make_integrator(system, integ_name);
  integ->setAccuracy(tol);
  TimeStepper ts(system, *integ);
  ts.initialize(s);
  Outcome o;
  auto record = [&](const State& st) {
    system.realize(st, Stage::Dynamics);
    const double E = system.calcEnergy(st);
    if (st.getTime() == 0) o.E0 = E;
    o.max_dE = std::max(o.max_dE, std::fabs(E - o.E0));
  };
  record(integ->getState());
  const int frames = static_cast<int>(std::floor(end_time * bench::kFrameRate + 1e-9));
  try {
    for (int f = 1; f <= frames; ++f) {
      ts.stepTo(f / bench::kFrameRate);
      record(integ->getState());
    }
  } catch (const std::exception& e) {
    o.ok = false;
    o.error = e.what();
  }
  o.wall = bench::now_s() - t0;
  o.cpu = bench::cpu_now_s() - c0;
  o.steps = integ->getNumStepsTaken();
  o.rhs = integ->getNumRealizations();
  o.projections = integ->getNumProjections();
  return o;
}

Outcome run_fourbar_once(double tol, double end_time, const std::string& integ_name) {
  const double t0 = bench::now_s(), c0 = bench::cpu_now_s();
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  Force::Gravity gravity(forces, matter, Vec3(0, -bench::kGravity, 0));
  const Body::Rigid bar(MassProperties(bench::kBarMass, Vec3(0), Inertia(bench::kBarJlong, bench::kBarJ, bench::kBarJ)));
  const double h = 0.5 * bench::kBarLength;
  // crank: body x along +y at q = 0, its end A at the ground origin
  MobilizedBody::Pin crank(matter.updGround(), Transform(Rotation(Pi / 2, ZAxis), Vec3(0)), bar, Transform(Vec3(-h, 0, 0)));
  // coupler: at the crank's end B, body x along global +x at q = 0
  MobilizedBody::Pin coupler(crank, Transform(Rotation(-Pi / 2, ZAxis), Vec3(h, 0, 0)), bar, Transform(Vec3(-h, 0, 0)));
  // rocker: at the coupler's end C, body x along +y (from D up to C) at q = 0
  MobilizedBody::Pin rocker(coupler, Transform(Rotation(Pi / 2, ZAxis), Vec3(h, 0, 0)), bar, Transform(Vec3(h, 0, 0)));
  Constraint::Ball closure(matter.updGround(), Vec3(1, 0, 0), rocker, Vec3(-h, 0, 0));
  system.realizeTopology();
  State s = system.getDefaultState();
  crank.setOneU(s, 0, bench::kCrankOmega);     // crank turns at -1 rad/s
  coupler.setOneU(s, 0, -bench::kCrankOmega);  // the coupler translates: relative rate +1
  rocker.setOneU(s, 0, bench::kCrankOmega);    // the rocker turns at -1 rad/s absolute
  system.realize(s, Stage::Velocity);

  auto integ = make_integrator(system, integ_name);
  integ->setAccuracy(tol);
  TimeStepper ts(system, *integ);
  ts.initialize(s);
  Outcome o;
  int frames_seen = 0;
  auto record = [&](const State& st) {
    system.realize(st, Stage::Dynamics);
    const double E = system.calcEnergy(st);
    if (frames_seen == 0) o.E0 = E;
    o.max_dE = std::max(o.max_dE, std::fabs(E - o.E0));
    const Vector perr = closure.getPositionErrorsAsVector(st);
    for (int i = 0; i < perr.size(); ++i) o.max_constraint = std::max(o.max_constraint, std::fabs(perr[i]));
    const double raw = z_angle(crank.getBodyRotation(st));
    const double a = frames_seen == 0 ? raw : bench::unwrap(raw, o.crank_angle);
    if (frames_seen > 0) {
      if (!(a < o.crank_angle)) o.monotonic = false;
      if (std::floor(a / Pi) != std::floor(o.crank_angle / Pi)) ++o.singular_passes;
    }
    o.crank_angle = a;
    o.max_coupler_angle = std::max(o.max_coupler_angle, std::fabs(z_angle(coupler.getBodyRotation(st))));
    ++frames_seen;
  };
  record(integ->getState());
  const int frames = static_cast<int>(std::floor(end_time * bench::kFrameRate + 1e-9));
  try {
    for (int f = 1; f <= frames; ++f) {
      ts.stepTo(f / bench::kFrameRate);
      record(integ->getState());
    }
  } catch (const std::exception& e) {
    o.ok = false;
    o.error = e.what();
  }
  o.wall = bench::now_s() - t0;
  o.cpu = bench::cpu_now_s() - c0;
  o.steps = integ->getNumStepsTaken();
  o.rhs = integ->getNumRealizations();
  o.projections = integ->getNumProjections();
  return o;
}

template <class Run>
Outcome best_of(int repeat, Run run) {
  Outcome best = run();
  for (int r = 1; r < repeat && best.ok; ++r) {
    const Outcome o = run();
    if (o.wall < best.wall) best.wall = o.wall;
    if (o.cpu < best.cpu) best.cpu = o.cpu;
  }
  return best;
}

std::string integrator_label(const std::string& name) { return name.empty() ? "rkm" : name; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) { std::fprintf(stderr, "%s", kUsage); return 2; }
  const std::string cmd = argv[1];
  const bench::Args a = bench::parse_args(argc, argv, 2, kUsage);
  bench::print_header();
  if (cmd == "chain") {
    const double end = a.end_time >= 0 ? a.end_time : bench::kChainEndTime;
    std::vector<bench::Row> rows;
    for (double tol : a.tol) {
      for (int n : a.n) {
        const Outcome o = best_of(a.repeat, [&] { return run_chain_once(n, tol, end, a.integrator, bench::kChainOmega * (1 + a.perturb)); });
        bench::Row r;
        r.program = "simbody";
        r.kase = "chain";
        r.n = n;
        r.tol = tol;
        r.wall = o.wall;
        r.cpu = o.cpu;
        r.steps = o.steps;
        r.rhs = o.rhs;
        r.ok = o.ok;
        r.energy_error = o.max_dE / bench::chain_energy_scale(n);
        r.note = integrator_label(a.integrator) + (o.ok ? "" : " " + o.error);
        bench::print_row(r);
        rows.push_back(r);
      }
    }
    bench::print_exponents("simbody", rows, a.tol);
    return 0;
  }
  if (cmd == "fourbar") {
    const double end = a.end_time >= 0 ? a.end_time : bench::kFourbarEndTime;
    for (double tol : a.tol) {
      const Outcome o = best_of(a.repeat, [&] { return run_fourbar_once(tol, end, a.integrator); });
      bench::Row r;
      r.program = "simbody";
      r.kase = "fourbar";
      r.n = 3;
      r.tol = tol;
      r.wall = o.wall;
      r.cpu = o.cpu;
      r.steps = o.steps;
      r.rhs = o.rhs;
      r.ok = o.ok;
      r.energy_error = o.max_dE / std::fabs(o.E0);
      r.constraint_error = o.max_constraint;
      const bool branch_ok = o.max_coupler_angle < 1e-3;
      char note[256];
      std::snprintf(note, sizeof note,
                    "%s; E0=%.4f J; crank %s, end angle %.3f rad, %d singular passes; max|coupler angle| %.1e rad "
                    "(%s); %ld projections",
                    integrator_label(a.integrator).c_str(), o.E0, o.monotonic ? "monotonic" : "NOT monotonic",
                    o.crank_angle, o.singular_passes, o.max_coupler_angle,
                    branch_ok ? "parallelogram branch" : "BRANCH SWITCH", o.projections);
      r.note = note + (o.ok ? std::string() : " " + o.error);
      bench::print_row(r);
    }
    return 0;
  }
  std::fprintf(stderr, "%s", kUsage);
  return 2;
}
