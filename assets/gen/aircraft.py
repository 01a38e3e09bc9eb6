"""A small single-engine low-wing aircraft of the Piper PA-28-161 Warrior II class.

Built in station coordinates (X aft from the spinner tip, Y to the left, Z up from the ground
with the gear at its static extension), then moved to body axes: x forward, y left, z up, origin
at the stated centre of mass (X_CM, 0, Z_CM). Dimensions: README.md, section "Aircraft".
"""
import math

from .airfoil import lifting_surface, naca4
from .geometry import (Mesh, add, cross, grid_patch, lathe, loft, monotone_cubic, mul, prism,
                       rot_x, slab, sub, unit, Part, cap_patch)

# Published PA-28-161 figures (rounded): span 10.67 m, length 7.25 m, height 2.22 m, wing area
# 15.8 m^2, dihedral 7 deg, wheel track 3.05 m, wheelbase 2.0 m, propeller 74 in (1.88 m).
SPAN, LENGTH, HEIGHT = 10.67, 7.25, 2.22
X_LE, ROOT_CHORD, TIP_CHORD, Y_BREAK, DIHEDRAL, Z_WING = 1.70, 1.60, 1.07, 1.80, math.radians(7.0), 0.70
# Weight-and-balance arms (datum 78.4 in ahead of the wing LE): main wheels 109.7 in, nose
# wheel 31.0 in, a mid-range CG 88 in -> 0.244 m aft of the LE. Z_CM is an estimate.
X_CM, Z_CM = X_LE + 0.244, 1.00
X_MAIN, Y_MAIN, X_NOSE = X_LE + 0.795, 1.525, X_LE - 1.204
THRUST_Z, PROP_R, X_PROP = 1.15, 0.94, 0.22
MAIN_TIRE_R, NOSE_TIRE_R = 0.2225, 0.178          # 6.00-6 and 5.00-5 tires, unloaded

# Fuselage stations: X, half width, bottom Z, top Z, superellipse exponent.
STATIONS = [
    (0.29, 0.175, 0.975, 1.325, 2.0), (0.36, 0.30, 0.86, 1.38, 2.1), (0.55, 0.42, 0.74, 1.44, 2.3),
    (0.90, 0.50, 0.68, 1.49, 2.5), (1.25, 0.55, 0.65, 1.53, 2.6), (1.60, 0.575, 0.62, 1.66, 2.6),
    (2.05, 0.58, 0.62, 1.84, 2.6), (2.60, 0.58, 0.62, 1.86, 2.6), (3.10, 0.56, 0.63, 1.83, 2.6),
    (3.60, 0.50, 0.66, 1.70, 2.5), (4.50, 0.38, 0.74, 1.52, 2.4), (5.50, 0.24, 0.84, 1.36, 2.3),
    (6.40, 0.13, 0.93, 1.27, 2.2), (7.06, 0.0, 0.99, 1.22, 2.2)]
_sec = [monotone_cubic([s[0] for s in STATIONS], [s[k] for s in STATIONS]) for k in range(1, 5)]


def section(X):
    return tuple(f(X) for f in _sec)   # w, zb, zt, n


def spow(c, e):
    return math.copysign(abs(c) ** e, c)


def skin(X, t, off=0.0):
    """The fuselage surface at station X and section angle t (0 = left side, pi/2 = top), moved
    `off` along its outward normal."""
    w, zb, zt, n = section(X)
    zc, h = (zb + zt) / 2, (zt - zb) / 2
    p = (X, w * spow(math.cos(t), 2 / n), zc + h * spow(math.sin(t), 2 / n))
    if off == 0.0: return p
    e = 1e-4
    du = sub(skin(X + e, t), skin(X - e, t))
    dv = sub(skin(X, t + e), skin(X, t - e))
    nrm = unit(cross(du, dv))
    if nrm[1] * p[1] + nrm[2] * (p[2] - zc) < 0: nrm = mul(nrm, -1.0)
    return add(p, mul(nrm, off))


def angle_at(X, z, right=False):
    """The section angle where the skin at station X reaches height z (on the left side)."""
    w, zb, zt, n = section(X)
    zc, h = (zb + zt) / 2, (zt - zb) / 2
    s = max(-1.0, min(1.0, (z - zc) / h))
    t = math.asin(spow(s, n / 2))
    return math.pi - t if right else t


def fuselage(ring=48):
    xs = [0.29, 0.31, 0.34, 0.38, 0.44, 0.52, 0.62, 0.75, 0.9] + [1.0 + 0.2 * k for k in range(31)] + [7.06]
    rings = [[skin(X, 2 * math.pi * k / ring) for k in range(ring)] for X in xs]
    return loft("fuselage", rings, cap_end=False)   # the last ring has zero width: a knife edge


def wing():
    """Both wings as one surface through the fuselage: NACA 4415 (the PA-28's 65-415, close),
    constant chord to Y_BREAK, taper to the tip on the leading edge, 7 deg dihedral."""
    outline = naca4(0.04, 0.4, 0.15, 16)
    semi = SPAN / 2

    def chord(y):
        y = abs(y)
        return ROOT_CHORD if y <= Y_BREAK else ROOT_CHORD + (TIP_CHORD - ROOT_CHORD) * (y - Y_BREAK) / (semi - 0.09 - Y_BREAK)

    def place(y, c=None, shift=0.0):
        c = c or chord(y)
        xle = X_LE + ROOT_CHORD - c + shift
        z = Z_WING + abs(y) * math.tan(DIHEDRAL)
        return lambda q: (xle + q[0] * c, y, z + q[1] * c)
    ys = [-(semi - 0.09), -4.6, -3.9, -3.2, -2.5, -Y_BREAK, -1.2, -0.6, 0.0, 0.6, 1.2, Y_BREAK, 2.5, 3.2, 3.9, 4.6, semi - 0.09]
    tip_c = 0.86 * TIP_CHORD
    return lifting_surface("wing", outline, [place(y) for y in ys],
                           root=place(-semi, tip_c, 0.07 * TIP_CHORD), tip=place(semi, tip_c, 0.07 * TIP_CHORD))


def stabilator():
    """All-moving horizontal tail, NACA 0012, span 3.92 m, chord 0.76 m."""
    outline, c, half = naca4(0.0, 0.4, 0.12, 12), 0.76, 3.92 / 2

    def place(y, cc=c, shift=0.0):
        return lambda q: (6.30 + shift + q[0] * cc, y, 1.05 + q[1] * cc)
    ys = [-(half - 0.06), -1.2, -0.5, 0.0, 0.5, 1.2, half - 0.06]
    return lifting_surface("stabilator", outline, [place(y) for y in ys],
                           root=place(-half, 0.85 * c, 0.04), tip=place(half, 0.85 * c, 0.04))


def fin():
    """Fin and rudder, NACA 0010, root chord 1.30 m at the tail cone, tip 0.72 m, top 2.22 m above
    the ground; the rudder's trailing edge is the aircraft's aft end."""
    outline = naca4(0.0, 0.4, 0.10, 12)

    def place(z, c, xle):
        return lambda q: (xle + q[0] * c, q[1] * c, z)
    zs = [1.15, 1.45, 1.75, 2.16]
    secs = [place(z, 1.30 + (0.72 - 1.30) * (z - 1.15) / (2.16 - 1.15), LENGTH - (1.30 + (0.72 - 1.30) * (z - 1.15) / (2.16 - 1.15))) for z in zs]
    return lifting_surface("fin", outline, secs, root=place(1.12, 1.26, LENGTH - 1.28),
                           tip=place(HEIGHT, 0.64, LENGTH - 0.67))


def glazing():
    """Windshield and side windows: thin sheets just proud of the skin."""
    m = Mesh("glass")
    a = 0.42
    m.add("windshield", *slab("w", lambda u, v, off: skin(u, v, off), 1.32, 2.04, a, math.pi - a, 10, 16, 0.002, 0.012).patches)
    for right in (False, True):
        for name, x0, x1 in (("door", 2.12, 2.95), ("rear", 3.03, 3.50)):
            def surf(u, v, off, right=right):
                z1 = min(1.76, section(u)[2] - 0.09)
                return skin(u, angle_at(u, 1.40 + v * (z1 - 1.40), right), off)
            m.add(f"{name}_{'right' if right else 'left'}", *slab("s", surf, x0, x1, 0.0, 1.0, 8, 4, 0.002, 0.012).patches)
    for y in (0.21, -0.21):                          # cowling air inlets (dark openings)
        oval = [(0.075 * math.cos(2 * math.pi * k / 16), 0.04 * math.sin(2 * math.pi * k / 16)) for k in range(16)]
        m.add("inlet", *prism("i", oval, 0.33, 0.42, lambda p, y=y: (p[2], y + p[0], 1.25 + p[1]), smooth=True).patches)
    return m


def stripe():
    """A cheat line along both sides of the fuselage (a band between 46 % and 56 % of the
    section height), and the spinner."""
    m = Mesh("trim")
    for right in (False, True):
        def surf(u, v, off, right=right):
            w, zb, zt, n = section(u)
            return skin(u, angle_at(u, zb + (0.46 + 0.10 * v) * (zt - zb), right), off)
        m.add(f"stripe_{'right' if right else 'left'}", *slab("s", surf, 0.45, 6.85, 0.0, 1.0, 40, 2, 0.001, 0.006).patches)
    spinner = [(0.0, 0.0), (0.045, 0.02), (0.085, 0.05), (0.125, 0.10), (0.155, 0.17), (0.172, 0.25), (0.176, 0.31), (0.0, 0.31)]
    m.parts.append(lathe("spinner", spinner, 32, axis="x", center=(0.0, 0.0, THRUST_Z), creases=[6]))
    return m


def propeller():
    """Two blades, 1.88 m diameter, pitch 1.5 m (blade angle atan(P / 2 pi r)), drawn 30 deg
    from vertical so both the side and the front view show a blade."""
    outline, pitch, phi = naca4(0.02, 0.4, 0.10, 10), 1.5, math.radians(30)
    m = Mesh("propeller")
    for k in range(2):
        ang = phi + k * math.pi

        def place(r, c, shift=0.0):
            beta = math.atan(pitch / (2 * math.pi * max(r, 0.2)))
            d = (0.0, math.sin(ang), math.cos(ang))               # blade axis
            e_t = (0.0, math.cos(ang), -math.sin(ang))            # direction of rotation
            chord_dir = add(mul(e_t, -math.cos(beta)), (math.sin(beta), 0.0, 0.0))
            normal = unit(cross(d, chord_dir))
            if normal[0] > 0: normal = mul(normal, -1.0)       # the cambered face looks forward
            hub = (X_PROP, 0.0, THRUST_Z)
            return lambda q: add(add(add(hub, mul(d, r)), mul(chord_dir, (q[0] - 0.3 + shift) * c)), mul(normal, q[1] * c))
        rs = [0.10, 0.20, 0.35, 0.50, 0.65, 0.78, 0.88]
        cs = [0.09, 0.13, 0.15, 0.15, 0.14, 0.12, 0.095]
        m.add(f"blade{k + 1}", *lifting_surface("b", outline, [place(r, c) for r, c in zip(rs, cs)],
                                                tip=place(PROP_R, 0.05, 0.2)).patches)
    return m


def to_body(p):
    """Station coordinates -> body axes about the centre of mass."""
    return (X_CM - p[0], p[1], p[2] - Z_CM)


def build():
    airframe = Mesh("airframe")
    airframe.parts += [fuselage(), wing(), stabilator(), fin()]
    meshes = {"aircraft_airframe": airframe, "aircraft_glass": glazing(), "aircraft_trim": stripe(),
              "aircraft_propeller": propeller()}
    return {name: m.map(to_body) for name, m in meshes.items()}


def points():
    """Attachment points in body axes (m), for the scene's joints."""
    def b(X, Y, Z): return [round(v, 4) for v in to_body((X, Y, Z))]
    return {
        "main_axle_left": b(X_MAIN, Y_MAIN, MAIN_TIRE_R), "main_axle_right": b(X_MAIN, -Y_MAIN, MAIN_TIRE_R),
        "nose_axle": b(X_NOSE, 0.0, NOSE_TIRE_R),
        "main_strut_top_left": b(X_MAIN, Y_MAIN - 0.13, 0.87), "main_strut_top_right": b(X_MAIN, -(Y_MAIN - 0.13), 0.87),
        "nose_strut_top": b(X_NOSE, 0.0, 0.78),
        "ground_static": round(-Z_CM, 4), "propeller_hub": b(X_PROP, 0.0, THRUST_Z),
    }
