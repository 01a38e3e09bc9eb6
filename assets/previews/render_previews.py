#!/usr/bin/env python3
"""Preview renders of the assets with the real renderer: side, front and iso views side by side.

    python3 assets/previews/render_previews.py --gimbal build/gimbal --out /tmp/previews [--size 1500x450]

For each asset (a body's group of mesh files, assets/meshes/manifest.json) writes a one-body
scene welded to the ground, runs `gimbal simulate` and `gimbal render --view side+front+iso`,
and copies the frame to OUT/<asset>.png; then does the same for the assembled scenes of this
folder (aircraft.yaml, truck.yaml, parachute.yaml) into OUT/assembled_<name>.png.
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
MESHES = HERE.parent / "meshes"

# One entry per body: the mesh files it draws (in its own frame).
GROUPS = {
    "aircraft": ["aircraft_airframe", "aircraft_glass", "aircraft_trim", "aircraft_propeller"],
    "aircraft_wheel": ["aircraft_wheel_tire", "aircraft_wheel_hub"],
    "gear_cylinder_main": ["gear_cylinder_main"], "gear_cylinder_nose": ["gear_cylinder_nose"],
    "gear_piston_main": ["gear_piston_main"], "gear_piston_nose": ["gear_piston_nose"],
    "truck_cab": ["truck_cab", "truck_cab_glass", "truck_cab_trim", "truck_cab_lamps"],
    "truck_box": ["truck_box", "truck_box_frame"],
    "truck_axle_front": ["truck_axle_front"], "truck_axle_rear": ["truck_axle_rear"],
    "truck_wheel": ["truck_wheel_tire", "truck_wheel_rim"], "truck_link": ["truck_link"], "runway_bump": ["runway_bump"],
    "canopy_panel": ["canopy_panel"], "parachute_plate": ["parachute_plate"],
    "parachute_link": ["parachute_link"], "parachute_crate": ["parachute_crate"],
}


def scene_text(name, files, manifest, size):
    visuals = "\n".join(f'      - {{mesh: {{file: "{MESHES / f}.obj"}}, color: "{manifest[f]["color"]}"}}' for f in files)
    return f"""format: gimbal-scene/1
name: {name}
bodies:
  - name: {name}
    mass: 1
    inertia: [1, 1, 1]
    visual:
{visuals}
joints:
  - {{name: weld, type: fixed, body1: ground, body2: {name}, at: [0, 0, 0]}}
simulation: {{end_time: 0.1, frame_rate: 10}}
render: {{size: [{size[0]}, {size[1]}]}}
"""


def render(gimbal, scene, run, png, size):
    for cmd in ([gimbal, "simulate", str(scene), "-o", str(run)],
                [gimbal, "render", str(run), "--view", "side+front+iso", "--size", f"{size[0]}x{size[1]}",
                 "--from", "0", "--to", "0", "--no-overlay", "-q"]):
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    shutil.copyfile(run / "frames" / "side+front+iso" / "000000.png", png)
    print(png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gimbal", default="build/gimbal")
    ap.add_argument("--out", required=True)
    ap.add_argument("--size", default="1500x450")
    ap.add_argument("--only", nargs="*", help="asset or assembled names to render (default all)")
    a = ap.parse_args()
    size = tuple(int(v) for v in a.size.split("x"))
    out = pathlib.Path(a.out)
    (out / "scenes").mkdir(parents=True, exist_ok=True)
    manifest = json.loads((MESHES / "manifest.json").read_text())
    for name, files in GROUPS.items():
        if a.only and name not in a.only: continue
        scene = out / "scenes" / f"{name}.yaml"
        scene.write_text(scene_text(name, files, manifest, size))
        render(a.gimbal, scene, out / "runs" / name, out / f"{name}.png", size)
    for scene in sorted(HERE.glob("*.yaml")):
        if a.only and f"assembled_{scene.stem}" not in a.only: continue
        render(a.gimbal, scene, out / "runs" / f"assembled_{scene.stem}", out / f"assembled_{scene.stem}.png", size)
    return 0


if __name__ == "__main__":
    sys.exit(main())
