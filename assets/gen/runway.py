"""Runway obstacle: a unit cosine bump, scaled in the scene to its diameter and height.
Dimensions: README.md, "Runway".
"""
import math

from .geometry import Mesh, lathe


def bump(steps=16):
    """z = (1 + cos(2 pi r)) / 2 for r <= 1/2: diameter 1, height 1, base disc on z = 0, centred
    on the origin. A scene scales it by [D, W, H]; along x that is the profile
    z = H/2 (1 + cos(2 pi xi / D)) of docs/method.md's obstacle."""
    prof = [(0.0, 0.0), (0.5, 0.0)]
    for k in range(1, steps + 1):
        r = 0.5 - 0.5 * k / steps
        prof.append((r, (1 + math.cos(2 * math.pi * r)) / 2))
    m = Mesh("bump")
    m.parts.append(lathe("dome", prof, 48, axis="z", creases=[1]))
    return m
