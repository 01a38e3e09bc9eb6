"""The parachute of the paper's Fig. 7: a canopy of three rigid panels with a common apex, the
circular plate the strings run to, the two small links and the heavy package (a crate).
Dimensions: README.md, "Parachute".
"""
import math

from .geometry import Mesh, box, lathe, prism, slab

R_SPHERE, CAP_HALF_ANGLE, VENT_R = 3.2, math.radians(70.0), 0.25   # canopy: sphere radius, cap half angle, apex vent
PANEL_SPAN, PANEL_GAP = math.radians(120.0), math.radians(0.6)     # each panel's sector; gap to its neighbours
SHELL_T = 0.02
PLATE_R, PLATE_T = 0.25, 0.03
LINK_PITCH = 0.25
CRATE = (1.0, 0.8, 0.6)


def _sphere(theta, phi, r):
    return (r * math.sin(theta) * math.cos(phi), r * math.sin(theta) * math.sin(phi), r * math.cos(theta))


def panel():
    """One 120 deg sector of the spherical cap, as a shell 20 mm thick (closed, both faces lit),
    with three gore seams (ribs along meridians) and a hem at the skirt. Built about the sphere
    centre (apex at +z); the catalogue centres it on its centre of volume."""
    m = Mesh("canopy_panel")
    t0 = math.asin(VENT_R / R_SPHERE)
    half = PANEL_SPAN / 2 - PANEL_GAP / 2
    def surf(u, v, off): return _sphere(u, v, R_SPHERE + off)
    m.add("shell", *slab("s", surf, t0, CAP_HALF_ANGLE, -half, half, 18, 30, -SHELL_T / 2, SHELL_T / 2).patches)
    for phi in (-PANEL_SPAN / 4, 0.0, PANEL_SPAN / 4):              # gore seams: raised tapes 60 mm wide
        w = 0.03 / R_SPHERE
        m.add("seam", *slab("g", surf, t0 + 0.01, CAP_HALF_ANGLE - 0.01, phi - w, phi + w, 18, 1, 0.0, SHELL_T).patches)
    m.add("hem", *slab("h", surf, CAP_HALF_ANGLE - 0.02, CAP_HALF_ANGLE, -half, half, 1, 30, -SHELL_T, SHELL_T).patches)
    return m


def panel_points():
    """Apex, skirt corners and skirt middle, about the sphere centre (shifted by the catalogue)."""
    half = PANEL_SPAN / 2
    return {"apex": (0.0, 0.0, R_SPHERE), "skirt_mid": _sphere(CAP_HALF_ANGLE, 0.0, R_SPHERE),
            "skirt_corner_left": _sphere(CAP_HALF_ANGLE, half, R_SPHERE),
            "skirt_corner_right": _sphere(CAP_HALF_ANGLE, -half, R_SPHERE)}


def plate():
    """A circular plate 0.5 m across, 30 mm thick, three string eyes on top at 120 deg, and a
    clevis under its centre for the first link (pin along x)."""
    m = Mesh("plate")
    m.parts.append(lathe("disc", [(0.0, -PLATE_T / 2), (PLATE_R, -PLATE_T / 2), (PLATE_R, PLATE_T / 2),
                                  (0.0, PLATE_T / 2)], 48, axis="z", creases=[1, 2]))
    for k in range(3):
        a = 2 * math.pi * k / 3
        c = (0.21 * math.cos(a), 0.21 * math.sin(a))
        m.parts.append(lathe("eye", [(0.0, PLATE_T / 2), (0.02, PLATE_T / 2), (0.02, PLATE_T / 2 + 0.04),
                                     (0.0, PLATE_T / 2 + 0.04)], 16, axis="z", center=(c[0], c[1], 0.0), creases=[1, 2]))
    for s in (1, -1):
        lug = [(0.04, 0.0), (0.04, -0.05)] + [(0.035 * math.cos(a), -0.05 + 0.035 * math.sin(a)) for a in
                                              [-math.pi * k / 8 for k in range(1, 8)]] + [(-0.04, -0.05), (-0.04, 0.0)]
        y0, y1 = sorted((s * 0.025, s * 0.04))
        m.parts.append(prism("lug", [(u, PLATE_T / -2 + v) for u, v in lug], y0, y1, lambda p: (p[2], p[0], p[1])))
    m.parts.append(lathe("pin", [(0.0, -0.05), (0.012, -0.05), (0.012, 0.05), (0.0, 0.05)], 12, axis="x",
                         center=(0.0, 0.0, -PLATE_T / 2 - 0.05), creases=[1, 2]))
    return m, {"string_eye_0": (0.21, 0.0, PLATE_T / 2 + 0.04),
               "string_eye_120": (0.21 * math.cos(2 * math.pi / 3), 0.21 * math.sin(2 * math.pi / 3), PLATE_T / 2 + 0.04),
               "string_eye_240": (0.21 * math.cos(4 * math.pi / 3), 0.21 * math.sin(4 * math.pi / 3), PLATE_T / 2 + 0.04),
               "clevis_pin": (0.0, 0.0, -PLATE_T / 2 - 0.05)}


def link():
    """A small link: a bar 40 x 20 mm with an eye at each end, eyes LINK_PITCH apart along z,
    pin axes along y."""
    m = Mesh("link")
    h = LINK_PITCH / 2
    outline = [(0.028 * math.cos(a), h + 0.028 * math.sin(a)) for a in [math.pi * k / 10 for k in range(11)]] + \
              [(0.028 * math.cos(a), -h + 0.028 * math.sin(a)) for a in [math.pi + math.pi * k / 10 for k in range(11)]]
    m.parts.append(prism("bar", outline, -0.01, 0.01, lambda p: (p[0], p[2], p[1])))
    for z in (h, -h):
        m.parts.append(lathe("boss", [(0.0, -0.02), (0.02, -0.02), (0.02, 0.02), (0.0, 0.02)], 16, axis="y",
                             center=(0.0, 0.0, z), creases=[1, 2]))
    return m, {"eye_upper": (0.0, 0.0, h), "eye_lower": (0.0, 0.0, -h)}


def crate():
    """A wooden crate 1.0 x 0.8 x 0.6 m with battens along every edge and a lifting lug on top
    (pin along y)."""
    m = Mesh("crate")
    a, b, c = CRATE[0] / 2, CRATE[1] / 2, CRATE[2] / 2
    m.parts.append(box("body", (-a + 0.01, -b + 0.01, -c + 0.01), (a - 0.01, b - 0.01, c - 0.01)))
    t = 0.05
    for sy in (-1, 1):
        for sz in (-1, 1):
            m.parts.append(box("batten_x", (-a, min(sy * b, sy * (b - t)), min(sz * c, sz * (c - t))),
                               (a, max(sy * b, sy * (b - t)), max(sz * c, sz * (c - t)))))
    for sx in (-1, 1):
        for sz in (-1, 1):
            m.parts.append(box("batten_y", (min(sx * (a - 0.005), sx * (a - t)), -b + t, min(sz * (c - 0.005), sz * (c - t))),
                               (max(sx * (a - 0.005), sx * (a - t)), b - t, max(sz * (c - 0.005), sz * (c - t)))))
        for sy in (-1, 1):
            m.parts.append(box("batten_z", (min(sx * (a - 0.005), sx * (a - t)), min(sy * (b - 0.005), sy * (b - t)), -c + t),
                               (max(sx * (a - 0.005), sx * (a - t)), max(sy * (b - 0.005), sy * (b - t)), c - t)))
    for s in (1, -1):
        lug = [(0.05, 0.0), (0.05, 0.06)] + [(0.04 * math.cos(a_), 0.06 + 0.04 * math.sin(a_)) for a_ in
                                             [math.pi * k / 8 for k in range(1, 8)]] + [(-0.05, 0.06), (-0.05, 0.0)]
        y0, y1 = sorted((s * 0.012, s * 0.027))
        m.parts.append(prism("lug", [(u, c - 0.005 + v) for u, v in lug], y0, y1, lambda p: (p[0], p[2], p[1])))
    return m, {"lug_pin": (0.0, 0.0, c - 0.005 + 0.06)}


def catalogue():
    note_panel = ("canopy panel: x radial (to the sector's middle), z along the canopy axis towards the apex, "
                  "origin at its centre of volume")
    p = panel()
    c, _ = p.centroid()
    shift = tuple(-v for v in c)
    pts = {k: [round(u + s, 4) for u, s in zip(v, shift)] for k, v in panel_points().items()}
    out = [("canopy_panel", p.translate(shift), "canopy", False, pts, note_panel)]
    pm, ppts = plate()
    out.append(("parachute_plate", pm, "steel", True, ppts, "plate: axis z, origin at its centre of volume"))
    lm, lpts = link()
    out.append(("parachute_link", lm, "steel", True, lpts, "link: eyes along z, pins along y, origin at its centre"))
    cm, cpts = crate()
    out.append(("parachute_crate", cm, "wood", True, cpts, "crate: origin at its centre of volume"))
    return out
