#!/usr/bin/env python3
"""Write constant/triSurface/mould.stl: a cylindrical female mould (cup)
above the sheet, radius R, depth D, closed at the top, open towards the
sheet; normals point out of the tool material, into the cavity (towards
the sheet)."""
import math

R = 0.105       # cup radius [m] (the sheet is clamped at 0.1)
Z0 = 0.002      # sheet mid-surface [m]
D = 0.1         # cup depth [m]
N = 72          # segments round the wall
NZ = 2          # rows up the wall


def facet(out, a, b, c):
    n = [(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
         (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
         (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])]
    m = math.sqrt(sum(v * v for v in n))
    out.append(" facet normal %.9g %.9g %.9g" % tuple(v / m for v in n))
    out.append("  outer loop")
    for p in (a, b, c):
        out.append("   vertex %.9g %.9g %.9g" % p)
    out.append("  endloop")
    out.append(" endfacet")


out = ["solid mould"]
ring = [(R * math.cos(2 * math.pi * k / N), R * math.sin(2 * math.pi * k / N))
        for k in range(N)]
for j in range(NZ):
    z1, z2 = Z0 + D * j / NZ, Z0 + D * (j + 1) / NZ
    for k in range(N):
        (x1, y1), (x2, y2) = ring[k], ring[(k + 1) % N]
        # inward normals: clockwise seen from outside
        facet(out, (x1, y1, z1), (x1, y1, z2), (x2, y2, z2))
        facet(out, (x1, y1, z1), (x2, y2, z2), (x2, y2, z1))
top = (0.0, 0.0, Z0 + D)
for k in range(N):
    (x1, y1), (x2, y2) = ring[k], ring[(k + 1) % N]
    # downward normal
    facet(out, top, (x2, y2, Z0 + D), (x1, y1, Z0 + D))
out.append("endsolid mould")

with open("constant/triSurface/mould.stl", "w") as f:
    f.write("\n".join(out) + "\n")
