#!/usr/bin/env bash
# Times `gimbal run` (simulate, render at the scene's 1280x720, encode, strip, plots) of the
# paper's applications, one after the other, with the load average before and after each.
# Usage: bash bench/scenes/run.sh [build/gimbal] [out-folder]   (results: bench/scenes/results.md)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
gimbal="${1:-$root/build/gimbal}"
out="${2:-$root/runs/bench}"
mkdir -p "$out"
for scene in parachute aircraft truck; do
  rm -rf "$out/$scene"
  echo "# $scene: $(uptime)"
  /usr/bin/time -f "$scene: %e s wall, %U s user, %S s sys (children included)" \
    "$gimbal" run "$root/scenes/$scene.yaml" -o "$out/$scene" -q
  "$gimbal" simulate "$root/scenes/$scene.yaml" -o "$out/$scene-sim" -q
  python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print('  simulate alone:', s.get('wall_time_s', s.get('cpu_time_s', '?')), 's;', s.get('steps','?'), 'steps')" "$out/$scene-sim/summary.json" 2>/dev/null || true
done
echo "# after: $(uptime)"
