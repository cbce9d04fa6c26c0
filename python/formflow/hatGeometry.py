"""Geometry of the GMT hat section, tutorials/processChains/hatSection (Doerr et al. section 3).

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
Hat section of tutorials/processChains/hatSection (Doerr et al. section 3; Fig. 3 has no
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
    profile running towards +x): every straight segment moves by d (a
    number, or one per segment), the vertices are the intersections of the
    moved lines; the end vertices move along the normal of their
    segment."""
    pts = np.asarray(profile, dtype=float)
    t = np.diff(pts, axis=0)
    t /= np.linalg.norm(t, axis=1)[:, None]
    n = np.stack([-t[:, 1], t[:, 0]], axis=1)
    ds = np.broadcast_to(np.asarray(d, dtype=float), (len(t),))
    out = np.empty_like(pts)
    out[0] = pts[0] + ds[0]*n[0]
    out[-1] = pts[-1] + ds[-1]*n[-1]
    for i in range(1, len(pts) - 1):
        # Intersection of the two moved lines: q.n1 = d1, q.n2 = d2
        # relative to the vertex
        N = np.array([n[i - 1], n[i]])
        out[i] = pts[i] + np.linalg.solve(N, [ds[i - 1], ds[i]])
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


def _toolSection(which, displacement, width, **kw):
    """(profile, zCap, y0, y1) of a tool's prism: its profile with the
    overhang, the plane closing it, its extent along y."""
    p = _params(**kw)
    W = p["blankLength"] if width is None else width
    y0, y1 = -0.5*W - p["margin"], 0.5*W + p["margin"]
    if which == "lower":
        prof = _extend(lowerProfile(**kw), p["margin"])
        return prof, -p["wall"], y0, y1
    if which == "upper":
        prof = _extend(upperProfile(displacement, **kw), p["margin"])
        return prof, prof[:, 1].max() + p["wall"], y0, y1
    raise ValueError(f"tool must be lower or upper, not {which!r}")


def toolSolid(which="lower", displacement=0.0, width=None, **kw):
    """Triangles of a tool as a closed solid extruded along y over the
    blank length plus the margin on both sides: 'lower' (below its
    profile) or 'upper' (above it, at the press displacement)."""
    return _solidTriangles(*_toolSection(which, displacement, width, **kw))


def toolMould(which="lower", displacement=0.0, width=None, **kw):
    """The tool as a mouldGeometry.Mould (written by the one STL writer,
    9-digit exponent format as always), with its analytic volume: the
    cross-section (profile closed by the cap plane) times its length.  Its
    end caps are strips meeting the cap plane in T-junctions: closed, not
    edge-manifold, so the volume is its check."""
    from .mouldGeometry import Mould
    prof, zCap, y0, y1 = _toolSection(which, displacement, width, **kw)
    poly = np.vstack([prof, [(prof[-1, 0], zCap), (prof[0, 0], zCap)]])
    x, z = poly[:, 0], poly[:, 1]
    section = 0.5*abs(float(np.dot(x, np.roll(z, -1))
                            - np.dot(z, np.roll(x, -1))))
    desc = (f"Hat-section {which} tool (hatGeometry, Doerr et al. section 3):"
            f" the profile of describe() extended by the margin, closed"
            f" at z = {zCap:g} m, from y = {y0:g} to {y1:g} m, at the press"
            f" displacement {displacement:g} m.\n")
    return Mould.fromTriangles(which, _solidTriangles(prof, zCap, y0, y1),
                               section*(y1 - y0), description=desc,
                               openEdges=None, fmt="%.9e")


def _extend(profile, margin):
    """Extend the end segments of a profile by margin (tool overhang)."""
    pts = np.array(profile, dtype=float)
    for i, j in ((0, 1), (-1, -2)):
        t = pts[i] - pts[j]
        pts[i] = pts[i] + margin*t/np.linalg.norm(t)
    return pts


def writeSTL(path, triangles, name="tool"):
    """The triangles of toolSolid as an ASCII STL (mouldGeometry.writeSTL,
    the one STL writer)."""
    from .mouldGeometry import writeSTL as write
    write(path, np.array([np.array(t) for t in triangles]), name, "%.9e")


def solidVolume(triangles):
    """Enclosed volume by the divergence theorem [m3] (positive when the
    normals point outwards)."""
    return sum(float(np.dot(a, np.cross(b, c)))/6.0 for a, b, c in triangles)


# ---------------------------------------------------------------------------
# Flow mesh: the cavity between the tools as a blockMesh
# ---------------------------------------------------------------------------

BLOCKMESH_BANNER = """\
/*--------------------------------*- C++ -*----------------------------------*\\
  formFlowFoam tutorial {case}
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      blockMeshDict;
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""

BLOCKMESH_NOTE_2D = """\
// Written by python/formflow/hatGeometry.py (blockMeshDict): the cavity of
// the hat section between the lower tool and the upper tool at the press
// displacement d = {d:.6g} m above closure, one block per straight segment
// of the profile (flange, wall, crown, wall, flange), {nAcross} cells across
// the gap, cells of about {dAlong:.4g} m along it; {depth:.4g} m deep in y
// (one cell, empty front and back: a plane-strain cross-section).
// Patches: lowerWall, upperWall (the tools), ventLeft, ventRight (the
// cavity ends), frontAndBack.

scale   1;

"""

BLOCKMESH_NOTE_3D = """\
// Written by python/formflow/hatGeometry.py (blockMeshDict, nY > 1): the
// cavity of the hat section between the lower tool and the upper tool at
// the press displacement d = {d:.6g} m above closure, one block per
// straight segment of the profile (flange, wall, crown, wall, flange),
// {nAcross} cells across the gap, cells of about {dAlong:.4g} m along it;
// extruded {depth:.4g} m along y (the part, from -{half:.4g} to +{half:.4g} m) in
// {nY} cells.
// Patches: lowerWall, upperWall (the tools), ventLeft, ventRight (the
// cavity ends along x), ventFront (y+), ventBack (y-) (the part's ends:
// the air leaves there too).

scale   1;

"""


def blockMeshBlocks(displacement=0.25e-3, dAlong=1e-3, nAcross=8, **kw):
    """Blocks of the cavity: a list of (lower0, lower1, upper1, upper0,
    nAlong) in (x, z), one per straight segment of the profile."""
    p = _params(**kw)
    lo = lowerProfile(**kw)
    up = upperProfile(displacement, **kw)
    mid = 0.5*(lo + up)
    blocks = []
    for i in range(len(lo) - 1):
        L = float(np.linalg.norm(mid[i + 1] - mid[i]))
        n = max(int(round(L/dAlong)), 1)
        blocks.append((lo[i], lo[i + 1], up[i + 1], up[i], n))
    return blocks


def blockMeshDict(displacement=0.25e-3, dAlong=1e-3, nAcross=8,
                  depth=5e-3, nY=1, **kw):
    """Text of system/blockMeshDict of the flow cavity at a press
    displacement [m]: x across the hat, z up, extruded along y from
    -depth/2 to +depth/2.  nY = 1: one cell, empty front and back (a
    plane-strain slice); nY > 1: nY cells, the y ends are vents
    (ventFront at y+, ventBack at y-; the fine, 3D variant)."""
    if nY == 1:
        header = BLOCKMESH_BANNER.format(case="hatSection/flow") \
            + BLOCKMESH_NOTE_2D.format(
                d=displacement, nAcross=nAcross, dAlong=dAlong, depth=depth)
    else:
        header = BLOCKMESH_BANNER.format(case="hatSection/fine/flow") \
            + BLOCKMESH_NOTE_3D.format(
                d=displacement, nAcross=nAcross, dAlong=dAlong, depth=depth,
                half=0.5*depth, nY=nY)
    return blockMeshDictOfProfiles(
        lowerProfile(**kw), upperProfile(displacement, **kw), dAlong,
        nAcross, depth, header, nY)


def blockMeshDictOfProfiles(lo, up, dAlong, nAcross, depth, header, nY=1):
    """blockMeshDict text of the region between two profiles of the same
    number of vertices (one block between each pair of segments); nY
    cells along y (nY > 1: the y ends are the patches ventFront and
    ventBack instead of the empty frontAndBack)."""
    lo = np.asarray(lo, dtype=float)
    up = np.asarray(up, dtype=float)
    nv = len(lo)
    yF, yB = 0.5*depth, -0.5*depth
    # Vertex numbering: 4 per profile vertex j: lower and upper at y+,
    # lower and upper at y- (hex order: along x, up z, then towards -y:
    # right-handed since x cross z = -y)
    verts = []
    for j in range(nv):
        verts += [(lo[j][0], yF, lo[j][1]), (up[j][0], yF, up[j][1]),
                  (lo[j][0], yB, lo[j][1]), (up[j][0], yB, up[j][1])]

    def V(j, which):
        return 4*j + {"lF": 0, "uF": 1, "lB": 2, "uB": 3}[which]

    mid = 0.5*(lo + up)
    nAlong = [max(int(round(float(np.linalg.norm(mid[i + 1] - mid[i]))
                                /dAlong)), 1) for i in range(nv - 1)]
    out = [header]
    out.append("vertices\n(\n")
    for i, v in enumerate(verts):
        out.append("    (%.12g %.12g %.12g)    // %d\n" % (v + (i,)))
    out.append(");\n\nblocks\n(\n")
    for j in range(nv - 1):
        out.append(
            "    hex (%d %d %d %d %d %d %d %d) (%d %d 1) simpleGrading "
            "(1 1 1)\n" % (V(j, "lF"), V(j + 1, "lF"), V(j + 1, "uF"),
                            V(j, "uF"), V(j, "lB"), V(j + 1, "lB"),
                            V(j + 1, "uB"), V(j, "uB"), nAlong[j], nAcross)
            if nY == 1 else
            "    hex (%d %d %d %d %d %d %d %d) (%d %d %d) simpleGrading "
            "(1 1 1)\n" % (V(j, "lF"), V(j + 1, "lF"), V(j + 1, "uF"),
                            V(j, "uF"), V(j, "lB"), V(j + 1, "lB"),
                            V(j + 1, "uB"), V(j, "uB"), nAlong[j], nAcross,
                            nY))
    out.append(");\n\nboundary\n(\n")

    def patch(name, ptype, faces):
        s = "    %s\n    {\n        type %s;\n        faces\n        (\n" \
            % (name, ptype)
        s += "".join("            (%d %d %d %d)\n" % f for f in faces)
        return s + "        );\n    }\n"

    nb = nv - 1
    out.append(patch("lowerWall", "wall", [
        (V(j, "lF"), V(j, "lB"), V(j + 1, "lB"), V(j + 1, "lF"))
        for j in range(nb)]))
    out.append(patch("upperWall", "wall", [
        (V(j, "uF"), V(j + 1, "uF"), V(j + 1, "uB"), V(j, "uB"))
        for j in range(nb)]))
    out.append(patch("ventLeft", "patch", [
        (V(0, "lF"), V(0, "uF"), V(0, "uB"), V(0, "lB"))]))
    out.append(patch("ventRight", "patch", [
        (V(nb, "lF"), V(nb, "lB"), V(nb, "uB"), V(nb, "uF"))]))
    front = [(V(j, "lF"), V(j + 1, "lF"), V(j + 1, "uF"), V(j, "uF"))
             for j in range(nb)]
    back = [(V(j, "lB"), V(j, "uB"), V(j + 1, "uB"), V(j + 1, "lB"))
            for j in range(nb)]
    if nY == 1:
        out.append(patch("frontAndBack", "empty",
                         [f for fb in zip(front, back) for f in fb]))
    else:
        out.append(patch("ventFront", "patch", front))
        out.append(patch("ventBack", "patch", back))
    out.append(");\n\n"
               "// ******************************************************"
               "******************* //\n")
    return "".join(out)


def writeBlockMeshDict(path, **kw):
    with open(path, "w") as f:
        f.write(blockMeshDict(**kw))


# ---------------------------------------------------------------------------
# A synthetic formed sheet (for developing and testing the flow side)
# ---------------------------------------------------------------------------

def sheetThickness(displacement=0.25e-3, **kw):
    """Thickness of the formed sheet on each segment of the profile at the
    press displacement: the blank thickness, or the normal gap of the
    cavity where that is smaller (the walls: partThickness + d
    cos(wallAngle); the forming press thins the sheet there)."""
    p = _params(**kw)
    lo = lowerProfile(**kw)
    gapWall = p["partThickness"] + displacement*math.cos(
        math.radians(p["wallAngle"]))
    return np.array([
        p["blankThickness"] if abs(b[1] - a[1]) < 1e-12
        else min(p["blankThickness"], gapWall)
        for a, b in zip(lo[:-1], lo[1:])])


def blankMidSurface(dFace=2.5e-3, displacement=0.25e-3, **kw):
    """Points (x, z) of the blank's mid-surface laid on the lower tool
    (the lower profile offset by half the blank thickness), centred on
    the crown, the blank width long, with about dFace between points and
    a point at every corner of the profile."""
    p = _params(**kw)
    mid = offsetProfile(lowerProfile(**kw),
                        0.5*sheetThickness(displacement, **kw))
    seg = np.linalg.norm(np.diff(mid, axis=0), axis=1)
    total = float(seg.sum())
    s0 = 0.5*(total - p["blankWidth"])
    s1 = s0 + p["blankWidth"]
    corners = np.concatenate([[0.0], np.cumsum(seg)])
    knots = [s0] + [c for c in corners if s0 < c < s1] + [s1]
    s = []
    for a, b in zip(knots[:-1], knots[1:]):
        n = max(int(round((b - a)/dFace)), 1)
        s += list(np.linspace(a, b, n + 1)[:-1])
    s.append(s1)
    return np.array([pointAtArc(mid, si) for si in s])


def syntheticSheet(width=5e-3, dFace=2.5e-3, Tcore=560.45,
                   Ttool=423.15, nLayers=11, displacement=0.25e-3, nY=1,
                   **kw):
    """A formed sheet as the forming stage would leave it at 8.0 s, for
    developing the flow case without the forming run: the blank laid on
    the lower tool (mid-surface h/2 above it), h = blankThickness (on
    the walls at most the normal gap at the press displacement), a
    strip of the given width in y (from -width/2 to +width/2), T through
    the thickness with cold skins (lower side 8 s and upper side 1 s of
    tool contact: erf profiles, surfaces at 30 % and 60 % of the way from
    the tool to the core temperature), X = 0, A random in the plane of
    the sheet.  nY faces along y (nY > 1: the 3D sheet of the fine
    variant, e.g. width 0.95, nY 190).  Returns (points, faces, data) for
    sheetio.write_sheet."""
    from math import erf
    p = _params(**kw)
    xz = blankMidSurface(dFace, displacement, **kw)
    n = len(xz)
    ys = np.linspace(-0.5*width, 0.5*width, nY + 1)
    pts = np.array([(x, y, z) for y in ys for x, z in xz])
    faces = [(j*n + i, j*n + i + 1, (j + 1)*n + i + 1, (j + 1)*n + i)
             for j in range(nY) for i in range(n - 1)]
    nf = len(faces)
    nfx = n - 1
    h = p["blankThickness"]
    alpha = 0.35/(1709.0*1200.0)        # card's kappaThickness/(rho Cp)
    zeta = np.linspace(-0.5*h, 0.5*h, nLayers)

    def skin(dist, t, surface):
        # erf profile from the surface value to the core
        return surface + (Tcore - surface)*np.array(
            [erf(d/(2.0*math.sqrt(alpha*t))) for d in dist])

    lowerS = Ttool + 0.3*(Tcore - Ttool)
    upperS = Ttool + 0.6*(Tcore - Ttool)
    Tl = np.minimum(skin(zeta + 0.5*h, 8.0, lowerS),
                    skin(0.5*h - zeta, 1.0, upperS))
    # A: isotropic in the plane of each face (t along, y across)
    A = []
    for i in range(nfx):
        t = np.array([xz[i + 1][0] - xz[i][0], 0.0, xz[i + 1][1] - xz[i][1]])
        t /= np.linalg.norm(t)
        e = np.array([0.0, 1.0, 0.0])
        a = 0.5*(np.outer(t, t) + np.outer(e, e))
        A.append((a[0, 0], a[0, 1], a[0, 2], a[1, 1], a[1, 2], a[2, 2]))
    # Thickness of the segment each face lies on
    hSeg = sheetThickness(displacement, **kw)
    lo = lowerProfile(**kw)
    hf = np.empty(nfx)
    for i in range(nfx):
        xm = 0.5*(xz[i][0] + xz[i + 1][0])
        hf[i] = hSeg[min(np.searchsorted(lo[:, 0], xm) - 1, len(hSeg) - 1)]
    data = {
        "h": np.tile(hf, nY),
        "T": np.full(nf, float(np.mean(Tl))),
        "theta": np.zeros(nf),
        "A": np.tile(np.array(A), (nY, 1)),
        "Tlayers": np.tile(Tl, (nf, 1)),
    }
    return pts, faces, data
