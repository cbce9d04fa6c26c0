"""Triangulated moulds and tools of the forming tutorials: the one mould
generator of the project (scripts/makeMouldSTL is its command line).

Units metres.  Every tool is a Mould (points, triangles, the analytic
volume or area it must have) written by the one STL writer, writeSTL.

Closed moulds of the acrylic cases (issue 6; convention of the sheet's,
see tutorials/membraneFormingFoam/acrylic*/system/blockMeshDict): the
sheet's mid-surface lies in the plane z = 0 and a positive differential
pressure blows it towards +z, into a female cavity whose opening is in
the plane z = 0.  The mould is a closed solid: a block
[-X, X] x [-Y, Y] x [0, zTop] minus a stepped cavity of m prismatic
sections (polygon P_j from depth z_(j-1) to z_j, nested, each narrower
than the one below it); the horizontal ring between two sections is a
ledge (the container's waist), the last polygon closes the cavity with
its ceiling.  Triangles are oriented with their normals out of the solid,
so on the cavity walls they point into the cavity, towards the sheet, as
rigidTool wants.  The surface is watertight and edge-manifold (every
edge in exactly two triangles, once in each direction).

Shapes
------
cupMould(a, Hd, ...)              cylindrical female cup of radius a,
                                  depth Hd, sharp base corner (Williams)
containerMould(...)               two-step rectangular container
openCupMould(R, z0, depth, ...)   the open cylinder and lid of
                                  membraneFormingFoam/contactVerification
                                  (a surface, not a solid: its rim is open)
hatGeometry.toolMould(which, ...) the hat-section tools (lower, upper) of
                                  processChains/hatSection

Each shape keeps the number format its tutorial's STL had (`digits`), so
that the tools, read back, are those of before to the last bit.
"""

import math

import numpy as np


class Mould:
    """A triangulated tool: points (N x 3) and triangles (M x 3, indices,
    outward normals).  A closed solid has the analytic volume of the shape
    it represents (the polygonal solid, exactly); an open surface
    (volume None) its analytic area and openEdges directed edges on its
    rim; openEdges None: closed but not edge-manifold (T-junctions, the
    hat tools' end caps), checked by its volume alone.  fmt is the number
    format of its STL file."""

    def __init__(self, name, points, triangles, volume, description="",
                 area=None, openEdges=0, fmt="%.10e"):
        self.name = name
        self.points = np.asarray(points, dtype=float)
        self.triangles = np.asarray(triangles, dtype=int)
        self.analyticVolume = None if volume is None else float(volume)
        self.analyticArea = None if area is None else float(area)
        self.openEdges = openEdges
        self.description = description
        self.fmt = fmt

    @classmethod
    def fromTriangles(cls, name, vertices, volume, **kw):
        """A Mould of a triangle soup (M x 3 x 3 vertices): equal vertices
        become one point, so that the checks see the shared edges."""
        v = np.asarray(vertices, dtype=float).reshape(-1, 3)
        points, index = np.unique(v, axis=0, return_inverse=True)
        return cls(name, points, index.reshape(-1, 3), volume, **kw)

    # Geometry checks -----------------------------------------------------

    def triangleNormals(self):
        """Area vectors (1/2 (b - a) x (c - a)) of the triangles [m^2]."""
        return areaVectors(self.points[self.triangles])

    def volume(self):
        """Enclosed volume by the divergence theorem [m^3]:
        V = sum a.(b x c)/6; positive for outward normals."""
        p = self.points[self.triangles]
        return np.einsum("ij,ij->i", p[:, 0],
                         np.cross(p[:, 1], p[:, 2])).sum()/6.0

    def area(self):
        """Surface area [m^2]."""
        return np.linalg.norm(self.triangleNormals(), axis=1).sum()

    def edgeDefects(self):
        """Number of directed edges used more than once or without their
        opposite, less the open rim's (0 for a closed, consistently
        oriented surface and for an open one with its rim alone open)."""
        t = self.triangles
        edges = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
        fwd = {}
        for e in map(tuple, edges):
            fwd[e] = fwd.get(e, 0) + 1
        bad = sum(n for e, n in fwd.items() if n != 1)
        bad += abs(sum(1 for (i, j) in fwd if (j, i) not in fwd)
                   - (self.openEdges or 0))
        return bad

    def check(self):
        """None, or why the surface is not the shape it should be: not
        closed and outward, or not of its analytic volume (area)."""
        if self.openEdges is not None and self.edgeDefects():
            return "%d edge defects" % self.edgeDefects()
        if self.analyticVolume is not None:
            V, V0 = self.volume(), self.analyticVolume
            if abs(V - V0) > 1e-9*abs(V0) or V <= 0:
                return "volume %g vs %g m3" % (V, V0)
        if self.analyticArea is not None:
            A, A0 = self.area(), self.analyticArea
            if abs(A - A0) > 1e-9*A0:
                return "area %g vs %g m2" % (A, A0)
        return None

    def bounds(self):
        return self.points.min(axis=0), self.points.max(axis=0)

    # Output --------------------------------------------------------------

    def writeSTL(self, path, solid=None):
        """Write the ASCII STL (writeSTL, in this mould's number format)."""
        writeSTL(path, self.points[self.triangles], solid or self.name,
                 self.fmt)


def areaVectors(vertices):
    """Area vectors 1/2 (b - a) x (c - a) of triangles (M x 3 x 3) [m^2]."""
    p = np.asarray(vertices, dtype=float)
    return 0.5*np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])


def writeSTL(path, vertices, solid, fmt="%.10e"):
    """The one STL writer: ASCII, one solid, the unit normals from the
    vertices (M x 3 x 3), every number in the format fmt."""
    p = np.asarray(vertices, dtype=float)
    n = areaVectors(p)
    n = n/np.linalg.norm(n, axis=1)[:, None]
    normal = "  facet normal %s %s %s\n" % (fmt, fmt, fmt)
    vertex = "      vertex %s %s %s\n" % (fmt, fmt, fmt)
    with open(path, "w") as f:
        f.write("solid %s\n" % solid)
        for k in range(len(n)):
            f.write(normal % tuple(n[k]))
            f.write("    outer loop\n")
            for v in p[k]:
                f.write(vertex % tuple(v))
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % solid)


def readSTL(path):
    """(triangles x 3 x 3) vertices of an ASCII STL, for the tests."""
    verts = []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "vertex":
                verts.append([float(x) for x in w[1:4]])
    return np.asarray(verts).reshape(-1, 3, 3)


def polygonArea(xy):
    """Shoelace area of a closed polygon (n x 2, CCW positive)."""
    x, y = np.asarray(xy).T
    return 0.5*np.sum(x*np.roll(y, -1) - np.roll(x, -1)*y)


def steppedCavity(name, outer, sections, depths, zTop, description=""):
    """Block with outline `outer` (n x 2, CCW) from z = 0 to zTop minus a
    stepped cavity: sections[j] (n x 2, CCW, vertex k of every polygon on
    the same ray from the axis) from depths[j-1] (0 for j = 0) to
    depths[j].  All polygons convex with n vertices."""
    outer = np.asarray(outer, dtype=float)
    sections = [np.asarray(s, dtype=float) for s in sections]
    n = len(outer)
    if any(len(s) != n for s in sections):
        raise ValueError("all polygons need the same number of vertices")
    zs = [0.0] + list(depths)
    if not all(b > a for a, b in zip(zs, zs[1:])) or not zTop > zs[-1]:
        raise ValueError("depths must increase and stay below zTop")

    pts = []

    def ring(xy, z):
        i0 = len(pts)
        pts.extend([(x, y, z) for x, y in xy])
        return list(range(i0, i0 + n))

    def centre(xy, z):
        pts.append((xy[:, 0].mean(), xy[:, 1].mean(), z))
        return len(pts) - 1

    tris = []

    def quad(a, b, c, d):
        tris.append((a, b, c))
        tris.append((a, c, d))

    k1 = [(k + 1) % n for k in range(n)]

    # Bottom face z = 0 between the block and the opening (normal -z)
    O0 = ring(outer, 0.0)
    P = ring(sections[0], 0.0)
    for k in range(n):
        quad(P[k], P[k1[k]], O0[k1[k]], O0[k])

    # Cavity walls (normals into the cavity) and ledges (normal -z)
    for j, sec in enumerate(sections):
        top = ring(sec, zs[j + 1])
        for k in range(n):
            quad(P[k], top[k], top[k1[k]], P[k1[k]])
        if j + 1 < len(sections):
            inner = ring(sections[j + 1], zs[j + 1])
            for k in range(n):
                quad(inner[k], inner[k1[k]], top[k1[k]], top[k])
            P = inner
        else:
            c = centre(sec, zs[j + 1])
            for k in range(n):
                tris.append((c, top[k1[k]], top[k]))

    # Outer sides (normals outwards) and top (normal +z)
    Ot = ring(outer, zTop)
    for k in range(n):
        quad(O0[k], O0[k1[k]], Ot[k1[k]], Ot[k])
    c = centre(outer, zTop)
    for k in range(n):
        tris.append((c, Ot[k], Ot[k1[k]]))

    volume = polygonArea(outer)*zTop - sum(
        polygonArea(s)*(zs[j + 1] - zs[j]) for j, s in enumerate(sections))
    return Mould(name, pts, tris, volume, description)


def rectangle(Lx, Ly):
    """CCW rectangle of sides Lx, Ly centred on the axis (4 corners)."""
    hx, hy = 0.5*Lx, 0.5*Ly
    return np.array([(hx, -hy), (hx, hy), (-hx, hy), (-hx, -hy)])


# ---------------------------------------------------------------------------
# Cup

CUP_DEFAULTS = dict(a=0.030, Hd=0.040, halfWidth=0.060, wall=0.010,
                    nSegments=128)

CUP_DESCRIPTION = """\
Cylindrical female cup mould of Dong et al., section 4.2 (acrylicCup):
  cavity radius a = {a:g} m, depth Hd = {Hd:g} m (sharp base corner),
  block {bw:g} x {bw:g} m, {wall:g} m above the base, {nSegments} segments.
Why: the blank is 100 x 100 mm clamped on its edges, so the cavity must
fit inside it with a flange (2 x 30 mm leaves 20 mm at the mid-sides);
Williams' solution needs Hd >= a (free hemisphere first); and the arc
length rim -> corner -> centre, Hd + a = 70 mm, fills the 0-80 mm axis of
the paper's Figs. 12-13, whose vertical wall reaches beyond S = 22.2 mm.
Fig. 9's drawing gives no dimensions.
"""


def cupMould(a=CUP_DEFAULTS["a"], Hd=CUP_DEFAULTS["Hd"],
             halfWidth=CUP_DEFAULTS["halfWidth"], wall=CUP_DEFAULTS["wall"],
             nSegments=CUP_DEFAULTS["nSegments"]):
    """The cup mould (CUP_DESCRIPTION).  The cavity is the regular
    nSegments-gon inscribed in the circle of radius a (nSegments a
    multiple of 8 so that the block's corners lie on the rays)."""
    if nSegments % 8:
        raise ValueError("nSegments must be a multiple of 8")
    if not 0 < a < halfWidth:
        raise ValueError("need 0 < a < halfWidth")
    th = 2*math.pi*np.arange(nSegments)/nSegments
    c, s = np.cos(th), np.sin(th)
    circle = a*np.column_stack([c, s])
    # The block's square outline sampled on the same rays
    r = halfWidth/np.maximum(np.abs(c), np.abs(s))
    square = np.column_stack([r*c, r*s])
    desc = CUP_DESCRIPTION.format(a=a, Hd=Hd, bw=2*halfWidth, wall=wall,
                                  nSegments=nSegments)
    return steppedCavity("cupMould", square, [circle], [Hd], Hd + wall,
                         desc)


# ---------------------------------------------------------------------------
# Two-step rectangular container

CONTAINER_DEFAULTS = dict(Lx1=0.250, Ly1=0.110, z1=0.020, Lx2=0.229,
                          Ly2=0.089, Hc=0.045, margin=0.020, wall=0.010)

CONTAINER_DESCRIPTION = """\
Two-step rectangular container mould of Dong et al., section 4.3
(acrylicContainer):
  opening (step 1) {Lx1:g} x {Ly1:g} m from z = 0 to z1 = {z1:g} m,
  waist ledge at z1 (zone A), step 2 {Lx2:g} x {Ly2:g} m from z1 to the
  ceiling at Hc = {Hc:g} m (zone B); block margin {margin:g} m, {wall:g} m
  above the ceiling.
Why: the sheet (250 x 110 mm, clamped) is the open area of the container,
as in the paper.  A free bubble on the 110 mm width, seen as a cylinder
(plane-strain Mooney-Rivlin strip, thermoformingTheory.stripPressure),
passes the waist corner (Ly2/2, z1) at the crown height H_w and reaches
the ceiling at H_c = Hc; with the pressure ramped quasi-statically, the
contact times scale with the pressures, and these dimensions give
P(H_w)/P(H_c) = {ratio:.3f}, near the paper's 88 ms/100 ms = 0.88 (the
waist first).  The set-back of the waist is the same, {setback:g} m, on
all four sides, so that the contacts in the XZ and YZ planes come
together, as the paper reports.  Fig. 14 gives no dimensions.
"""


def containerMould(Lx1=CONTAINER_DEFAULTS["Lx1"],
                   Ly1=CONTAINER_DEFAULTS["Ly1"],
                   z1=CONTAINER_DEFAULTS["z1"],
                   Lx2=CONTAINER_DEFAULTS["Lx2"],
                   Ly2=CONTAINER_DEFAULTS["Ly2"],
                   Hc=CONTAINER_DEFAULTS["Hc"],
                   margin=CONTAINER_DEFAULTS["margin"],
                   wall=CONTAINER_DEFAULTS["wall"]):
    """The two-step container mould (CONTAINER_DESCRIPTION)."""
    if not (Lx2 < Lx1 and Ly2 < Ly1 and 0 < z1 < Hc):
        raise ValueError("step 2 must be narrower and deeper than step 1")
    from .thermoformingTheory import containerContactRatio
    ratio = containerContactRatio(Ly1, Ly2, z1, Hc)
    desc = CONTAINER_DESCRIPTION.format(
        Lx1=Lx1, Ly1=Ly1, z1=z1, Lx2=Lx2, Ly2=Ly2, Hc=Hc, margin=margin,
        wall=wall, ratio=ratio, setback=0.5*(Ly1 - Ly2))
    outer = rectangle(Lx1 + 2*margin, Ly1 + 2*margin)
    return steppedCavity("containerMould", outer,
                         [rectangle(Lx1, Ly1), rectangle(Lx2, Ly2)],
                         [z1, Hc], Hc + wall, desc)


# ---------------------------------------------------------------------------
# Open cup (membraneFormingFoam/contactVerification)

OPEN_CUP_DEFAULTS = dict(R=0.105, z0=0.002, depth=0.1, nSegments=72,
                         nRows=2)

OPEN_CUP_DESCRIPTION = """\
Open cylindrical cup of membraneFormingFoam/contactVerification:
  wall of radius R = {R:g} m from z0 = {z0:g} m (just above the sheet's
  plane z = 0) up {depth:g} m, closed there by a lid; {nSegments}
  segments round, {nRows} rows up the wall; the surface is open at z0
  (no flange).
Why: the disc of inflationVerification (radius 0.1 m, clamped) pressed
into a cup a little wider than itself, perfect stick: the sheet touches
the lid first and the wall last, and thins most in the corner.  Normals
point into the cavity, towards the sheet.
"""


def openCupMould(R=OPEN_CUP_DEFAULTS["R"], z0=OPEN_CUP_DEFAULTS["z0"],
                 depth=OPEN_CUP_DEFAULTS["depth"],
                 nSegments=OPEN_CUP_DEFAULTS["nSegments"],
                 nRows=OPEN_CUP_DEFAULTS["nRows"]):
    """The open cup (OPEN_CUP_DESCRIPTION): a regular nSegments-gon of
    radius R extruded from z0 to z0 + depth in nRows rows, and its lid.
    The vertices are computed as the case's former makeMould.py did, so
    that its STL (9 digits) is the same."""
    if not (R > 0 and depth > 0 and nSegments >= 3 and nRows >= 1):
        raise ValueError("need R > 0, depth > 0, nSegments >= 3, "
                         "nRows >= 1")
    ring = [(R*math.cos(2*math.pi*k/nSegments),
             R*math.sin(2*math.pi*k/nSegments)) for k in range(nSegments)]
    zs = [z0 + depth*j/nRows for j in range(nRows)] + [z0 + depth]
    pts = [(x, y, z) for z in zs for (x, y) in ring]
    top = len(pts)
    pts.append((0.0, 0.0, z0 + depth))

    def at(j, k):
        return j*nSegments + k % nSegments

    tris = []
    for j in range(nRows):
        for k in range(nSegments):
            # normals into the cavity: clockwise seen from outside
            tris.append((at(j, k), at(j + 1, k), at(j + 1, k + 1)))
            tris.append((at(j, k), at(j + 1, k + 1), at(j, k + 1)))
    for k in range(nSegments):
        # the lid, normal down (towards the sheet)
        tris.append((top, at(nRows, k + 1), at(nRows, k)))
    chord = 2*R*math.sin(math.pi/nSegments)
    area = (nSegments*chord*depth
            + 0.5*nSegments*R**2*math.sin(2*math.pi/nSegments))
    desc = OPEN_CUP_DESCRIPTION.format(R=R, z0=z0, depth=depth,
                                       nSegments=nSegments, nRows=nRows)
    return Mould("mould", pts, tris, None, desc, area=area,
                 openEdges=nSegments, fmt="%.9g")
