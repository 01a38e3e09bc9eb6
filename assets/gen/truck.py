"""A medium cab-over truck: cab, van body (load box), front and rear axles, wheels and the
spring-hanger/shackle link. Every mesh: x forward, y left, z up. Dimensions: README.md, "Truck".
"""
import math

from .geometry import Mesh, box, lathe, loft, prism, rounded_rect, slab
from .gear import tire_profile

CAB_W, CAB_D, CAB_H = 2.40, 1.70, 2.05          # shell width, depth, floor to roof (m)
BOX_L, BOX_W, BOX_H = 5.20, 2.45, 2.30          # van body outside
TIRE_R, TIRE_W, BEAD_R = 0.527, 0.279, 0.286    # 11R22.5: 1054 mm outside, 279 mm section, 22.5 in rim
FRONT_TRACK, REAR_TRACK, RAIL_Y = 1.95, 1.75, 0.43   # wheel centres; spring pads under the rails

# Cab shell levels: z above the cab floor, front x, rear x, half width, corner radius.
CAB_LEVELS = [(0.00, 0.80, -0.85, 1.17, 0.10), (0.95, 0.85, -0.85, 1.20, 0.14),
              (1.85, 0.74, -0.85, 1.20, 0.16), (1.98, 0.66, -0.83, 1.15, 0.14), (2.05, 0.55, -0.78, 1.06, 0.12)]


def _cab_ring(z, xf, xr, hw, r, k=6):
    cx, hx = (xf + xr) / 2, (xf - xr) / 2
    return [(x, y, z) for x, y in rounded_rect(hx, hw, r, k, cx, 0.0)]


def _front_x(z):
    """The cab's front face (planar between the levels 0.95 and 1.85)."""
    (z0, x0, *_), (z1, x1, *_) = CAB_LEVELS[1], CAB_LEVELS[2]
    return x0 + (x1 - x0) * (z - z0) / (z1 - z0)


def cab():
    """Shell, glass, trim (bumper, grille, mirrors) and lamps, in one frame: floor at z = 0 and
    the shell's centre of volume on the origin after centring."""
    shell = Mesh("cab")
    shell.parts.append(loft("shell", [_cab_ring(*lv) for lv in CAB_LEVELS]))
    shell.parts.append(box("apron", (0.66, -1.15, -0.72), (0.80, 1.15, 0.02)))   # lower front below the floor
    glass = Mesh("cab_glass")
    glass.add("windshield", *slab("w", lambda u, v, off: (_front_x(v) + off, u, v), -1.02, 1.02, 1.02, 1.80,
                                  2, 2, -0.005, 0.012).patches)
    for s in (1, -1):
        def side(u, v, off, s=s):
            return (u, s * (1.20 + off), v)
        glass.add("side_window", *slab("s", side, -0.20, 0.52, 1.05, 1.78, 2, 2, -0.005, 0.010).patches)
    trim = Mesh("cab_trim")
    trim.parts.append(box("bumper", (0.72, -1.20, -0.74), (0.92, 1.20, -0.46)))
    trim.parts.append(box("grille", (0.79, -0.80, -0.38), (0.83, 0.80, 0.10)))
    for s in (1, -1):
        trim.parts.append(box("mirror_arm", (0.62, min(s * 1.16, s * 1.30), 1.45), (0.66, max(s * 1.16, s * 1.30), 1.49)))
        trim.parts.append(box("mirror", (0.58, min(s * 1.28, s * 1.36), 1.25), (0.66, max(s * 1.28, s * 1.36), 1.70)))
        trim.parts.append(box("step", (0.05, min(s * 1.05, s * 1.19), -0.60), (0.50, max(s * 1.05, s * 1.19), -0.56)))
    lamps = Mesh("cab_lamps")
    for s in (1, -1):
        lamps.parts.append(box("headlamp", (0.90, min(s * 0.78, s * 1.08), -0.68), (0.93, max(s * 0.78, s * 1.08), -0.52)))
        lamps.parts.append(box("indicator", (0.90, min(s * 1.10, s * 1.18), -0.68), (0.93, max(s * 1.10, s * 1.18), -0.52)))
    return shell, glass, trim, lamps


def load_box():
    """A van body on two sills: panels with rounded edges, side ribs, rear door frame."""
    body = Mesh("box")
    hl, hw, r = BOX_L / 2, BOX_W / 2, 0.05
    rings = []
    for x in (-hl, hl):
        rings.append([(x, y, BOX_H / 2 + z) for y, z in rounded_rect(hw, BOX_H / 2, r, 4)])
    body.parts.append(loft("panels", rings))
    for k in range(9):                                         # vertical ribs on the sides
        x = -hl + 0.35 + k * (BOX_L - 0.7) / 8
        for s in (1, -1):
            body.parts.append(box("rib", (x - 0.025, min(s * (hw - 0.01), s * (hw + 0.018)), 0.05),
                                  (x + 0.025, max(s * (hw - 0.01), s * (hw + 0.018)), BOX_H - 0.05)))
    frame = Mesh("box_frame")
    for s in (1, -1):
        frame.parts.append(box("sill", (-hl, s * 0.43 - 0.06, -0.16), (hl, s * 0.43 + 0.06, 0.0)))
        frame.parts.append(box("top_rail", (-hl - 0.01, min(s * (hw - 0.04), s * (hw + 0.02)), BOX_H - 0.08),
                               (hl + 0.01, max(s * (hw - 0.04), s * (hw + 0.02)), BOX_H + 0.02)))
        frame.parts.append(box("bottom_rail", (-hl - 0.01, min(s * (hw - 0.04), s * (hw + 0.02)), -0.02),
                               (hl + 0.01, max(s * (hw - 0.04), s * (hw + 0.02)), 0.10)))
        frame.parts.append(box("corner_post", (-hl - 0.03, min(s * (hw - 0.08), s * (hw + 0.02)), 0.10),
                               (-hl + 0.05, max(s * (hw - 0.08), s * (hw + 0.02)), BOX_H - 0.08)))
    frame.parts.append(box("door_line", (-hl - 0.03, -0.03, 0.10), (-hl + 0.01, 0.03, BOX_H - 0.08)))
    for x0 in (-hl + 0.6, 0.0, hl - 0.6):                      # cross members between the sills
        frame.parts.append(box("cross_member", (x0 - 0.05, -0.37, -0.14), (x0 + 0.05, 0.37, -0.02)))
    return body, frame


def _hub(m, s, y_in, y_face, r_drum, y_cap):
    """A brake drum from y_in to y_face and a hub cap to y_cap, on the side s (+1 left)."""
    prof = [(0.0, y_in), (r_drum, y_in), (r_drum, y_face), (0.11, y_face), (0.09, y_cap), (0.0, y_cap)]
    prof = [(r, s * y) for r, y in prof]
    m.parts.append(lathe("hub", prof, 32, axis="y", creases=[1, 2, 3, 4]))


def front_axle():
    """An I-beam (drawn as a 80 x 120 mm bar) dropped 80 mm between the spring pads, kingpin
    bosses, spindles, brake drums and hubs, and the tie rod behind the beam. Spindles at z = 0."""
    m = Mesh("front_axle")
    ys = [-0.86, -0.80, -0.70, -0.55, -0.30, 0.0, 0.30, 0.55, 0.70, 0.80, 0.86]
    def zc(y): return -0.08 if abs(y) <= 0.55 else -0.08 * (0.80 - abs(y)) / 0.25 if abs(y) < 0.80 else 0.0
    rings = [[(u, y, zc(y) + v) for u, v in rounded_rect(0.04, 0.06, 0.012, 3)] for y in ys]
    m.parts.append(loft("beam", rings))
    for s in (1, -1):
        y = s * (FRONT_TRACK / 2 - 0.115)
        m.parts.append(lathe("kingpin_boss", [(0.0, -0.11), (0.05, -0.11), (0.05, 0.11), (0.0, 0.11)], 20,
                             axis="z", center=(0.0, y, 0.0), creases=[1, 2]))
        m.parts.append(lathe("spindle", [(0.0, s * (FRONT_TRACK / 2 - 0.10)), (0.035, s * (FRONT_TRACK / 2 - 0.10)),
                                         (0.035, s * (FRONT_TRACK / 2 - 0.06)), (0.0, s * (FRONT_TRACK / 2 - 0.06))],
                             16, axis="y", creases=[1, 2]))
        _hub(m, s, FRONT_TRACK / 2 - 0.07, FRONT_TRACK / 2 + 0.07, 0.20, FRONT_TRACK / 2 + 0.16)
        m.parts.append(box("spring_pad", (-0.11, s * RAIL_Y - 0.05, 0.0 - 0.02), (0.11, s * RAIL_Y + 0.05, 0.0 + 0.02)))
        m.parts.append(box("steering_arm", (-0.20, min(s * 0.80, s * 0.86), -0.03), (0.0, max(s * 0.80, s * 0.86), 0.01)))
    m.parts.append(lathe("tie_rod", [(0.0, -0.83), (0.018, -0.83), (0.018, 0.83), (0.0, 0.83)], 12, axis="y",
                         center=(-0.19, 0.0, -0.01), creases=[1, 2]))
    return m


def rear_axle():
    """A banjo housing (tube 140 mm, differential bulge and pinion nose), brake drums and hubs
    at the dual-wheel centres, spring pads. Axle shafts at z = 0."""
    m = Mesh("rear_axle")
    half = REAR_TRACK / 2
    m.parts.append(lathe("housing", [(0.0, -(half - 0.14)), (0.07, -(half - 0.14)), (0.07, -0.20), (0.12, -0.15),
                                     (0.12, 0.15), (0.07, 0.20), (0.07, half - 0.14), (0.0, half - 0.14)],
                         24, axis="y", creases=[1, 2, 4, 6]))
    banjo = [(0.0, -0.14), (0.14, -0.13), (0.21, -0.09), (0.235, 0.0), (0.21, 0.09), (0.14, 0.13), (0.0, 0.14)]
    m.parts.append(lathe("banjo", banjo, 32, axis="y"))
    m.parts.append(lathe("pinion_nose", [(0.0, 0.12), (0.10, 0.12), (0.075, 0.30), (0.055, 0.34), (0.0, 0.34)],
                         20, axis="x", creases=[1, 3]))
    for s in (1, -1):
        _hub(m, s, half - 0.16, half + 0.02, 0.21, half + 0.14)
        m.parts.append(box("spring_pad", (-0.12, s * RAIL_Y - 0.05, 0.06), (0.12, s * RAIL_Y + 0.05, 0.10)))
    return m


def wheel():
    """An 11R22.5 tire on a 22.5 x 8.25 steel disc wheel: spin axis y, the disc and its ten nuts
    on the +y face (bolt circle 285.75 mm)."""
    tire = Mesh("truck_tire")
    tire.parts.append(lathe("tire", tire_profile(TIRE_R, TIRE_W, BEAD_R), 64, axis="y", closed_loop=True))
    rim = Mesh("truck_rim")
    prof = [(0.0, 0.085), (0.10, 0.085), (0.10, 0.100), (0.19, 0.100), (0.24, 0.070), (0.300, 0.108),
            (0.306, 0.108), (0.306, 0.094), (0.280, 0.090), (0.280, -0.090), (0.306, -0.094), (0.306, -0.108),
            (0.295, -0.108), (0.265, -0.085), (0.250, -0.085), (0.265, 0.04), (0.18, 0.065), (0.10, 0.065), (0.0, 0.065)]
    rim.parts.append(lathe("rim", prof, 48, axis="y", creases=range(1, len(prof) - 1)))
    for k in range(10):
        a = 2 * math.pi * k / 10
        c = (0.1429 * math.cos(a), 0.1429 * math.sin(a))
        hexagon = [(c[0] + 0.016 * math.cos(j * math.pi / 3), c[1] + 0.016 * math.sin(j * math.pi / 3)) for j in range(6)]
        rim.parts.append(prism("nut", hexagon, 0.095, 0.125, lambda p: (p[0], p[2], p[1])))
    return tire, rim


def shackle(pitch=0.15):
    """A spring shackle: two side plates and two pins (axes y), pitch `pitch` along z."""
    m = Mesh("link")
    h = pitch / 2
    outline = [(0.03 * math.cos(a), h + 0.03 * math.sin(a)) for a in [math.pi * k / 8 for k in range(9)]] + \
              [(0.03 * math.cos(a), -h + 0.03 * math.sin(a)) for a in [math.pi + math.pi * k / 8 for k in range(9)]]
    for s in (1, -1):
        y0, y1 = sorted((s * 0.045, s * 0.058))
        m.parts.append(prism("plate", outline, y0, y1, lambda p: (p[0], p[2], p[1])))
    for z in (h, -h):
        m.parts.append(lathe("pin", [(0.0, -0.075), (0.024, -0.075), (0.024, -0.062), (0.016, -0.062), (0.016, 0.068),
                                     (0.0, 0.068)], 16, axis="y", center=(0.0, 0.0, z), creases=[1, 2, 3, 4]))
        m.parts.append(lathe("bush", [(0.0, -0.045), (0.03, -0.045), (0.03, 0.045), (0.0, 0.045)], 20, axis="y",
                             center=(0.0, 0.0, z), creases=[1, 2]))
    return m


def catalogue():
    out = []
    shell, glass, trim, lamps = cab()
    c, _ = shell.centroid()
    shift = tuple(-v for v in c)
    note = "cab body: x forward, y left, z up, origin at the shell's centre of volume"
    floor = [round(v, 4) for v in shift]
    for stem, m, mat in (("truck_cab", shell, "cab"), ("truck_cab_glass", glass, "glass"),
                         ("truck_cab_trim", trim, "dark"), ("truck_cab_lamps", lamps, "white")):
        out.append((stem, m.translate(shift), mat, False, {"floor_centre": floor} if stem == "truck_cab" else {}, note))
    body, frame = load_box()
    c, _ = body.centroid()
    shift = tuple(-v for v in c)
    note = "load box: x forward, y left, z up, origin at the van body's centre of volume"
    out.append(("truck_box", body.translate(shift), "box", False, {"sill_bottom_centre": [round(shift[0], 4), 0.0, round(shift[2] - 0.16, 4)]}, note))
    out.append(("truck_box_frame", frame.translate(shift), "dark", False, {}, note))
    for stem, m, track in (("truck_axle_front", front_axle(), FRONT_TRACK), ("truck_axle_rear", rear_axle(), REAR_TRACK)):
        c, _ = m.centroid()
        shift = tuple(-v for v in c)
        pts = {"wheel_left": [round(shift[0], 4), round(track / 2 + shift[1], 4), round(shift[2], 4)],
               "wheel_right": [round(shift[0], 4), round(-track / 2 + shift[1], 4), round(shift[2], 4)],
               "spring_pad_left": [round(shift[0], 4), round(RAIL_Y + shift[1], 4), round(shift[2] + (0.02 if track == FRONT_TRACK else 0.10), 4)],
               "spring_pad_right": [round(shift[0], 4), round(-RAIL_Y + shift[1], 4), round(shift[2] + (0.02 if track == FRONT_TRACK else 0.10), 4)]}
        out.append((stem, m.translate(shift), "steel", False, pts, "axle: x forward, y left, z up, origin at its centre of volume"))
    tire, rim = wheel()
    out.append(("truck_wheel_tire", tire, "rubber", False, {}, "spin axis y, origin at the wheel centre"))
    out.append(("truck_wheel_rim", rim, "steel", False, {}, "spin axis y, disc and nuts at +y, origin at the wheel centre"))
    out.append(("truck_link", shackle(), "steel", True, {"pin_upper": (0.0, 0.0, 0.075), "pin_lower": (0.0, 0.0, -0.075)},
                "link: pins along y, 0.15 m apart along z, origin at the centre"))
    return out
