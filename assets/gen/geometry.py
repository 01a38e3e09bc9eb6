"""Closed triangle meshes from lofts, lathes and slabs (Python standard library only).

A Mesh is a list of parts; a part is one closed surface made of patches. A patch is a grid of
points whose vertex normals are averaged over the patch only, so the seams between patches are
creases (box edges, a cap on a cylinder) while each patch is smooth. Every part is checked when
it is finished: after welding equal positions each edge has exactly two triangles, the triangles
are wound consistently (propagated across the part), and outward (positive enclosed volume).
The renderer lights the side a triangle's winding faces (render/gl_renderer.cc flips the normal
of a back face), so the winding must be outward everywhere.
"""
import math

# ---------------------------------------------------------------- small vector helpers
def add(a, b): return (a[0] + b[0], a[1] + b[1], a[2] + b[2])
def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def mul(a, s): return (a[0] * s, a[1] * s, a[2] * s)
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a): return math.sqrt(dot(a, a))
def unit(a):
    n = norm(a)
    return (a[0] / n, a[1] / n, a[2] / n) if n > 0 else (0.0, 0.0, 1.0)
def lerp(a, b, t): return a + (b - a) * t


def rot_x(p, ang):
    c, s = math.cos(ang), math.sin(ang)
    return (p[0], c * p[1] - s * p[2], s * p[1] + c * p[2])
def rot_y(p, ang):
    c, s = math.cos(ang), math.sin(ang)
    return (c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2])
def rot_z(p, ang):
    c, s = math.cos(ang), math.sin(ang)
    return (c * p[0] - s * p[1], s * p[0] + c * p[1], p[2])


def monotone_cubic(xs, ys):
    """Fritsch-Carlson monotone cubic through (xs, ys): a smooth profile that does not overshoot."""
    n = len(xs)
    d = [(ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]) for i in range(n - 1)]
    m = [d[0]] + [0.0 if d[i - 1] * d[i] <= 0 else (d[i - 1] + d[i]) / 2 for i in range(1, n - 1)] + [d[-1]]
    for i in range(n - 1):
        if d[i] == 0:
            m[i] = m[i + 1] = 0.0
            continue
        a, b = m[i] / d[i], m[i + 1] / d[i]
        s = a * a + b * b
        if s > 9:
            t = 3 / math.sqrt(s)
            m[i], m[i + 1] = t * a * d[i], t * b * d[i]

    def f(x):
        if x <= xs[0]: return ys[0]
        if x >= xs[-1]: return ys[-1]
        i = max(k for k in range(n - 1) if xs[k] <= x)
        h = xs[i + 1] - xs[i]
        t = (x - xs[i]) / h
        h00, h10 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t
        h01, h11 = -2 * t**3 + 3 * t**2, t**3 - t**2
        return h00 * ys[i] + h10 * h * m[i] + h01 * ys[i + 1] + h11 * h * m[i + 1]
    return f


# ---------------------------------------------------------------- patches and parts
class Patch:
    """Positions and triangles; vertex normals are the area-weighted mean of the face normals."""
    def __init__(self):
        self.points, self.tris = [], []

    def normals(self):
        acc = [(0.0, 0.0, 0.0)] * len(self.points)
        for a, b, c in self.tris:
            fn = cross(sub(self.points[b], self.points[a]), sub(self.points[c], self.points[a]))
            for i in (a, b, c): acc[i] = add(acc[i], fn)
        return [unit(n) for n in acc]


def grid_patch(rings, wrap_rings=False, wrap_points=True):
    """Surface through rings of points (each ring a list, all of one length, or a single point at
    either end: an apex). wrap_points joins each ring's last point to its first; wrap_rings
    joins the last ring to the first (a torus)."""
    p = Patch()
    index = []
    for ring in rings:
        index.append(list(range(len(p.points), len(p.points) + len(ring))))
        p.points.extend(ring)
    nr = len(rings)
    for i in range(nr if wrap_rings else nr - 1):
        A, B = index[i], index[(i + 1) % nr]
        if len(A) == 1 or len(B) == 1:          # an apex: a fan
            ring, apex, flip = (B, A[0], False) if len(A) == 1 else (A, B[0], True)
            m = len(ring)
            for j in range(m if wrap_points else m - 1):
                a, b = ring[j], ring[(j + 1) % m]
                p.tris.append((apex, b, a) if not flip else (apex, a, b))
            continue
        m = len(A)
        for j in range(m if wrap_points else m - 1):
            j1 = (j + 1) % m
            p.tris.append((A[j], B[j], B[j1]))
            p.tris.append((A[j], B[j1], A[j1]))
    return p


def cap_patch(ring):
    """A flat cap over a closed ring (a fan from its centroid); orientation fixed by the part."""
    pts = [q for i, q in enumerate(ring) if _key(q) != _key(ring[i - 1])]   # drop repeated points
    c = mul(tuple(map(sum, zip(*pts))), 1.0 / len(pts))
    return grid_patch([[c], pts])


def _key(p):
    return (round(p[0], 6), round(p[1], 6), round(p[2], 6))


class Part:
    """One closed surface: patches whose seams coincide point for point."""
    def __init__(self, name, patches):
        self.name, self.patches = name, list(patches)
        self._orient()

    def _orient(self):
        faces, ids, welded = [], {}, []
        for pi, patch in enumerate(self.patches):
            for ti, (a, b, c) in enumerate(patch.tris):
                w = [ids.setdefault(_key(patch.points[i]), len(ids)) for i in (a, b, c)]
                if len(set(w)) < 3:
                    raise ValueError(f"part '{self.name}': degenerate triangle at {patch.points[a]}")
                faces.append((pi, ti)); welded.append(w)
        edges = {}
        for f, (a, b, c) in enumerate(welded):
            for u, v in ((a, b), (b, c), (c, a)):
                edges.setdefault((min(u, v), max(u, v)), []).append(f)
        bad = [e for e, fs in edges.items() if len(fs) != 2]
        if bad:
            raise ValueError(f"part '{self.name}' is not closed: {len(bad)} edges without exactly two faces")
        flip = [None] * len(welded)
        for seed in range(len(welded)):               # propagate a consistent winding
            if flip[seed] is not None: continue
            flip[seed] = False
            stack = [seed]
            while stack:
                f = stack.pop()
                w = welded[f][::-1] if flip[f] else welded[f]
                for u, v in ((w[0], w[1]), (w[1], w[2]), (w[2], w[0])):
                    for g in edges[(min(u, v), max(u, v))]:
                        if g == f: continue
                        wg = welded[g]
                        # a neighbour whose own winding runs the edge the same way must flip
                        want = any((wg[k], wg[(k + 1) % 3]) == (u, v) for k in range(3))
                        if flip[g] is None:
                            flip[g] = want
                            stack.append(g)
                        elif flip[g] != want:
                            raise ValueError(f"part '{self.name}' is not orientable")
        for (pi, ti), fl in zip(faces, flip):
            if fl:
                a, b, c = self.patches[pi].tris[ti]
                self.patches[pi].tris[ti] = (a, c, b)
        if self.volume() < 0:
            for patch in self.patches:
                patch.tris = [(a, c, b) for a, b, c in patch.tris]

    def volume(self):
        v = 0.0
        for patch in self.patches:
            for a, b, c in patch.tris:
                v += dot(patch.points[a], cross(patch.points[b], patch.points[c])) / 6.0
        return v

    def centroid_moment(self):
        """(volume, first moment of volume) of the enclosed solid (divergence theorem)."""
        vol, m = 0.0, (0.0, 0.0, 0.0)
        for patch in self.patches:
            for a, b, c in patch.tris:
                pa, pb, pc = patch.points[a], patch.points[b], patch.points[c]
                dv = dot(pa, cross(pb, pc)) / 6.0
                vol += dv
                m = add(m, mul(add(add(pa, pb), pc), dv / 4.0))
        return vol, m


class Mesh:
    def __init__(self, name):
        self.name, self.parts = name, []

    def add(self, name, *patches):
        self.parts.append(Part(name, patches))
        return self

    def extend(self, other):
        self.parts.extend(other.parts)
        return self

    def map(self, fn):
        """Applies a point map (a rigid motion) to every part; winding is re-checked."""
        out = Mesh(self.name)
        for part in self.parts:
            patches = []
            for patch in part.patches:
                q = Patch()
                q.points, q.tris = [fn(p) for p in patch.points], list(patch.tris)
                patches.append(q)
            out.parts.append(Part(part.name, patches))
        return out

    def translate(self, d):
        return self.map(lambda p: add(p, d))

    def bounds(self):
        pts = [p for part in self.parts for patch in part.patches for p in patch.points]
        return tuple(min(p[k] for p in pts) for k in range(3)), tuple(max(p[k] for p in pts) for k in range(3))

    def centroid(self):
        vol, m = 0.0, (0.0, 0.0, 0.0)
        for part in self.parts:
            v, mp = part.centroid_moment()
            vol += v; m = add(m, mp)
        return mul(m, 1.0 / vol), vol

    def triangles(self):
        return sum(len(patch.tris) for part in self.parts for patch in part.patches)


# ---------------------------------------------------------------- shapes
def circle(r, n, center=(0.0, 0.0, 0.0), axis="y", phase=0.0):
    """n points on a circle of radius r about `axis` through center."""
    out = []
    for k in range(n):
        a = phase + 2 * math.pi * k / n
        c, s = r * math.cos(a), r * math.sin(a)
        if axis == "x": q = (0.0, c, s)
        elif axis == "y": q = (s, 0.0, c)
        else: q = (c, s, 0.0)
        out.append(add(center, q))
    return out


def lathe(name, profile, n, axis="y", center=(0.0, 0.0, 0.0), creases=(), closed_loop=False):
    """A surface of revolution: profile is [(r, h)] along `axis` (points with r = 0 become apexes).
    Profile indices in `creases` start a new smooth patch (a sharp edge). closed_loop: the
    profile is a loop (a torus-like tire)."""
    def ring(r, h):
        c = add(center, (h if axis == "x" else 0.0, h if axis == "y" else 0.0, h if axis == "z" else 0.0))
        return [c] if r == 0 else circle(r, n, c, axis)
    cuts = sorted(set([0] + list(creases)))
    pts = list(profile) + ([profile[0]] if closed_loop else [])
    ends = cuts[1:] + [len(pts) - 1]
    patches = []
    for a, b in zip(cuts, ends):
        patches.append(grid_patch([ring(r, h) for r, h in pts[a:b + 1]]))
    if not closed_loop:
        for r, h in (profile[0], profile[-1]):
            if r != 0: patches.append(cap_patch(ring(r, h)))
    return Part(name, patches)


def loft(name, rings, cap_start=True, cap_end=True, wrap_points=True):
    """A smooth side surface through rings, with flat caps (creases) at the open ends; a
    single-point ring at an end closes it smoothly instead."""
    patches = [grid_patch(rings, wrap_points=wrap_points)]
    if cap_start and len(rings[0]) > 1: patches.append(cap_patch(rings[0]))
    if cap_end and len(rings[-1]) > 1: patches.append(cap_patch(rings[-1]))
    return Part(name, patches)


def box(name, lo, hi):
    """An axis-aligned box with flat faces."""
    x0, y0, z0 = lo; x1, y1, z1 = hi
    c = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    faces = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    patches = []
    for f in faces:
        p = Patch()
        p.points = [c[i] for i in f]
        p.tris = [(0, 1, 2), (0, 2, 3)]
        patches.append(p)
    return Part(name, patches)


def prism(name, outline, z0, z1, frame=lambda p: p, smooth=False):
    """An extruded closed outline [(u, v)] from w = z0 to z1 (local u, v, w mapped by `frame`):
    flat side faces (smooth=False) or one smooth side (round outlines)."""
    bot = [frame((u, v, z0)) for u, v in outline]
    top = [frame((u, v, z1)) for u, v in outline]
    if smooth:
        sides = [grid_patch([bot, top])]
    else:
        sides = []
        m = len(outline)
        for j in range(m):
            p = Patch()
            p.points = [bot[j], bot[(j + 1) % m], top[(j + 1) % m], top[j]]
            p.tris = [(0, 1, 2), (0, 2, 3)]
            sides.append(p)
    return Part(name, sides + [cap_patch(bot), cap_patch(top)])


def rounded_rect(hx, hy, r, k=6, cx=0.0, cy=0.0):
    """A closed outline: rectangle of half sizes hx, hy with corner radius r, k points per corner."""
    out = []
    for qx, qy, a0 in ((1, 1, 0.0), (-1, 1, 0.5 * math.pi), (-1, -1, math.pi), (1, -1, 1.5 * math.pi)):
        ox, oy = cx + qx * (hx - r), cy + qy * (hy - r)
        for i in range(k):
            a = a0 + 0.5 * math.pi * i / (k - 1)
            out.append((ox + r * math.cos(a), oy + r * math.sin(a)))
    return out


def slab(name, surface, u0, u1, v0, v1, nu, nv, t0, t1):
    """A thin closed sheet lying on a parametric surface: surface(u, v, t) is the point at
    parameters (u, v) offset t along the surface normal. The sheet spans [u0, u1] x [v0, v1]
    and offsets t0 (inner face) to t1 (outer face); its edges are creases."""
    us = [lerp(u0, u1, i / nu) for i in range(nu + 1)]
    vs = [lerp(v0, v1, j / nv) for j in range(nv + 1)]
    outer = [[surface(u, v, t1) for v in vs] for u in us]
    inner = [[surface(u, v, t0) for v in vs] for u in us]
    patches = [grid_patch(outer, wrap_points=False), grid_patch(inner, wrap_points=False)]
    for edge in (lambda g: g[0], lambda g: g[-1], lambda g: [r[0] for r in g], lambda g: [r[-1] for r in g]):
        patches.append(grid_patch([edge(inner), edge(outer)], wrap_points=False))
    return Part(name, patches)


# ---------------------------------------------------------------- output
def _fmt(x, digits):
    s = f"{x:.{digits}f}"
    return "0" if float(s) == 0 else s.rstrip("0").rstrip(".") if "." in s else s


def write_obj(mesh, path, material, color, header):
    """Writes mesh to path (OBJ with per-vertex normals, one group per part) and its .mtl."""
    mtl = path.with_suffix(".mtl")
    lines = [f"# {line}" for line in header] + [f"mtllib {mtl.name}", f"o {mesh.name}"]
    base = 1
    for part in mesh.parts:
        lines += [f"g {part.name}", f"usemtl {material}"]
        for patch in part.patches:
            for p, n in zip(patch.points, patch.normals()):
                lines.append("v " + " ".join(_fmt(c, 5) for c in p))
                lines.append("vn " + " ".join(_fmt(c, 4) for c in n))
            for a, b, c in patch.tris:
                lines.append(f"f {a + base}//{a + base} {b + base}//{b + base} {c + base}//{c + base}")
            base += len(patch.points)
    path.write_text("\n".join(lines) + "\n")
    r, g, b = color
    mtl.write_text("\n".join([f"# {header[0]}", f"newmtl {material}", f"Kd {r:.3f} {g:.3f} {b:.3f}",
                              "Ka 0 0 0", "Ks 0.2 0.2 0.2", "Ns 32", "d 1", "illum 2"]) + "\n")
