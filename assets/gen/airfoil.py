"""NACA four-digit sections and lifting surfaces lofted from them (wings, tails, blades)."""
import math

from .geometry import Part, cap_patch, grid_patch


def naca4(m, p, t, n=20):
    """Closed outline of a NACA mpxx section of unit chord, LE at 0, TE at 1: a list that starts
    at the TE, runs over the upper surface to the LE and back under the lower surface to the TE
    (the TE point appears at both ends). Closed trailing edge (the -0.1036 coefficient)."""
    xs = [0.5 * (1 - math.cos(math.pi * i / n)) for i in range(n + 1)]   # cosine spacing, LE..TE

    def surface(x, sign):
        yt = 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
        if m == 0: yc, dy = 0.0, 0.0
        elif x < p: yc, dy = m / p**2 * (2 * p * x - x * x), 2 * m / p**2 * (p - x)
        else: yc, dy = m / (1 - p)**2 * (1 - 2 * p + 2 * p * x - x * x), 2 * m / (1 - p)**2 * (p - x)
        th = math.atan(dy)
        return (x - sign * yt * math.sin(th), yc + sign * yt * math.cos(th))
    upper = [surface(x, +1) for x in reversed(xs)]
    lower = [surface(x, -1) for x in xs[1:]]
    upper[0] = lower[-1] = (1.0, 0.0)
    return upper + lower


def camber_outline(outline):
    """The same outline collapsed onto its camber line (zero thickness): lofting the last section
    into it closes a wing tip smoothly (upper and lower points weld pairwise)."""
    n = (len(outline) - 1) // 2
    upper, lower = outline[:n + 1], outline[n:]
    mid = [((u[0] + l[0]) / 2, (u[1] + l[1]) / 2) for u, l in zip(upper, reversed(lower))]
    return mid + list(reversed(mid))[1:]


def lifting_surface(name, outline, places, root=None, tip=None):
    """A surface lofted through one section outline placed by each map in `places` (a map takes
    a unit-chord point (x, y) to 3-D). `root` and `tip` place the camber line that closes each
    end smoothly (a rounded tip); without them the end gets a flat cap at its own section."""
    rings = [[place(q) for q in outline] for place in places]
    mid = camber_outline(outline)
    if root: rings.insert(0, [root(q) for q in mid])
    if tip: rings.append([tip(q) for q in mid])
    patches = [grid_patch(rings, wrap_points=False)]
    if not root: patches.append(cap_patch(rings[0]))
    if not tip: patches.append(cap_patch(rings[-1]))
    return Part(name, patches)
