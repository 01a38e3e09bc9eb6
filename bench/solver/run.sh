#!/usr/bin/env bash
# Solver benchmark in one run: the Gimbal and (when built) the Simbody tables for the N-link chain
# and the parallelogram four-bar at tolerance 1e-6 and 1e-9, then the time ratio per case and a
# work-precision comparison on the 128-link chain (time at equal energy error). See bench/README.md.
#
#   bench/solver/run.sh [BUILD_DIR]        (default: build-bench next to bench/)
#   REPEAT=3 NLIST=1,2,4,8,16,32,64,128 TOLS=1e-6,1e-9 bench/solver/run.sh
#   MAIN=0: skip the main tables.  WP=1 WP_REPEAT=1 WP_TOLS=1e-4,...,1e-8 (Gimbal) SIMBODY_WP_TOLS=1e-3,...,1e-10: the sweep (WP=0: skip)
#   WP_TOLS_ATOL_EQ=1e-5,...,1e-9: a second Gimbal sweep with atol = tol
# Gimbal runs at the solver's default absolute tolerance (1e-3 tol, what a scene that gives only
# `tolerance` gets) unless said otherwise.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build-bench}"
REPEAT="${REPEAT:-3}"
NLIST="${NLIST:-1,2,4,8,16,32,64,128}"
TOLS="${TOLS:-1e-6,1e-9}"
WP="${WP:-1}"
MAIN="${MAIN:-1}"
WP_TOLS="${WP_TOLS:-1e-4,1e-5,1e-6,1e-7,1e-8}"
SIMBODY_WP_TOLS="${SIMBODY_WP_TOLS:-1e-3,1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10}"
WP_REPEAT="${WP_REPEAT:-1}"
WP_TOLS_ATOL_EQ="${WP_TOLS_ATOL_EQ:-1e-5,1e-6,1e-7,1e-8,1e-9}"
gimbal="$build/bench/gimbal_bench"
simbody="$build/bench/simbody_bench"
if [[ ! -x "$gimbal" ]]; then
  echo "no $gimbal: build it first (bench/README.md)" >&2
  exit 2
fi
have_simbody=0
[[ -x "$simbody" ]] && have_simbody=1

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

echo "# solver benchmark  $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "# machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/^Mem:/{print $2 " GiB"}')"
# The sources the build was configured from (a checkout, or an exported snapshot with a SNAPSHOT note).
src="$(sed -n 's/^gimbal_SOURCE_DIR:STATIC=//p' "$build/CMakeCache.txt" 2>/dev/null)"
src="${src:-$root}"
if git -C "$src" rev-parse --git-dir >/dev/null 2>&1; then
  echo "# gimbal: $src at $(git -C "$src" log -1 --format='%h %s')$(git -C "$src" diff --quiet HEAD -- solver || echo ' (solver/ has uncommitted changes)')"
else
  echo "# gimbal: $src (not a git checkout) $(cat "$src/SNAPSHOT" 2>/dev/null)"
fi
echo "# repeat (best of): $REPEAT   N: $NLIST   tol: $TOLS"
echo "# load before: $(uptime | sed 's/.*load average/load average/')"
echo

if [[ $MAIN == 1 ]]; then
echo "## Gimbal (CVODE Adams, rtol = tol, atol = 1e-3 tol: the solver's default)"
"$gimbal" chain --n "$NLIST" --tol "$TOLS" --repeat "$REPEAT" --frames-off | tee "$out/g_chain"
"$gimbal" fourbar --tol "$TOLS" --repeat "$REPEAT" | tee "$out/g_fourbar" || true
echo "# load: $(uptime | sed 's/.*load average/load average/')"
echo
if [[ $have_simbody == 1 ]]; then
  echo "## Simbody 3.7 (RungeKuttaMerson, accuracy = tol)"
  "$simbody" chain --n "$NLIST" --tol "$TOLS" --repeat "$REPEAT" | tee "$out/s_chain"
  "$simbody" fourbar --tol "$TOLS" --repeat "$REPEAT" | tee "$out/s_fourbar"
  echo "# load: $(uptime | sed 's/.*load average/load average/')"
  echo
  echo "## Ratio at equal tolerance setting (Simbody time / Gimbal time; > 1: Gimbal faster; CPU and wall)"
  printf '%-8s %4s %7s %9s %9s %7s %9s %9s %7s %11s %11s\n' case N tol g_cpu_s s_cpu_s cpu_x g_wall_s s_wall_s wall_x gimbal_dE simbody_dE
  awk '$1 == "gimbal" && $2 != "exponent" { k = $2 " " $3 " " $4; gw[k] = $5; gc[k] = $6; ge[k] = $11 }
       $1 == "simbody" && $2 != "exponent" { k = $2 " " $3 " " $4; if (k in gw)
         printf "%-8s %4s %7s %9.4f %9.4f %7.2f %9.4f %9.4f %7.2f %11s %11s\n", $2, $3, $4, gc[k], $6, $6 / gc[k], gw[k], $5, $5 / gw[k], ge[k], $11 }' \
    "$out/g_chain" "$out/g_fourbar" "$out/s_chain" "$out/s_fourbar"
  echo
fi
fi  # MAIN

if [[ $WP == 1 ]]; then
  echo "## Work-precision, 128-link chain (best of $WP_REPEAT): time against energy error"
  "$gimbal" chain --n 128 --tol "$WP_TOLS" --repeat "$WP_REPEAT" | grep -v exponent | tee "$out/g_wp"
  if [[ $have_simbody == 1 ]]; then
    "$simbody" chain --n 128 --tol "$SIMBODY_WP_TOLS" --repeat "$WP_REPEAT" | grep -v exponent | tail -n +2 | tee "$out/s_wp"
    # Simbody's (log dE, log t) curve, sorted by dE; each Gimbal point looks up its dE on it.
    awk '$1 == "simbody" { print $11, $6 }' "$out/s_wp" | sort -g > "$out/s_curve"
    ratio_table() {
      printf '%7s %11s %10s %10s %7s\n' tol gimbal_dE g_cpu_s s_cpu_s ratio
      awk 'NR == FNR { e[n] = log($1); t[n] = log($2); n++; next }
           $1 == "gimbal" { x = log($11); s = "";
             for (i = 0; i + 1 < n; i++) if (x >= e[i] && x <= e[i + 1] && e[i + 1] > e[i]) {
               s = exp(t[i] + (t[i + 1] - t[i]) * (x - e[i]) / (e[i + 1] - e[i])); break }
             if (s == "") printf "%7s %11s %10.4f %10s %7s\n", $4, $11, $6, "outside", "-";
             else printf "%7s %11s %10.4f %10.4f %7.2f\n", $4, $11, $6, s, s / $6 }' "$out/s_curve" "$1"
    }
    echo
    echo "## Ratio at equal accuracy (Simbody CPU time at Gimbal's energy error, log-log interpolated; Gimbal at its default atol = 1e-3 tol)"
    ratio_table "$out/g_wp"
    echo
    echo "## The same with Gimbal at atol = tol"
    "$gimbal" chain --n 128 --tol "$WP_TOLS_ATOL_EQ" --repeat "$WP_REPEAT" --atol-factor 1 | grep -v exponent | tail -n +2 | tee "$out/g_wp2"
    ratio_table "$out/g_wp2"
  fi
  echo "# load after: $(uptime | sed 's/.*load average/load average/')"
fi
