// Gimbal solver benchmark: the N-link spherical chain and the parallelogram four-bar built in C++
// (bench/solver/bench_common.h has the shared numbers), simulated with simulate() at each
// tolerance; prints one table row per case. See bench/README.md.
//
//   gimbal_bench chain   [--n 1,2,...,128] [--tol 1e-6,1e-9] [--repeat 3] [--end 5] [--frames-off]
//   gimbal_bench fourbar [--tol 1e-6,1e-9] [--repeat 3] [--end 10]
//   gimbal_bench longrun [--n 64] [--tol 1e-6] --end T: one long run of the chain (T = 640 s is
//   about 1e6 steps for N = 64: the chain falls and whips), its resident memory and constraint error sampled as it goes
//   --atol-factor F: absolute tolerance F x tol (default: the solver's own, 1e-3 tol, as a scene
//   that gives only `tolerance` gets; 1 gives atol = tol)
//   --trace FILE appends t, E - E0, constraint error (four-bar: crank and coupler angle) per frame
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

#include "bench/solver/bench_common.h"
#include "solver/integrate/simulate.h"
#include "tests/support/model_builder.h"

namespace {

using gimbal::Model;
using gimbal::Vec3;
using gimbal::Vec4;

const char* kUsage =
    "usage: gimbal_bench chain|fourbar|longrun [--n 1,2,4] [--tol 1e-6,1e-9] [--repeat K] [--end T] [--frames-off] [--atol-factor F] [--perturb EPS]\n";

Model chain_model(int n, double tol, double fps, double atol_factor, double omega) {
  Model m;
  m.name = "chain" + std::to_string(n);
  m.gravity = Vec3(0, 0, -bench::kGravity);
  const Vec3 w(0, 0, omega);
  const Vec3 J(bench::kChainJxx, bench::kChainJyy, bench::kChainJzz);
  for (int k = 0; k < n; ++k) {
    const Vec3 r(k + 0.5, 0, 0);
    gimbal::test::add_body(&m, "link" + std::to_string(k), bench::kChainMass, J, r, Vec4(1, 0, 0, 0),
                           w.cross(r), w);
    gimbal::test::add_joint(&m, "ball" + std::to_string(k), "spherical", k - 1, k, Vec3(k, 0, 0));
  }
  m.simulation.end_time = bench::kChainEndTime;
  m.simulation.frame_rate = fps;
  m.simulation.tolerance = tol;
  // 0 (the default): abs_tolerance unset, as in a scene that gives only `tolerance`, so the
  // solver's own 1e-3 tol. The chain's coordinates reach 128 m, so atol = tol (--atol-factor 1)
  // leaves the small components loosely controlled.
  m.simulation.abs_tolerance = atol_factor * tol;
  return m;
}

Model fourbar_model(double tol, double atol_factor) {
  Model m;
  m.name = "parallelogram";
  m.gravity = Vec3(0, -bench::kGravity, 0);
  const Vec3 J(bench::kBarJlong, bench::kBarJ, bench::kBarJ);
  const double w = bench::kCrankOmega;
  const Vec4 up = gimbal::from_axis_angle(Vec3::UnitZ(), M_PI / 2);  // body x along global +y
  const Vec3 wz(0, 0, w);
  // crank A(0,0)-B(0,1) turning about A; coupler B-C translating with B; rocker D(1,0)-C(1,1) about D
  const int crank = gimbal::test::add_body(&m, "crank", bench::kBarMass, J, Vec3(0, 0.5, 0), up,
                                           wz.cross(Vec3(0, 0.5, 0)), wz);
  const int coupler = gimbal::test::add_body(&m, "coupler", bench::kBarMass, J, Vec3(0.5, 1, 0), Vec4(1, 0, 0, 0),
                                             wz.cross(Vec3(0, 1, 0)), Vec3::Zero());
  const int rocker = gimbal::test::add_body(&m, "rocker", bench::kBarMass, J, Vec3(1, 0.5, 0), up,
                                            wz.cross(Vec3(0, 0.5, 0)), wz);
  gimbal::test::add_joint(&m, "A", "revolute", gimbal::kGround, crank, Vec3(0, 0, 0));
  gimbal::test::add_joint(&m, "B", "revolute", crank, coupler, Vec3(0, 1, 0));
  gimbal::test::add_joint(&m, "C", "revolute", coupler, rocker, Vec3(1, 1, 0));
  gimbal::test::add_joint(&m, "D", "revolute", gimbal::kGround, rocker, Vec3(1, 0, 0));
  m.simulation.end_time = bench::kFourbarEndTime;
  m.simulation.frame_rate = bench::kFrameRate;
  m.simulation.tolerance = tol;
  m.simulation.abs_tolerance = atol_factor * tol;
  return m;
}

// Keeps only what the benchmark reports, so frame delivery costs what a run writer's would not.
class EnergySink : public gimbal::FrameSink {
 public:
  explicit EnergySink(int crank = -1, int coupler = -1, FILE* trace = nullptr)
      : crank_(crank), coupler_(coupler), trace_(trace) {}
  void on_frame(const gimbal::FrameData& f) override {
    const double E = f.kinetic + f.potential;
    if (frames == 0) E0 = E;
    max_dE = std::max(max_dE, std::fabs(E - E0));
    max_constraint = std::max(max_constraint, f.constraint_error);
    if (crank_ >= 0) {
      // rotation about z of a body: 2 atan2(e3, e0) with p = (e0, e1, e2, e3) at q[7b + 3 ...]
      const double raw = 2.0 * std::atan2(f.q[7 * crank_ + 6], f.q[7 * crank_ + 3]);
      const double a = frames == 0 ? raw : bench::unwrap(raw, crank_angle);
      if (frames > 0) {
        if (!(a < crank_angle)) monotonic = false;
        if (std::floor(a / M_PI) != std::floor(crank_angle / M_PI)) ++singular_passes;
      }
      crank_angle = a;
      const double c = 2.0 * std::atan2(f.q[7 * coupler_ + 6], f.q[7 * coupler_ + 3]);
      max_coupler_angle = std::max(max_coupler_angle, std::fabs(std::remainder(c, 2 * M_PI)));
      if (trace_) std::fprintf(trace_, "%.6f %.6e %.3e %.6f %.3e\n", f.t, E - E0, f.constraint_error, crank_angle, c);
    } else if (trace_) {
      std::fprintf(trace_, "%.6f %.6e %.3e\n", f.t, E - E0, f.constraint_error);
    }
    ++frames;
  }
  int frames = 0;
  double E0 = 0, max_dE = 0, max_constraint = 0;
  double crank_angle = 0, max_coupler_angle = 0;
  bool monotonic = true;
  int singular_passes = 0;

 private:
  int crank_, coupler_;
  FILE* trace_;
};

// Best wall and CPU time of `repeat` runs (wall: simulate()'s own wall_time_s, which includes
// assembly and partitioning; CPU: the process CPU time around simulate()); the other figures are
// the same in every run.
struct Timed {
  gimbal::SimulationResult result;
  double cpu = 0;
};

template <class MakeSink>
Timed best_of(const Model& m, int repeat, double end_time, MakeSink make_sink) {
  Timed best;
  for (int r = 0; r < repeat; ++r) {
    auto sink = make_sink();
    gimbal::SimulateOptions opt;
    opt.end_time = end_time;
    const double c0 = bench::cpu_now_s();
    gimbal::SimulationResult res = gimbal::simulate(m, opt, &sink);
    const double cpu = bench::cpu_now_s() - c0;
    if (r == 0 || res.wall_time_s < best.result.wall_time_s) best.result = res;
    if (r == 0 || cpu < best.cpu) best.cpu = cpu;
    if (!res.ok) break;
  }
  return best;
}

int run_chain(const bench::Args& a) {
  std::vector<bench::Row> rows;
  bench::print_header();
  for (double tol : a.tol) {
    for (int n : a.n) {
      const Model m = chain_model(n, tol, bench::kFrameRate, a.atol_factor, bench::kChainOmega * (1 + a.perturb));
      FILE* trace = a.trace.empty() ? nullptr : std::fopen(a.trace.c_str(), "a");
      if (trace) std::fprintf(trace, "# gimbal chain N=%d tol=%g: t E-E0 constraint_error\n", n, tol);
      EnergySink sink(-1, -1, trace);
      gimbal::SimulateOptions opt;
      opt.end_time = a.end_time;
      bench::Row row;
      const double c0 = bench::cpu_now_s();
      gimbal::SimulationResult res = gimbal::simulate(m, opt, &sink);  // warm-up, energy, counts
      row.cpu = bench::cpu_now_s() - c0;
      if (trace) std::fclose(trace);
      row.program = "gimbal";
      row.kase = "chain";
      row.n = n;
      row.tol = tol;
      row.ok = res.ok;
      row.steps = res.steps;
      row.rhs = res.rhs_evaluations;
      row.repartitions = res.repartitions;
      row.energy_error = sink.max_dE / bench::chain_energy_scale(n);
      row.constraint_error = sink.max_constraint;
      if (!res.ok) row.note = res.error;
      row.wall = res.wall_time_s;
      if (res.ok && a.repeat > 1) {
        const Timed b = best_of(m, a.repeat - 1, a.end_time, [] { return EnergySink(); });
        row.wall = std::min(row.wall, b.result.wall_time_s);
        row.cpu = std::min(row.cpu, b.cpu);
      }
      if (a.frames_off && res.ok) {
        // Frame output off: only the frames at t = 0 and the end (frame rate 1 / end time).
        const double end = a.end_time >= 0 ? a.end_time : m.simulation.end_time;
        const Model m2 = chain_model(n, tol, 1.0 / end, a.atol_factor, bench::kChainOmega * (1 + a.perturb));
        row.wall_frames_off = best_of(m2, a.repeat, a.end_time, [] { return EnergySink(); }).cpu;
      }
      bench::print_row(row);
      rows.push_back(row);
    }
  }
  bench::print_exponents("gimbal", rows, a.tol);
  return 0;
}

int run_fourbar(const bench::Args& a) {
  bench::print_header();
  bool all_ok = true;
  for (double tol : a.tol) {
    const Model m = fourbar_model(tol, a.atol_factor);
    FILE* trace = a.trace.empty() ? nullptr : std::fopen(a.trace.c_str(), "a");
    if (trace) std::fprintf(trace, "# gimbal fourbar tol=%g: t E-E0 constraint_error crank_angle coupler_angle\n", tol);
    EnergySink sink(0, 1, trace);
    gimbal::SimulateOptions opt;
    opt.end_time = a.end_time;
    const double c0 = bench::cpu_now_s();
    gimbal::SimulationResult res = gimbal::simulate(m, opt, &sink);
    const double cpu = bench::cpu_now_s() - c0;
    if (trace) std::fclose(trace);
    bench::Row row;
    row.cpu = cpu;
    row.program = "gimbal";
    row.kase = "fourbar";
    row.n = 3;
    row.tol = tol;
    row.ok = res.ok;
    row.steps = res.steps;
    row.rhs = res.rhs_evaluations;
    row.repartitions = res.repartitions;
    row.energy_error = sink.max_dE / std::fabs(sink.E0);
    row.constraint_error = sink.max_constraint;
    row.wall = res.wall_time_s;
    if (res.ok && a.repeat > 1) {
      const Timed b = best_of(m, a.repeat - 1, a.end_time, [] { return EnergySink(0, 1); });
      row.wall = std::min(row.wall, b.result.wall_time_s);
      row.cpu = std::min(row.cpu, b.cpu);
    }
    const bool branch_ok = sink.max_coupler_angle < 1e-3;
    char note[256];
    std::snprintf(note, sizeof note,
                  "E0=%.4f J; crank %s, end angle %.3f rad, %d singular passes; max|coupler angle| %.1e rad (%s); "
                  "%zu redundant rows dropped",
                  sink.E0, sink.monotonic ? "monotonic" : "NOT monotonic", sink.crank_angle, sink.singular_passes,
                  sink.max_coupler_angle, branch_ok ? "parallelogram branch" : "BRANCH SWITCH", res.redundant.size());
    row.note = res.ok ? note : res.error + " | " + note;
    all_ok = all_ok && res.ok && branch_ok && sink.monotonic;
    bench::print_row(row);
  }
  return all_ok ? 0 : 1;
}

// Resident memory of this process (MiB), from /proc/self/statm.
double rss_mib() {
  long pages_total = 0, pages_resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
  std::fclose(f);
  return double(pages_resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// The long run's frames: energy and constraint error as EnergySink, and the resident memory
// every 100 frames (it must stay flat: nothing in the step loop or per frame allocates).
class LongRunSink : public gimbal::FrameSink {
 public:
  void on_frame(const gimbal::FrameData& f) override {
    energy.on_frame(f);
    if (energy.frames % 100 == 1) samples.push_back({f.t, rss_mib(), energy.max_constraint});
  }
  struct Sample { double t, rss, max_constraint; };
  EnergySink energy;
  std::vector<Sample> samples;
};

// 64-link chain (by default) for about a million steps: prints the memory and error samples, then
// one line with the figures that results.md records.
int run_longrun(const bench::Args& a) {
  const int n = a.n.size() == 8 ? 64 : a.n[0];  // the default list means "not given"
  const double tol = a.tol.size() == 2 ? 1e-6 : a.tol[0];
  if (a.end_time <= 0) {
    std::fprintf(stderr, "longrun: give --end T (simulated seconds; N = 64 takes about 1600 steps per second)\n");
    return 2;
  }
  const Model m = chain_model(n, tol, 10.0, a.atol_factor, bench::kChainOmega);
  LongRunSink sink;
  gimbal::SimulateOptions opt;
  opt.end_time = a.end_time;
  const double rss0 = rss_mib(), c0 = bench::cpu_now_s();
  const gimbal::SimulationResult res = gimbal::simulate(m, opt, &sink);
  const double cpu = bench::cpu_now_s() - c0;
  std::printf("# t_s rss_MiB max_constraint_error_so_far (every 100 frames at 10 frames/s)\n");
  const size_t stride = std::max<size_t>(1, sink.samples.size() / 40);
  for (size_t k = 0; k < sink.samples.size(); k += stride)
    std::printf("%10.1f %9.2f %10.2e\n", sink.samples[k].t, sink.samples[k].rss, sink.samples[k].max_constraint);
  // flat: the largest resident size after the first tenth of the run against the one at that point
  double rss_tenth = 0, rss_max_after = 0;
  for (const auto& s : sink.samples) {
    if (s.t <= 0.1 * a.end_time) rss_tenth = s.rss;
    else rss_max_after = std::max(rss_max_after, s.rss);
  }
  std::printf("longrun N=%d tol=%.0e end=%g s: %s, %ld steps, %ld rhs, %ld repartitions, %d frames, cpu %.1f s; "
              "rss before %.1f MiB, at 10%% %.1f MiB, max after %.1f MiB (growth %.2f MiB); "
              "max constraint error %.2e; energy error %.2e (of M g L / 2)\n",
              n, tol, a.end_time, res.ok ? "ok" : ("FAILED: " + res.error).c_str(), res.steps, res.rhs_evaluations,
              res.repartitions, sink.energy.frames, cpu, rss0, rss_tenth, rss_max_after, rss_max_after - rss_tenth,
              sink.energy.max_constraint, sink.energy.max_dE / bench::chain_energy_scale(n));
  return res.ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) { std::fprintf(stderr, "%s", kUsage); return 2; }
  const std::string cmd = argv[1];
  bench::Args a = bench::parse_args(argc, argv, 2, kUsage);
  if (cmd == "chain") return run_chain(a);
  if (cmd == "fourbar") return run_fourbar(a);
  if (cmd == "longrun") return run_longrun(a);
  std::fprintf(stderr, "%s", kUsage);
  return 2;
}
