"""Landing gear of the aircraft: oleo cylinders (fixed to the airframe), pistons (the sliding
lower legs that carry the axles) and the wheel (tire and hub).

Cylinder meshes have their origin at the top mounting point, the strut axis along z, the piston
coming out at the bottom. Piston and wheel meshes have their origin at their own centre of
volume (the centre of mass of a uniform part); the axle point is listed with each.
"""
import math

from .geometry import Mesh, box, lathe, prism, rounded_rect


def cylinder(length, name):
    """An oleo cylinder: a tube of 80 mm outside diameter with a gland nut at the bottom and a
    mounting block at the top (the part inside the wing or the cowling)."""
    m = Mesh(name)
    prof = [(0.0, 0.0), (0.040, 0.0), (0.040, -(length - 0.03)), (0.046, -(length - 0.03)),
            (0.046, -length), (0.0, -length)]
    m.parts.append(lathe("tube", prof, 32, axis="z", creases=[1, 2, 3, 4]))
    m.parts.append(box("mount", (-0.07, -0.05, -0.01), (0.07, 0.05, 0.04)))
    return m


def tire_profile(r_out, width, r_bead):
    """Cross-section loop of a tire (r, y about its spin axis y): tread crown with rounded
    shoulders, bulged sidewalls, bead seats at r_bead."""
    hw, h = width / 2, r_out - r_bead
    pts = []
    n = 10
    for k in range(n + 1):                        # the crown and shoulders, +y to -y
        a = math.pi * (0.5 - k / n)
        y = hw * 0.92 * math.copysign(abs(math.sin(a)) ** 0.35, math.sin(a))
        r = r_out - 0.18 * h * (1 - abs(math.cos(a)) ** 0.6)
        pts.append((r, y))
    side = [(r_bead + h * f, hw * (0.86 + 0.14 * math.sin(math.pi * f))) for f in (0.62, 0.4, 0.2, 0.05)]
    pts += [(r, -y) for r, y in side] + [(r_bead, -hw * 0.80), (r_bead, hw * 0.80)] + [(r, y) for r, y in reversed(side)]
    return pts


def aircraft_wheel():
    """A 6.00-6 main wheel: outside diameter 0.445 m, section width 0.16 m, rim 6 in. Spin axis y,
    the outer (bolted) face at +y."""
    tire = Mesh("tire")
    prof = tire_profile(0.2225, 0.16, 0.080)
    tire.parts.append(lathe("tire", prof, 48, axis="y", closed_loop=True))
    hub = Mesh("hub")
    hp = [(0.0, 0.072), (0.036, 0.072), (0.042, 0.062), (0.046, 0.046), (0.074, 0.046), (0.080, 0.062),
          (0.089, 0.062), (0.089, 0.052), (0.080, 0.050), (0.080, -0.050), (0.089, -0.052), (0.089, -0.062),
          (0.080, -0.062), (0.074, -0.046), (0.046, -0.046), (0.042, -0.062), (0.036, -0.072), (0.0, -0.072)]
    hub.parts.append(lathe("hub", hp, 32, axis="y", creases=range(1, len(hp) - 1)))
    for k in range(6):                            # through-bolts: show the wheel turning
        a = 2 * math.pi * k / 6
        for side in (1, -1):
            c = (0.060 * math.cos(a), 0.060 * math.sin(a))
            hexagon = [(c[0] + 0.008 * math.cos(j * math.pi / 3), c[1] + 0.008 * math.sin(j * math.pi / 3)) for j in range(6)]
            w0, w1 = sorted((side * 0.040, side * 0.054))
            hub.parts.append(prism("bolt", hexagon, w0, w1, lambda p: (p[0], p[2], p[1])))
    return tire, hub


def main_piston(rod_length=0.32):
    """Main-gear lower leg: a chrome rod (56 mm), an axle fitting and a stub axle to +y carrying
    the wheel 0.13 m from the strut axis. Axle centre at (0, 0.13, 0) before centring."""
    m = Mesh("main_piston")
    m.parts.append(lathe("rod", [(0.0, 0.035), (0.028, 0.035), (0.028, 0.035 + rod_length), (0.0, 0.035 + rod_length)],
                         24, axis="z", creases=[1, 2]))
    m.parts.append(box("fitting", (-0.045, -0.04, -0.035), (0.045, 0.05, 0.040)))
    m.parts.append(lathe("axle", [(0.0, 0.04), (0.022, 0.04), (0.022, 0.21), (0.0, 0.21)], 20, axis="y", creases=[1, 2]))
    m.parts.append(box("torque_arm", (-0.12, -0.015, -0.02), (-0.04, 0.015, 0.02)))   # brake torque plate
    return m, (0.0, 0.13, 0.0)


def nose_piston(rod_length=0.30, tire_r=0.178, half_gap=0.085):
    """Nose-gear lower leg: a rod into a fork crown, two fork legs either side of the wheel and
    the axle between them. Axle centre at the origin before centring."""
    m = Mesh("nose_piston")
    crown = tire_r + 0.03
    m.parts.append(lathe("rod", [(0.0, crown + 0.03), (0.026, crown + 0.03), (0.026, crown + 0.03 + rod_length),
                                 (0.0, crown + 0.03 + rod_length)], 24, axis="z", creases=[1, 2]))
    m.parts.append(box("crown", (-0.045, -(half_gap + 0.02), crown), (0.045, half_gap + 0.02, crown + 0.03)))
    for s in (1, -1):
        leg = rounded_rect(0.03, 0.009, 0.008, 4)
        m.parts.append(prism("fork_leg", leg, -0.02, crown + 0.001, lambda p, s=s: (p[0], s * (half_gap + 0.01) + p[1], p[2])))
    m.parts.append(lathe("axle", [(0.0, -(half_gap + 0.025)), (0.014, -(half_gap + 0.025)), (0.014, half_gap + 0.025),
                                  (0.0, half_gap + 0.025)], 16, axis="y", creases=[1, 2]))
    return m, (0.0, 0.0, 0.0)
