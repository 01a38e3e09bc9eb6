#!/usr/bin/env python3
"""The geometrically nonlinear reference for issue 14's steel-strip pendulum, built with Gimbal.

A chain of N rigid links (the strip cut in N pieces: box inertia of each piece) joined by revolute
joints about y, with a torsional spring k = EI/l (l = L/N) at each of the N - 1 inner hinges and the
first link pinned to the ground at x = 0: the "discrete Kirchhoff rod", a geometrically exact
discretization of the planar inextensible elastica (its bending energy sum k dtheta^2 / 2 tends to
the integral of EI kappa^2 / 2 for any rotation size). N = 24, 48, 96, ... until the tip converges;
then the modal model (bench/flex/steel_strip_pendulum.yaml, 24 elements, 10 modes or --modes), with and
without geometric stiffening, is compared with the finest chain: max over the frames of the tip's
distance.

  python3 bench/flex/elastica_reference.py [--gimbal build/gimbal] [--n 24,48,96] [--end 2]
      [--tol 1e-7] [--modes 10,20] [--modal-tol 1e-7] [--work DIR [--reuse]]

Prints one line per run (wall time, steps) and the tip differences (bench/flex/results.md).
"""
import argparse, csv, json, math, os, re, subprocess, sys, tempfile, time

L, W, H = 1.0, 0.020, 0.002          # m: length, width (along y), thickness (along z)
E, RHO = 2.1e11, 7850.0
EI = E * W * H ** 3 / 12             # 2.8 N m^2 (bending in the x-z swing plane)


def chain_scene(n, end, tol):
    l = L / n
    m = RHO * W * H * l
    jxx, jyy, jzz = m * (W * W + H * H) / 12, m * (l * l + H * H) / 12, m * (l * l + W * W) / 12
    out = ["format: gimbal-scene/1", f"name: elastica_chain_{n}", "gravity: [0, 0, -9.81]", "bodies:"]
    for i in range(n):
        out.append(f"  - {{name: l{i}, mass: {m:.17g}, inertia: [{jxx:.17g}, {jyy:.17g}, {jzz:.17g}], "
                   f"position: [{(i + 0.5) * l:.17g}, 0, 0], points: {{tip: [{0.5 * l:.17g}, 0, 0]}}}}")
    out.append("joints:")
    out.append("  - {name: pin, type: revolute, body1: ground, body2: l0, at: [0, 0, 0], axis: [0, 1, 0]}")
    for i in range(1, n):
        out.append(f"  - {{name: h{i}, type: revolute, body1: l{i - 1}, body2: l{i}, at: [{i * l:.17g}, 0, 0], axis: [0, 1, 0]}}")
    out.append("forces:")
    for i in range(1, n):
        out.append(f"  - {{name: k{i}, type: torsional-spring-damper, joint: h{i}, stiffness: {EI / l:.17g}, damping: 0, free_angle: 0}}")
    out.append(f"simulation: {{end_time: {end}, frame_rate: 100, integrator: bdf, tolerance: {tol}}}")
    out.append("outputs:")
    out.append(f"  - {{name: tip_x, value: \"px(l{n - 1}, tip)\"}}")
    out.append(f"  - {{name: tip_z, value: \"pz(l{n - 1}, tip)\"}}")
    return "\n".join(out) + "\n"


def modal_scene(src, stiffening, end, tol, modes):
    text = open(src).read().replace("    modes: 10\n", f"    modes: {modes}\n")
    text = re.sub(r"tolerance: [0-9.eE+-]+", f"tolerance: {tol}", text)
    text = re.sub(r"end_time: [0-9.eE+-]+", f"end_time: {end}", text)
    if stiffening:
        text = text.replace(f"    modes: {modes}\n", f"    modes: {modes}\n    geometric_stiffening: true\n")
    return text


def rotation(e0, e1, e2, e3):
    return [[e0 * e0 + e1 * e1 - e2 * e2 - e3 * e3, 2 * (e1 * e2 - e0 * e3), 2 * (e1 * e3 + e0 * e2)],
            [2 * (e1 * e2 + e0 * e3), e0 * e0 - e1 * e1 + e2 * e2 - e3 * e3, 2 * (e2 * e3 - e0 * e1)],
            [2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1), e0 * e0 - e1 * e1 - e2 * e2 + e3 * e3]]


def deformed_tip(out, name="strip"):
    """The flexible body's last node, r + A (s_tip + Phi_tip q), from model.json and trajectory.csv
    (docs/run_directory.md). (A point measure px(strip, tip) gives the frame's point without the
    deformation, so it is not used.)"""
    fb = [f for f in json.load(open(os.path.join(out, "model.json")))["flexible_bodies"] if f["name"] == name][0]
    k, nm = len(fb["nodes"]) - 1, len(fb["modes"])
    tip = []
    for d in csv.DictReader(open(os.path.join(out, "trajectory.csv"))):
        A = rotation(*[float(d[f"{name}.e{i}"]) for i in range(4)])
        s = [fb["nodes"][k][c] + sum(float(d[f"{name}.q{j + 1}"]) * fb["modes"][j][k][c] for j in range(nm)) for c in range(3)]
        p = [float(d[f"{name}.{c}"]) + sum(A[r][i] * s[i] for i in range(3)) for r, c in enumerate("xyz")]
        tip.append((float(d["t"]), p[0], p[2]))
    return tip


def run(gimbal, scene_text, work, name, reuse=False):
    scene = os.path.join(work, name + ".yaml")
    with open(scene, "w") as f:
        f.write(scene_text)
    out = os.path.join(work, name)
    t0 = time.time()
    if not (reuse and os.path.exists(os.path.join(out, "summary.json"))):
        subprocess.run([gimbal, "simulate", scene, "-o", out, "-q"], check=True)
    wall = time.time() - t0
    summary = json.load(open(os.path.join(out, "summary.json")))
    if name.startswith("modal"):
        tip = deformed_tip(out)
    else:
        rows = list(csv.DictReader(open(os.path.join(out, "outputs.csv"))))
        tip = [(float(r["t"]), float(r["tip_x"]), float(r["tip_z"])) for r in rows]
    return {"wall": wall, "steps": summary.get("steps"), "rhs": summary.get("rhs_evaluations"),
            "status": summary.get("status"), "tip": tip}


def max_distance(a, b):
    return max(math.hypot(p[1] - q[1], p[2] - q[2]) for p, q in zip(a, b))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gimbal", default="build/gimbal")
    ap.add_argument("--n", default="24,48,96")
    ap.add_argument("--end", type=float, default=2.0)
    ap.add_argument("--tol", type=float, default=1e-7)
    ap.add_argument("--modal-tol", type=float, default=1e-7)
    ap.add_argument("--modes", default="10")
    ap.add_argument("--work", default=None)
    ap.add_argument("--reuse", action="store_true", help="read chain runs already in --work")
    args = ap.parse_args()
    work = args.work or tempfile.mkdtemp(prefix="elastica_")
    os.makedirs(work, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    chains = {}
    for n in [int(x) for x in args.n.split(",")]:
        r = run(args.gimbal, chain_scene(n, args.end, args.tol), work, f"chain{n}", args.reuse)
        chains[n] = r
        print(f"chain N={n:4d}: {r['status']}, wall {r['wall']:.2f} s, steps {r['steps']}, rhs {r['rhs']}, "
              f"tip at {args.end} s: ({r['tip'][-1][1]:.6f}, {r['tip'][-1][2]:.6f}) m", flush=True)
    ns = sorted(chains)
    for a, b in zip(ns, ns[1:]):
        print(f"  chain N={a} vs N={b}: max tip distance {max_distance(chains[a]['tip'], chains[b]['tip']):.3e} m")
    ref = chains[ns[-1]]["tip"]
    for modes, stiff in [(int(k), s) for k in args.modes.split(",") for s in (False, True)]:
        r = run(args.gimbal, modal_scene(os.path.join(here, "steel_strip_pendulum.yaml"), stiff, args.end, args.modal_tol, modes),
                work, f"modal{modes}" + ("_stiff" if stiff else ""))
        d = max_distance(r["tip"], ref)
        worst = max(range(len(ref)), key=lambda i: math.hypot(r["tip"][i][1] - ref[i][1], r["tip"][i][2] - ref[i][2]))
        print(f"modal {modes} modes{' + geometric stiffening' if stiff else ''}: {r['status']}, wall {r['wall']:.2f} s, "
              f"steps {r['steps']}; max tip distance to chain N={ns[-1]}: {d:.3e} m (at t = {ref[worst][0]:.2f} s); "
              f"to each chain: " + ", ".join(f"N={n} {max_distance(r['tip'], chains[n]['tip']):.3e}" for n in ns))
    print("work directory:", work)


if __name__ == "__main__":
    sys.exit(main())
