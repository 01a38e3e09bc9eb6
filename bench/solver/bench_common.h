#pragma once
// Shared by the Gimbal and the Simbody benchmark programs: the two models' numbers, command-line
// parsing, the least-squares cost-growth exponent and the table format. Header-only and free of
// Gimbal and Simbody types, so both programs describe exactly the same problems.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

namespace bench {

// ---- the N-link spatial chain ----------------------------------------------------------------
// N uniform boxes 0.1 x 0.1 x 1 m, 1 kg, long axis = body x; joint k (spherical) at x = k, body k's
// CM at x = k + 0.5; the chain turns rigidly at 0.1 rad/s about +z through the origin; gravity
// 9.81 in -z; 5 s.
constexpr double kChainMass = 1.0;
constexpr double kChainLength = 1.0, kChainWidth = 0.1;
constexpr double kChainJxx = kChainMass * (kChainWidth * kChainWidth + kChainWidth * kChainWidth) / 12.0;
constexpr double kChainJyy = kChainMass * (kChainLength * kChainLength + kChainWidth * kChainWidth) / 12.0;
constexpr double kChainJzz = kChainJyy;
constexpr double kChainOmega = 0.1;  // rad/s about +z
constexpr double kGravity = 9.81;
constexpr double kChainEndTime = 5.0;
// Energy scale of the chain: E0 is tiny (only the slow spin; potential 0 at z = 0), so the energy
// error is reported relative to M g L / 2 = N * 1 kg * 9.81 * N m / 2, the potential released when
// the chain's CM drops by half its length (the order of the energy that flows during the run).
inline double chain_energy_scale(int n) { return n * kChainMass * kGravity * n * kChainLength / 2.0; }

// ---- the parallelogram four-bar --------------------------------------------------------------
// Three moving bars 1 m, 1 kg (thin rods: Jzz = Jyy = m L^2 / 12, Jxx = 1e-4 about the long body x
// axis), ground link 1 m: crank A(0,0)-B(0,1), coupler B(0,1)-C(1,1), rocker D(1,0)-C(1,1); revolute
// joints about z; the crank starts vertical at -1 rad/s (the coupler translates at 1 m/s along +x,
// the rocker turns at -1 rad/s); gravity (0, -9.81, 0); 10 s. Energy error relative to |E0| with the
// potential zero at y = 0 (E0 = 0.8333 + 19.62 = 20.45 J).
constexpr double kBarMass = 1.0, kBarLength = 1.0;
constexpr double kBarJlong = 1e-4;
constexpr double kBarJ = kBarMass * kBarLength * kBarLength / 12.0;
constexpr double kCrankOmega = -1.0;
constexpr double kFourbarEndTime = 10.0;

constexpr double kFrameRate = 30.0;

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time of this process: on a shared machine (more runnable processes than cores) it is far less
// disturbed by the other load than the wall time, so the ratios are taken on it.
inline double cpu_now_s() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Cost-growth exponent: least squares slope of log(time) against log(N) over the points with N >= nmin.
inline double growth_exponent(const std::vector<int>& n, const std::vector<double>& t, int nmin = 8) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    if (n[i] < nmin || !(t[i] > 0)) continue;
    const double x = std::log(static_cast<double>(n[i])), y = std::log(t[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y; ++k;
  }
  if (k < 2) return NAN;
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// Wrap-free angle tracking: the continuous angle nearest `previous` that equals `raw` mod 2 pi.
inline double unwrap(double raw, double previous) {
  const double two_pi = 2.0 * M_PI;
  return raw + two_pi * std::round((previous - raw) / two_pi);
}

// Minimal argument parsing: --n 1,2,4  --tol 1e-6,1e-9  --repeat 3  --end 5  --frames-off  --trace FILE
//   --atol-factor F (Gimbal: absolute tolerance = F x tol; by default the solver's own, 1e-3 tol)
//   --perturb EPS (the chain's spin rate x (1 + EPS): equal-accuracy measurements average over
//   rounding-level changes of the initial state, see bench/README.md)
struct Args {
  std::vector<int> n = {1, 2, 4, 8, 16, 32, 64, 128};
  std::vector<double> tol = {1e-6, 1e-9};
  int repeat = 3;
  double end_time = -1;  // < 0: the model's
  bool frames_off = false;  // also time each case with frame output off
  std::string integrator;   // simbody: rkm (default) | rk3 | rkf | cpodes
  std::string trace;        // file: t, E - E0, constraint error (and four-bar angles) per frame, first run
  double atol_factor = 0.0;  // gimbal: abs_tolerance = atol_factor * tol (0: the solver's default, 1e-3 tol)
  double perturb = 0.0;      // chain: spin rate kChainOmega x (1 + perturb)
};

inline std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  size_t a = 0;
  while (a <= s.size()) {
    const size_t b = s.find(',', a);
    out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return out;
}

inline Args parse_args(int argc, char** argv, int first, const char* usage) {
  Args a;
  for (int i = first; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n%s", k.c_str(), usage); std::exit(2); }
      return argv[++i];
    };
    if (k == "--n") { a.n.clear(); for (auto& s : split(value())) a.n.push_back(std::atoi(s.c_str())); }
    else if (k == "--tol") { a.tol.clear(); for (auto& s : split(value())) a.tol.push_back(std::atof(s.c_str())); }
    else if (k == "--repeat") a.repeat = std::max(1, std::atoi(value().c_str()));
    else if (k == "--end") a.end_time = std::atof(value().c_str());
    else if (k == "--frames-off") a.frames_off = true;
    else if (k == "--integrator") a.integrator = value();
    else if (k == "--trace") a.trace = value();
    else if (k == "--atol-factor") a.atol_factor = std::atof(value().c_str());
    else if (k == "--perturb") a.perturb = std::atof(value().c_str());
    else if (k == "-h" || k == "--help") { std::printf("%s", usage); std::exit(0); }
    else { std::fprintf(stderr, "unknown option %s\n%s", k.c_str(), usage); std::exit(2); }
  }
  return a;
}

// One table row. The first word ("chain"/"fourbar") and the program tag let run.sh join the two
// programs' rows on (case, N, tol).
struct Row {
  std::string program, kase;
  int n = 0;
  double tol = 0;
  double wall = 0, cpu = 0, wall_frames_off = -1;  // best of K each; frames off: CPU time
  long steps = 0, rhs = 0, repartitions = 0;
  double energy_error = 0, constraint_error = 0;
  bool ok = true;
  std::string note;
};

inline void print_header() {
  std::printf("%-8s %-8s %4s %7s %10s %10s %10s %8s %9s %5s %10s %10s  %s\n", "program", "case", "N", "tol",
              "wall_s", "cpu_s", "cpu_nofr", "steps", "rhs", "repar", "energy_err", "constr_err", "note");
}

inline void print_row(const Row& r) {
  char off[32];
  if (r.wall_frames_off >= 0) std::snprintf(off, sizeof off, "%10.4f", r.wall_frames_off);
  else std::snprintf(off, sizeof off, "%10s", "-");
  std::printf("%-8s %-8s %4d %7.0e %10.4f %10.4f %s %8ld %9ld %5ld %10.2e %10.2e  %s%s\n", r.program.c_str(),
              r.kase.c_str(), r.n, r.tol, r.wall, r.cpu, off, r.steps, r.rhs, r.repartitions, r.energy_error,
              r.constraint_error, r.ok ? "" : "FAILED ", r.note.c_str());
  std::fflush(stdout);
}

inline void print_exponents(const std::string& program, const std::vector<Row>& rows, const std::vector<double>& tols) {
  for (double tol : tols) {
    std::vector<int> n;
    std::vector<double> t, w, per_rhs, rhs;
    for (const auto& r : rows)
      if (r.tol == tol && r.kase == "chain" && r.ok) {
        n.push_back(r.n);
        t.push_back(r.cpu);
        w.push_back(r.wall);
        per_rhs.push_back(r.rhs > 0 ? r.cpu / r.rhs : 0);
        rhs.push_back(static_cast<double>(r.rhs));
      }
    // The total growth splits into the cost of one right-hand side (the solver's linear algebra)
    // and the number of them (the dynamics and the integrator).
    std::printf("%-8s exponent tol=%.0e: cpu ~ N^%.2f, wall ~ N^%.2f (least squares of log t vs log N, N >= 8); "
                "cpu per rhs ~ N^%.2f, rhs count ~ N^%.2f\n",
                program.c_str(), tol, growth_exponent(n, t), growth_exponent(n, w), growth_exponent(n, per_rhs),
                growth_exponent(n, rhs));
  }
}

}  // namespace bench
