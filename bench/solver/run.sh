#!/usr/bin/env bash
# Solver benchmark in one run: the Gimbal and (when built) the Simbody tables for the N-link chain
# and the parallelogram four-bar at tolerance 1e-6 and 1e-9, then the time ratio per case and a
# work-precision comparison on the 128-link chain (time at equal energy error). See bench/README.md.
#
#   bench/solver/run.sh [BUILD_DIR]        (default: build-bench next to bench/)
#   REPEAT=3 NLIST=1,2,4,8,16,32,64,128 TOLS=1e-6,1e-9 bench/solver/run.sh
#   WP=1 WP_REPEAT=1 WP_TOLS=1e-6,...,1e-9 (Gimbal) SIMBODY_WP_TOLS=1e-3,...,1e-10: the sweep (WP=0: skip)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build-bench}"
REPEAT="${REPEAT:-3}"
NLIST="${NLIST:-1,2,4,8,16,32,64,128}"
TOLS="${TOLS:-1e-6,1e-9}"
WP="${WP:-1}"
WP_TOLS="${WP_TOLS:-1e-6,1e-7,1e-8,1e-9}"
SIMBODY_WP_TOLS="${SIMBODY_WP_TOLS:-1e-3,1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10}"
WP_REPEAT="${WP_REPEAT:-1}"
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
echo "# gimbal: $(git -C "$root" log -1 --format='%h %s' 2>/dev/null || echo '?')$(git -C "$root" diff --quiet HEAD -- solver 2>/dev/null || echo ' (solver/ modified)')"
echo "# repeat (best of): $REPEAT   N: $NLIST   tol: $TOLS"
echo "# load before: $(uptime | sed 's/.*load average/load average/')"
echo

echo "## Gimbal (CVODE Adams, rtol = atol = tol)"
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
  echo "## Ratio at equal tolerance setting (Simbody wall / Gimbal wall; > 1: Gimbal faster)"
  printf '%-8s %4s %7s %10s %10s %7s %11s %11s\n' case N tol gimbal_s simbody_s ratio gimbal_dE simbody_dE
  awk 'FNR == 1 { f++ } $1 == "gimbal" && $2 != "exponent" { g[$2 " " $3 " " $4] = $5; ge[$2 " " $3 " " $4] = $10 }
       $1 == "simbody" && $2 != "exponent" { k = $2 " " $3 " " $4; if (k in g) printf "%-8s %4s %7s %10.4f %10.4f %7.2f %11s %11s\n", $2, $3, $4, g[k], $5, $5 / g[k], ge[k], $10 }' \
    "$out/g_chain" "$out/g_fourbar" "$out/s_chain" "$out/s_fourbar"
  echo
fi

if [[ $WP == 1 ]]; then
  echo "## Work-precision, 128-link chain (best of $WP_REPEAT): wall time against energy error"
  "$gimbal" chain --n 128 --tol "$WP_TOLS" --repeat "$WP_REPEAT" | grep -v exponent | tee "$out/g_wp"
  if [[ $have_simbody == 1 ]]; then
    "$simbody" chain --n 128 --tol "$SIMBODY_WP_TOLS" --repeat "$WP_REPEAT" | grep -v exponent | tail -n +2 | tee "$out/s_wp"
    echo
    echo "## Ratio at equal accuracy (Simbody time at Gimbal's energy error, log-log interpolated)"
    printf '%7s %11s %10s %10s %7s\n' tol gimbal_dE gimbal_s simbody_s ratio
    # Simbody's (log dE, log t) curve, sorted by dE; each Gimbal point looks up its dE on it.
    awk '$1 == "simbody" { print $10, $5 }' "$out/s_wp" | sort -g > "$out/s_curve"
    awk 'NR == FNR { e[n] = log($1); t[n] = log($2); n++; next }
         $1 == "gimbal" { x = log($10); s = "";
           for (i = 0; i + 1 < n; i++) if (x >= e[i] && x <= e[i + 1] && e[i + 1] > e[i]) {
             s = exp(t[i] + (t[i + 1] - t[i]) * (x - e[i]) / (e[i + 1] - e[i])); break }
           if (s == "") printf "%7s %11s %10.4f %10s %7s\n", $4, $10, $5, "outside", "-";
           else printf "%7s %11s %10.4f %10.4f %7.2f\n", $4, $10, $5, s, s / $5 }' "$out/s_curve" "$out/g_wp"
  fi
  echo "# load after: $(uptime | sed 's/.*load average/load average/')"
fi
