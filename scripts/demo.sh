#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs an example scene end to end
# (simulate, then render, encode and strip when the render stage is built) into runs/<scene>/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
scene="${1:-$root/scenes/parachute.yaml}"
name="$(basename "$scene" .yaml)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
"$root/build/gimbal" run "$scene" -o "$root/runs/$name"
echo "demo: results in runs/$name/"
