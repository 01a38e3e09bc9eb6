#!/bin/sh
# Writes this case's run directory from the real solver (run from the repository root, after a
# build): the render goldens FlexibleBeamFromSolverAtMagnify{0,1,50} read it. Commit the result
# and rewrite the baselines with GIMBAL_UPDATE_GOLDEN=1 build/tests/render_golden_test.
set -e
here=tests/golden/cases/flexible_solver
tmp=$(mktemp -d)
build/gimbal simulate "$here/scene.yaml" -o "$tmp/run" -q
cp "$tmp/run/model.json" "$tmp/run/trajectory.csv" "$tmp/run/summary.json" "$here/"
rm -rf "$tmp"
