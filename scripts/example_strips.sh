#!/usr/bin/env bash
# The README's strips of the paper's applications: runs each scene (unless RUN exists), then
# `gimbal strip` with the times and view of the scene's render.strip, into docs/images/<scene>_strip.png.
# Usage: bash scripts/example_strips.sh [scene ...]   (default: parachute aircraft)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
gimbal="$root/build/gimbal"
mkdir -p "$root/docs/images"
for name in "${@:-parachute aircraft}"; do
  for scene in $name; do
    run="$root/runs/$scene"
    [ -f "$run/trajectory.csv" ] || "$gimbal" simulate "$root/scenes/$scene.yaml" -o "$run" -q
    args=$(python3 - "$run/model.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["render"].get("strip", {})
out = []
if "times" in s: out += ["--times", ",".join(repr(float(t)) for t in s["times"])]
elif "count" in s: out += ["--count", str(s["count"])]
if "view" in s: out += ["--view", s["view"]]
print(" ".join(out))
PY
)
    # shellcheck disable=SC2086
    "$gimbal" strip "$run" $args -o "$root/docs/images/${scene}_strip.png" -q
    echo "docs/images/${scene}_strip.png"
  done
done
