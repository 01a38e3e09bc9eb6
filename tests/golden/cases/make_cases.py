#!/usr/bin/env python3
"""Writes the tiny run directories of the render golden tests (run once; the output is committed).

Each case is a hand-made run directory (docs/run_directory.md): model.json, trajectory.csv and,
where a case needs them, outputs.csv, summary.json and meshes/. The motions are closed-form
(no solver involved), so the cases stay valid whatever the solver does.
"""
import base64, json, math, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))


def quat(axis, angle):
    n = math.sqrt(sum(a * a for a in axis))
    s = math.sin(angle / 2) / n
    return [math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s]


def write_case(name, model, bodies, rows, extra_cols=(), outputs=None, summary=None):
    d = os.path.join(HERE, name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "model.json"), "w") as f:
        json.dump(model, f, indent=1)
    header = ["t"] + [f"{b}.{c}" for b in bodies for c in ("x", "y", "z", "e0", "e1", "e2", "e3")] + list(extra_cols)
    with open(os.path.join(d, "trajectory.csv"), "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("%.17g" % v for v in r) + "\n")
    if outputs:
        with open(os.path.join(d, "outputs.csv"), "w") as f:
            f.write(",".join(outputs[0]) + "\n")
            for r in outputs[1]:
                f.write(",".join("%.17g" % v for v in r) + "\n")
    s = summary or {"format": "gimbal-summary/1", "status": "completed", "error": "", "failed_at": None,
                    "frames": len(rows)}
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump(s, f, indent=1)
    return d


def vis(shape, color, **kw):
    v = {"shape": shape, "color": color, "position": [0, 0, 0], "orientation": [1, 0, 0, 0]}
    v.update(kw)
    return v


def write_meshes(d):
    m = os.path.join(d, "meshes")
    os.makedirs(m, exist_ok=True)
    # A square pyramid (OBJ), base 1 x 1 at z = 0, apex at z = 1.
    with open(os.path.join(m, "pyramid.obj"), "w") as f:
        f.write("# square pyramid\n")
        for v in [(-.5, -.5, 0), (.5, -.5, 0), (.5, .5, 0), (-.5, .5, 0), (0, 0, 1)]:
            f.write("v %g %g %g\n" % v)
        for face in [(1, 3, 2), (1, 4, 3), (1, 2, 5), (2, 3, 5), (3, 4, 5), (4, 1, 5)]:
            f.write("f %d %d %d\n" % face)
    # A tetrahedron (binary STL).
    pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    with open(os.path.join(m, "tetra.stl"), "wb") as f:
        f.write(b"tetra".ljust(80, b" "))
        f.write(struct.pack("<I", len(faces)))
        for a, b, c in faces:
            f.write(struct.pack("<3f", 0, 0, 0))
            for i in (a, b, c):
                f.write(struct.pack("<3f", *pts[i]))
            f.write(b"\0\0")
    # An octahedron (glTF 2.0, embedded buffer).
    verts = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    tris = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    vb = b"".join(struct.pack("<3f", *v) for v in verts)
    ib = b"".join(struct.pack("<3H", *t) for t in tris)
    buf = vb + ib
    gltf = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(vb)},
                        {"buffer": 0, "byteOffset": len(vb), "byteLength": len(ib)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3",
                       "min": [-1, -1, -1], "max": [1, 1, 1]},
                      {"bufferView": 1, "componentType": 5123, "count": 24, "type": "SCALAR"}],
    }
    with open(os.path.join(m, "octa.gltf"), "w") as f:
        json.dump(gltf, f)


def base_model(name, up=(0, 0, 1), size=(256, 192), **render):
    r = {"size": list(size), "views": ["iso"], "cameras": {}, "magnify": 1}
    r.update(render)
    return {"format": "gimbal-model/1", "name": name, "description": "render golden case",
            "gravity": [-9.81 * u for u in up], "up": list(up),
            "simulation": {"end_time": 1.0, "frame_rate": 30}, "bodies": [], "ground": {"visual": []},
            "joints": [], "forces": [], "flexible_bodies": [], "render": r}


def body(name, visual, box=(0.2, 0.2, 0.2), points=None):
    return {"name": name, "mass": 1, "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "equivalent_box": list(box),
            "points": points or {}, "visual": visual}


# 1. primitives: every shape and the three mesh formats on one static frame.
m = base_model("primitives")
shapes = [
    ("box", vis("box", [0.20, 0.42, 0.72, 1], size=[0.6, 0.4, 0.3])),
    ("sphere", vis("sphere", [0.93, 0.55, 0.17, 1], radius=0.25)),
    ("ellipsoid", vis("ellipsoid", [0.30, 0.65, 0.33, 1], size=[0.35, 0.2, 0.15])),
    ("cylinder", vis("cylinder", [0.78, 0.22, 0.22, 1], radius=0.18, length=0.5)),
    ("capsule", vis("capsule", [0.52, 0.38, 0.70, 1], radius=0.15, length=0.6)),
    ("cone", vis("cone", [0.70, 0.58, 0.28, 1], radius=0.22, length=0.5)),
    ("helix", vis("helix", [0.5, 0.5, 0.55, 1], radius=0.15, length=0.5)),
    ("obj", vis("mesh", [0.22, 0.62, 0.65, 1], file="meshes/pyramid.obj", scale=[0.4, 0.4, 0.4])),
    ("stl", vis("mesh", [0.85, 0.35, 0.55, 1], file="meshes/tetra.stl", scale=[0.4, 0.4, 0.4])),
    ("gltf", vis("mesh", [0.45, 0.45, 0.80, 1], file="meshes/octa.gltf", scale=[0.22, 0.22, 0.22])),
]
row = [0.0]
names = []
for i, (n, v) in enumerate(shapes):
    m["bodies"].append(body(n, [v]))
    names.append(n)
    x, y = (i % 5) * 0.8, (i // 5) * -0.9
    row += [x, y, 0.3, 1, 0, 0, 0]
m["render"]["size"] = [320, 240]
d = write_case("primitives", m, names, [row])
write_meshes(d)

# 2. pendulum: double pendulum (up = y, planar in x-y), spring to the ground, trail, joint markers.
m = base_model("double-pendulum", up=(0, 1, 0), views=["side"], show_joints=True,
               trails=[{"body": "lower", "point": "tip"}])
m["bodies"] = [
    body("upper", [vis("box", [0.20, 0.42, 0.72, 1], size=[0.5, 0.06, 0.06])], points={"tip": [0.25, 0, 0]}),
    body("lower", [vis("capsule", [0.93, 0.55, 0.17, 1], radius=0.04, length=0.5,
                       orientation=quat((0, 1, 0), math.pi / 2))], points={"tip": [0.25, 0, 0]}),
]
m["joints"] = [
    {"name": "pivot", "type": "revolute", "body1": "ground", "body2": "upper", "point1": [0, 0, 0],
     "point2": [-0.25, 0, 0], "axis1": [0, 0, 1], "axis2": [0, 0, 1]},
    {"name": "elbow", "type": "revolute", "body1": "upper", "body2": "lower", "point1": [0.25, 0, 0],
     "point2": [-0.25, 0, 0], "axis1": [0, 0, 1], "axis2": [0, 0, 1]},
]
m["forces"] = [{"name": "spring", "type": "spring-damper", "body1": "ground", "point1": [0.8, 0.1, 0],
                "body2": "lower", "point2": [0.25, 0, 0]}]
m["ground"]["visual"] = [vis("box", [0.3, 0.3, 0.32, 1], size=[0.12, 0.12, 0.12])]
rows = []
for k in range(31):
    t = k / 30
    a1 = -1.2 + 0.8 * math.sin(2.0 * t)
    a2 = a1 + 0.9 * math.sin(3.1 * t + 0.3)
    c1 = (0.25 * math.cos(a1), 0.25 * math.sin(a1))
    e1 = (0.5 * math.cos(a1), 0.5 * math.sin(a1))
    c2 = (e1[0] + 0.25 * math.cos(a2), e1[1] + 0.25 * math.sin(a2))
    rows.append([t, c1[0], c1[1], 0, *quat((0, 0, 1), a1), c2[0], c2[1], 0, *quat((0, 0, 1), a2)])
write_case("pendulum", m, ["upper", "lower"], rows)

# 3. panels: a box sliding on x with a reaction force arrow, side and top panels in one frame.
m = base_model("slider", views=["side", "top"], show_forces=True, size=[320, 160])
m["bodies"] = [body("block", [vis("box", [0.78, 0.22, 0.22, 1], size=[0.4, 0.3, 0.2])])]
m["joints"] = [{"name": "rail", "type": "translational", "body1": "ground", "body2": "block",
                "point1": [0, 0, 0], "point2": [0, 0, -0.1], "axis1": [1, 0, 0], "axis2": [1, 0, 0]}]
rows, outs = [], []
for k in range(16):
    t = k / 30
    rows.append([t, 2.0 * t, 0, 0.1, 1, 0, 0, 0])
    outs.append([t, 0, 0, 9.81 + 5 * t, 0, 0, 0, 0.0])
write_case("panels", m, ["block"], rows,
           outputs=(["t", "rail.fx", "rail.fy", "rail.fz", "rail.tx", "rail.ty", "rail.tz", "constraint_error"], outs))

# 4. flexible: a cantilever beam of 9 nodes with two bending modes.
m = base_model("flexible-beam", views=["front"], magnify=20, size=[256, 192])
nodes = [[0.1 * i, 0, 0] for i in range(9)]
mode1 = [[0, 0, 0.02 * (i / 8) ** 2] for i in range(9)]
mode2 = [[0, 0.01 * math.sin(math.pi * i / 8), 0] for i in range(9)]
m["bodies"] = [body("root", [vis("box", [0.4, 0.4, 0.42, 1], size=[0.06, 0.2, 0.2])])]
m["flexible_bodies"] = [{"name": "beam", "body": "root", "nodes": nodes, "elements": [[i, i + 1] for i in range(8)],
                         "modes": [mode1, mode2], "radius": 0.02}]
m["render"]["cameras"] = {"front": {"position": [0.4, -1.6, 0.3], "target": [0.4, 0, 0], "up": [0, 0, 1], "fov": 35}}
rows = []
for k in range(11):
    t = k / 30
    rows.append([t, 0, 0, 0, 1, 0, 0, 0, math.sin(8 * t), 0.5 * math.cos(11 * t)])
write_case("flexible", m, ["root"], rows, extra_cols=["beam.q1", "beam.q2"])

# 5. equivalent: bodies without visuals drawn as their equivalent boxes, a failed partial run.
m = base_model("partial-run", views=["chase"])
m["bodies"] = [body("cart", [], box=(0.5, 0.3, 0.2)), body("load", [], box=(0.2, 0.2, 0.4))]
m["render"]["cameras"] = {"chase": {"follow": "cart", "offset": [-1.2, -1.5, 0.9], "fov": 40}}
rows = []
for k in range(8):
    t = k / 30
    rows.append([t, 1.5 * t, 0, 0.1, 1, 0, 0, 0, 1.5 * t + 0.1, 0.3, 0.2 + 0.3 * t, *quat((0, 0, 1), 3 * t)])
write_case("partial", m, ["cart", "load"], rows,
           summary={"format": "gimbal-summary/1", "status": "failed", "error": "Newton failure at t=0.25",
                    "failed_at": 0.25, "frames": 8})
# 6. road: a road (model.json "roads", sampled as the solver samples it: walls as sample pairs
# 8e-5 m apart) with a bump across it, a box pothole in one lane and a ramp under the left wheel
# track only; an axle on two wheels stands with its left wheel on the ramp's plateau.
def road_height(x, y):
    h = 0.0
    if 0.5 <= x <= 1.1:
        h += 0.06 * (1 - math.cos(2 * math.pi * (x - 0.5) / 0.6))
    if 2.2 <= x < 2.7 and -0.6 <= y <= 0.2:
        h -= 0.1
    if 0.1 <= y <= 0.9:
        h += 0.25 * max(0.0, min(1.0, (x - 3.5) / 1.0, (7.0 - x) / 1.0))
    return h


w = 8e-5
xi = sorted(set([round(-1 + 0.05 * i, 9) for i in range(161)] + [0.5 + 0.6 * k / 48 for k in range(49)] +
                [2.2 - w, 2.2 + w, 2.7 - w, 2.7 + w, 3.5, 4.5, 6.0]))
eta = sorted(set([round(-1 + 0.25 * i, 9) for i in range(9)] + [-0.6 - w, -0.6 + w, 0.2 - w, 0.2 + w, 0.1 - w, 0.1 + w,
                                                            0.9 - w, 0.9 + w]))
road = {"name": "track", "base": "flat", "source": "", "origin": [0, 0, 0], "axes": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
        "along": [-1, 7], "across": [-1, 1],
        "obstacles": [{"type": "bump", "at": 0.5, "length": 0.6, "height": 0.12, "top": None, "lateral": [None, None]},
                      {"type": "pothole", "at": 2.2, "length": 0.5, "height": 0.1, "top": None, "lateral": [-0.6, 0.2],
                       "shape": "box"},
                      {"type": "ramp", "at": 3.5, "length": 1.0, "height": 0.25, "top": 1.5, "lateral": [0.1, 0.9]}],
        "surface": {"xi": xi, "eta": eta, "height": [[road_height(x, y) for y in eta] for x in xi]}}
m = base_model("road", views=["cam"], size=[240, 160])
wheel = [vis("cylinder", [0.12, 0.12, 0.13, 1], radius=0.3, length=0.16, orientation=quat((1, 0, 0), math.pi / 2))]
m["bodies"] = [body("wheel_left", wheel), body("wheel_right", wheel),
               body("axle", [vis("box", [0.25, 0.45, 0.75, 1], size=[0.12, 1.0, 0.1])])]
m["roads"] = [road]
m["render"]["cameras"] = {"cam": {"position": [7.6, -4.2, 2.6], "target": [3.2, 0.2, 0.1], "up": [0, 0, 1], "fov": 40}}
tilt = math.atan2(0.25, 1.0)
rows = [[0, 5.0, 0.5, 0.55, 1, 0, 0, 0, 5.0, -0.5, 0.3, 1, 0, 0, 0, 5.0, 0, 0.425, *quat((1, 0, 0), tilt)]]
write_case("road", m, ["wheel_left", "wheel_right", "axle"], rows)
print("cases written under", HERE)
