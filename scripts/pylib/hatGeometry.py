"""Geometry of the GMT hat section, tutorials/hatSection (seed 000 section 3).

The paper's Fig. 3 (the part with its dimensions) is not in the text, so the
hat is chosen here; the numbers and why are in DEFAULTS and describe().

Cross-section in the (x, z) plane, x across the part (the 335 mm direction of
the blank), z up, y along the part (the 950 mm direction).  The lower tool
is the male hat: flanges at z = 0, walls inclined at wallAngle, crown at
z = height.  The upper tool is the lower profile offset along its normal by
the part thickness (mitre offset: the lines of the straight segments offset
and intersected), so that the closed mould is a cavity of uniform normal
thickness; the press moves the upper tool vertically by its displacement d
above closure (d = 0: closed).  At d the vertical gap on the flat parts is
partThickness + d and the normal gap on the walls partThickness + d cos(wallAngle).

Units metres.  Profiles are lists of (x, z) vertices ordered with x.
"""

import math

import numpy as np

DEFAULTS = {
    # Half width of the crown (top of the male tool) [m]
    "crownHalfWidth": 0.0575,
    # Height of the hat (crown above flange) [m]
    "height": 0.040,
    # Wall angle from the horizontal [deg]
    "wallAngle": 45.0,
    # Length of each flange [m]
    "flange": 0.0634,
    # Thickness of the part, the cavity at closure [m]
    "partThickness": 0.00375,
    # Blank: thickness, developed width across the hat, length along it [m]
    "blankThickness": 0.004,
    "blankWidth": 0.335,
    "blankLength": 0.950,
    # Tool overhang beyond the cavity ends and solid thickness [m]
    "margin": 0.020,
    "wall": 0.010,
}

WHY = """\
Hat section of tutorials/hatSection (seed 000 section 3; Fig. 3 has no
dimensions in the text, so they are chosen):
  crown 2 x {crownHalfWidth:.4f} m, walls {wallAngle:.0f} deg over a height of
  {height:.3f} m, flanges {flange:.4f} m; developed length of the cavity
  (lower tool) {developed:.4f} m.
  The blank ({blankWidth:.3f} m across) centred on the crown ends
  {flow:.4f} m short of each cavity end: the squeeze from the blank thickness
  {blankThickness:.4f} m to the part thickness {partThickness:.5f} m
  (blank volume {blankArea:.4e} m2 per unit length against the cavity
  {cavityArea:.4e} m2) has to push the melt that far, the about 10 mm of
  flow length of the paper.
  The upper tool is the normal (mitre) offset of the lower one by the part
  thickness, so that the closed cavity has a uniform thickness; the press
  moves it vertically."""


def _params(**kw):
    p = dict(DEFAULTS)
    unknown = set(kw) - set(p)
    if unknown:
        raise KeyError(f"unknown hat parameters {sorted(unknown)}")
    p.update(kw)
    return p


def lowerProfile(**kw):
    """Vertices (x, z) of the lower (male) tool surface, x ascending."""
    p = _params(**kw)
    xc = p["crownHalfWidth"]
    xw = xc + p["height"]/math.tan(math.radians(p["wallAngle"]))
    xe = xw + p["flange"]
    H = p["height"]
    return np.array([
        (-xe, 0.0), (-xw, 0.0), (-xc, H), (xc, H), (xw, 0.0), (xe, 0.0)
    ])


def offsetProfile(profile, d):
    """Mitre offset of a polyline by d along its left normal (up for a
    profile running towards +x): every straight segment moves by d, the
    vertices are the intersections of the moved lines; the end vertices
    move along the normal of their segment."""
    pts = np.asarray(profile, dtype=float)
    t = np.diff(pts, axis=0)
    t /= np.linalg.norm(t, axis=1)[:, None]
    n = np.stack([-t[:, 1], t[:, 0]], axis=1)
    out = np.empty_like(pts)
    out[0] = pts[0] + d*n[0]
    out[-1] = pts[-1] + d*n[-1]
    for i in range(1, len(pts) - 1):
        n1, n2 = n[i - 1], n[i]
        out[i] = pts[i] + d*(n1 + n2)/(1.0 + float(n1 @ n2))
    return out


def upperProfile(displacement=0.0, **kw):
    """Upper tool surface at a press displacement above closure [m]."""
    p = _params(**kw)
    up = offsetProfile(lowerProfile(**kw), p["partThickness"])
    up[:, 1] += displacement
    return up


def developedLength(profile):
    pts = np.asarray(profile, dtype=float)
    return float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))


def pointAtArc(profile, s):
    """Point at arc length s from the first vertex (clipped to the ends)."""
    pts = np.asarray(profile, dtype=float)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = min(max(s, 0.0), float(seg.sum()))
    for i, L in enumerate(seg):
        if s <= L or i == len(seg) - 1:
            return pts[i] + (pts[i + 1] - pts[i])*min(s/L, 1.0)
        s -= L


def cavityArea(displacement=0.0, **kw):
    """Area of the cavity cross-section between the tools [m2] (shoelace)."""
    lo = lowerProfile(**kw)
    up = upperProfile(displacement, **kw)
    poly = np.vstack([lo, up[::-1]])
    x, z = poly[:, 0], poly[:, 1]
    return 0.5*abs(float(np.dot(x, np.roll(z, -1)) - np.dot(z, np.roll(x, -1))))


def flowLength(**kw):
    """Distance from each blank end (blank centred on the crown, laid on
    the mid-surface) to the cavity end, along the mid-surface [m]."""
    p = _params(**kw)
    mid = offsetProfile(lowerProfile(**kw), 0.5*p["partThickness"])
    return 0.5*(developedLength(mid) - p["blankWidth"])


def describe(**kw):
    p = _params(**kw)
    return WHY.format(
        developed=developedLength(lowerProfile(**kw)),
        flow=flowLength(**kw),
        blankArea=p["blankWidth"]*p["blankThickness"],
        cavityArea=cavityArea(**kw),
        **p
    )


def _solidTriangles(profile, zCap, y0, y1):
    """Triangles of the closed prism between an x-monotone profile and the
    plane z = zCap, extruded from y0 to y1, with outward normals."""
    pts = np.asarray(profile, dtype=float)
    # Cross-section polygon, counter-clockwise in the (x, z) plane
    cap = np.array([(pts[-1, 0], zCap), (pts[0, 0], zCap)])
    poly = np.vstack([pts, cap])
    x, z = poly[:, 0], poly[:, 1]
    if np.dot(x, np.roll(z, -1)) - np.dot(z, np.roll(x, -1)) < 0:
        poly = poly[::-1]

    def P(q, y):
        return np.array([q[0], y, q[1]])

    def oriented(a, b, c, outward):
        return (a, b, c) if np.cross(b - a, c - a) @ outward > 0 else (a, c, b)

    tris = []
    for i in range(len(poly)):
        p, q = poly[i], poly[(i + 1) % len(poly)]
        t = q - p
        outward = np.array([t[1], 0.0, -t[0]])
        a, b, c, d = P(p, y0), P(q, y0), P(q, y1), P(p, y1)
        tris += [oriented(a, b, c, outward), oriented(a, c, d, outward)]
    # End caps: x-strips between the profile and the cap plane
    for i in range(len(pts) - 1):
        (xa, za), (xb, zb) = pts[i], pts[i + 1]
        for y, ny in ((y0, -1.0), (y1, 1.0)):
            nrm = np.array([0.0, ny, 0.0])
            a, b = P((xa, za), y), P((xb, zb), y)
            c, d = P((xb, zCap), y), P((xa, zCap), y)
            tris += [oriented(a, b, c, nrm), oriented(a, c, d, nrm)]
    return tris


def toolSolid(which="lower", displacement=0.0, width=None, **kw):
    """Triangles of a tool as a closed solid extruded along y over the
    blank length plus the margin on both sides: 'lower' (below its
    profile) or 'upper' (above it, at the press displacement)."""
    p = _params(**kw)
    W = p["blankLength"] if width is None else width
    y0, y1 = -0.5*W - p["margin"], 0.5*W + p["margin"]
    if which == "lower":
        prof = lowerProfile(**kw)
        prof = _extend(prof, p["margin"])
        return _solidTriangles(prof, -p["wall"], y0, y1)
    if which == "upper":
        prof = _extend(upperProfile(displacement, **kw), p["margin"])
        return _solidTriangles(prof, prof[:, 1].max() + p["wall"], y0, y1)
    raise ValueError(f"tool must be lower or upper, not {which!r}")


def _extend(profile, margin):
    """Extend the end segments of a profile by margin (tool overhang)."""
    pts = np.array(profile, dtype=float)
    for i, j in ((0, 1), (-1, -2)):
        t = pts[i] - pts[j]
        pts[i] = pts[i] + margin*t/np.linalg.norm(t)
    return pts


def writeSTL(path, triangles, name="tool"):
    with open(path, "w") as f:
        f.write(f"solid {name}\n")
        for a, b, c in triangles:
            nrm = np.cross(b - a, c - a)
            nrm /= np.linalg.norm(nrm)
            f.write(f"  facet normal {nrm[0]:.9e} {nrm[1]:.9e} {nrm[2]:.9e}\n"
                    "    outer loop\n")
            for v in (a, b, c):
                f.write(f"      vertex {v[0]:.9e} {v[1]:.9e} {v[2]:.9e}\n")
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")


def solidVolume(triangles):
    """Enclosed volume by the divergence theorem [m3] (positive when the
    normals point outwards)."""
    return sum(float(np.dot(a, np.cross(b, c)))/6.0 for a, b, c in triangles)
