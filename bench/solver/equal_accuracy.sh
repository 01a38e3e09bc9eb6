#!/usr/bin/env bash
# Gimbal against Simbody on the 128-link chain at equal accuracy, over an ensemble of initial
# states that differ at rounding level. See bench/README.md, "Equal accuracy".
#
#   bench/solver/equal_accuracy.sh [BUILD_DIR]      (default: build-bench next to bench/)
#   knobs: ROUNDS=3 (timing: best CPU time of this many runs per case)
#          PERTURB="0 1e-15 -1e-15 2e-15 -2e-15" (the chain's spin rate x (1 + EPS), one member each)
#          GIMBAL_TOLS="1e-3 1e-4 1e-5 1e-6 1e-7 1e-8"  SIMBODY_TOLS="1e-4 1e-5 1e-6 1e-7 1e-8 1e-9"
#          GIMBAL_ARGS="" (e.g. "--atol-factor 1" for atol = tol; default: the solver's atol = 1e-3 tol)
#
# Why an ensemble: the chain whips, and Gimbal's largest energy error over the run moves by up to
# 4x (and its step count by 20 %) when the initial spin rate changes by 1e-15 relative, or when
# any rounding in the solver changes. The exact, symmetric initial state gave unusually small
# errors at some tolerances. Simbody's results do not move with these perturbations; it runs the
# same ensemble. Per tolerance: the energy error is the geometric mean over the members, the CPU
# time the median over the members of each member's best of ROUNDS; the ratio interpolates
# Simbody's (energy error, CPU) curve log-log at Gimbal's energy error. Runs are interleaved
# (every round goes through all cases of both programs) so that both see the same machine.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build-bench}"
ROUNDS="${ROUNDS:-3}"
PERTURB="${PERTURB:-0 1e-15 -1e-15 2e-15 -2e-15}"
GIMBAL_TOLS="${GIMBAL_TOLS:-1e-3 1e-4 1e-5 1e-6 1e-7 1e-8}"
SIMBODY_TOLS="${SIMBODY_TOLS:-1e-4 1e-5 1e-6 1e-7 1e-8 1e-9}"
GIMBAL_ARGS="${GIMBAL_ARGS:-}"
gimbal="$build/bench/gimbal_bench"
simbody="$build/bench/simbody_bench"
for p in "$gimbal" "$simbody"; do
  [[ -x "$p" ]] || { echo "no $p: build both (bench/README.md)" >&2; exit 2; }
done
raw="$(mktemp)"
trap 'rm -f "$raw"' EXIT

echo "# equal accuracy, 128-link chain  $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "# machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/^Mem:/{print $2 " GiB"}')"
if git -C "$root" rev-parse --git-dir >/dev/null 2>&1; then
  echo "# gimbal: $root at $(git -C "$root" log -1 --format='%h %s')$(git -C "$root" diff --quiet HEAD -- solver || echo ' (solver/ has uncommitted changes)')"
fi
echo "# rounds: $ROUNDS  members (spin-rate perturbation): $PERTURB  gimbal args: ${GIMBAL_ARGS:-(none: atol = 1e-3 tol)}"
echo "# load before: $(uptime | sed 's/.*load average/load average/')"
for r in $(seq 1 "$ROUNDS"); do
  for p in $PERTURB; do
    for t in $SIMBODY_TOLS; do
      "$simbody" chain --n 128 --tol "$t" --repeat 1 --perturb "$p" | awk -v p="$p" '$1 == "simbody" && $2 == "chain" { print "S", p, $4, $6, $8, $9, $11 }' >> "$raw"
    done
    for t in $GIMBAL_TOLS; do
      # shellcheck disable=SC2086
      "$gimbal" chain --n 128 --tol "$t" --repeat 1 --perturb "$p" $GIMBAL_ARGS | awk -v p="$p" '$1 == "gimbal" && $2 == "chain" { print "G", p, $4, $6, $8, $9, $11 }' >> "$raw"
    done
  done
done
echo "# load after: $(uptime | sed 's/.*load average/load average/')"
echo
# raw rows: code perturbation tol cpu_s steps rhs energy_error
awk '
  function median(a, n,   i, j, t) {  # sorts a[1..n] in place
    for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t }
    return n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1])
  }
  { k = $1 " " $3 " " $2
    if (!(k in best) || $4 < best[k]) best[k] = $4
    err[k] = $7; steps[k] = $5; rhs[k] = $6
    if (!(($1 " " $3) in seen)) { seen[$1 " " $3] = 1; order[$1, ++count[$1]] = $3 } }
  END {
    for (c = 1; c <= 2; c++) {
      code = c == 1 ? "S" : "G"
      printf "## %s\n", code == "S" ? "Simbody 3.7 (RungeKuttaMerson, accuracy = tol)" : "Gimbal (CVODE Adams)"
      printf "%7s %6s %12s %12s %12s %9s %9s %9s\n", "tol", "members", "dE_geomean", "dE_min", "dE_max", "steps_med", "rhs_med", "cpu_med"
      for (i = 1; i <= count[code]; i++) {
        t = order[code, i]; n = 0; lsum = 0; emin = 1e300; emax = 0
        for (k in best) { split(k, f, " "); if (f[1] != code || f[2] != t) continue
          n++; cpu[n] = best[k]; st[n] = steps[k]; rh[n] = rhs[k]; lsum += log(err[k])
          if (err[k] < emin) emin = err[k]; if (err[k] > emax) emax = err[k] }
        ge = exp(lsum / n); cm = median(cpu, n); sm = median(st, n); rm = median(rh, n)
        E[code, i] = ge; T[code, i] = cm
        printf "%7s %6d %12.3e %12.3e %12.3e %9d %9d %9.4f\n", t, n, ge, emin, emax, sm, rm, cm
      }
      print ""
    }
    print "## Ratio at equal accuracy (Simbody CPU time at Gimbal'"'"'s energy error, log-log interpolated)"
    printf "%7s %12s %9s %9s %7s\n", "tol", "gimbal_dE", "g_cpu_s", "s_cpu_s", "ratio"
    for (i = 1; i <= count["G"]; i++) {
      x = log(E["G", i]); s = ""
      for (j = 1; j < count["S"]; j++) {
        e1 = log(E["S", j]); e2 = log(E["S", j + 1])
        if ((x <= e1 && x >= e2) || (x >= e1 && x <= e2)) {
          s = exp(log(T["S", j]) + (log(T["S", j + 1]) - log(T["S", j])) * (x - e1) / (e2 - e1)); break }
      }
      if (s == "") printf "%7s %12.3e %9.4f %9s %7s\n", order["G", i], E["G", i], T["G", i], "outside", "-"
      else printf "%7s %12.3e %9.4f %9.4f %7.2f\n", order["G", i], E["G", i], T["G", i], s, s / T["G", i]
    }
  }' "$raw"
