"""A formed part as a shell for structural analysis (scripts/partExport).

A shell is the part's mid-surface, points (n, 3) and faces (triangles or
quadrilaterals, point labels), with per-element arrays:

    h        (nf,)     thickness [m]
    T        (nf,)     temperature [K]
    X        (nf,)     relative crystallinity [-]
    A        (nf, 6)   fibre orientation xx xy xz yy yz zz [-]

orientation(A, normals) gives per element the eigenvalues of A (descending)
and the local material axes of the shell: axis 1 the principal fibre
direction projected onto the element plane, axis 2 = normal x axis 1.

write_inp writes Abaqus input (*NODE, *ELEMENT S3/S4, an *ELSET,
*ORIENTATION and *SHELL SECTION per element, so that every element has its
own thickness and material axes; *MATERIAL from the card's solid state
when given; nodal *INITIAL CONDITIONS of temperature), with the element
values (h, T, X, A, eigenvalues) as a comment table that read_inp reads
back together with the sections and orientations.
"""

import pathlib

import numpy as np

from formflow import sheetio

ELEMENT_TYPE = {3: "S3", 4: "S4"}


def face_normals(points, faces):
    """Unit normals (nf, 3) of polygons (Newell's method, the order of the
    points giving the side)."""
    out = np.zeros((len(faces), 3))
    for i, f in enumerate(faces):
        p = points[list(f)]
        out[i] = np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)
    n = np.linalg.norm(out, axis=1)
    if not (n > 0).all():
        raise ValueError("face %d is degenerate" % int(np.argmin(n)))
    return out/n[:, None]


def face_areas(points, faces):
    out = np.zeros(len(faces))
    for i, f in enumerate(faces):
        p = points[list(f)]
        out[i] = 0.5*np.linalg.norm(np.cross(p, np.roll(p, -1, axis=0))
                                    .sum(axis=0))
    return out


def orientation(A, normals):
    """Eigenvalues (nf, 3), descending, and the shell's material axes
    (nf, 3) axis1, (nf, 3) axis2 of fibre orientation tensors A (nf, 6).
    axis1 is the eigenvector of the largest eigenvalue projected onto the
    element plane (when it is within 1e-6 of the normal, the next one);
    a planar isotropic A (two equal in-plane eigenvalues) has no preferred
    direction and gives the eigenvector numpy returns, any in-plane axis
    being principal."""
    full = sheetio.full9(A).reshape(-1, 3, 3)
    lam, vec = np.linalg.eigh(full)         # ascending
    lam, vec = lam[:, ::-1], vec[:, :, ::-1]
    axis1 = np.zeros_like(normals)
    for i, n in enumerate(normals):
        for k in range(3):
            v = vec[i, :, k] - np.dot(vec[i, :, k], n)*n
            if np.linalg.norm(v) > 1e-6:
                axis1[i] = v/np.linalg.norm(v)
                break
    axis2 = np.cross(normals, axis1)
    return lam, axis1, axis2


def shell_from_sheet(path):
    """(points, faces, data) of a sheet exchange file: the formed
    mid-surface, its h, T, X, A."""
    points, faces, data = sheetio.read_sheet(path)
    sheetio.check_sheet(points, faces, data, str(path))
    out = {}
    for k in ("h", "T", "X"):
        if k in data:
            out[k] = np.asarray(data[k], float).reshape(len(faces))
    if "A" in data:
        out["A"] = sheetio.sym6(np.asarray(data["A"], float)
                               .reshape(len(faces), -1))
    return np.asarray(points, float), [list(f) for f in faces], out


def _mesh(case, time):
    """points, faces, owner, boundary of a case at a time (the moved
    points of the time when it has them)."""
    from formflow import foamcase
    case = pathlib.Path(case)
    pm = case / "constant" / "polyMesh"
    pts = case / str(time) / "polyMesh" / "points"
    points = foamcase.read_list(pts if pts.is_file() else pm / "points")
    return (np.asarray(points, float).reshape(-1, 3),
            foamcase.read_list(pm / "faces"),
            np.asarray(foamcase.read_list(pm / "owner"), int),
            foamcase.read_list(pm / "boundary"))


def shell_from_flow(case, time, lower="lowerWall", gap_direction=(0, 0, 1),
                    min_fill=0.5, upper="upperWall"):
    """The squeezed part of a flow case whose cells stand in columns along
    gap_direction on the faces of the lower tool patch (the cavity of
    scripts/newPart: extrudeMesh of the lower tool surface along the
    press direction): one shell element per lower-tool face whose column
    holds melt (column fill above min_fill), on the mid-surface between
    the tools.  Per element: h = melt volume of the column / face area
    (the melt's thickness normal to the tool), T, X and A the melt-volume
    weighted means over the column.  Needs the cell centres C and volumes
    V of the time (postProcess -func writeCellCentres, writeCellVolumes;
    scripts/partExport runs them)."""
    from scipy.spatial import cKDTree
    from formflow import foamcase
    case = pathlib.Path(case)
    tdir = case / str(time)
    e = np.asarray(gap_direction, float)
    e = e/np.linalg.norm(e)
    points, faces_all, owner, boundary = _mesh(case, time)
    if lower not in boundary:
        raise ValueError("%s: no patch %s (patches %s)"
                         % (case, lower, " ".join(boundary)))
    start, size = int(boundary[lower]["startFace"]), \
        int(boundary[lower]["nFaces"])
    lf = [list(reversed(faces_all[i])) for i in range(start, start + size)]
    normals = face_normals(points, lf)
    if (normals @ e).mean() < 0:
        lf = [list(reversed(f)) for f in lf]
        normals = -normals
    area = face_areas(points, lf)
    centres = np.array([points[f].mean(axis=0) for f in lf])
    C = foamcase.read_internal(tdir / "C")
    V = foamcase.read_internal(tdir / "V")
    alpha = foamcase.read_internal(tdir / "alpha.melt", len(V))

    def planar(x):
        return x - np.outer(x @ e, e)
    col = cKDTree(planar(centres)).query(planar(C))[1]
    Vcol = np.bincount(col, V, size)
    m = np.clip(alpha, 0, 1)*V
    Mcol = np.bincount(col, m, size)
    fill = Mcol/np.maximum(Vcol, 1e-300)
    keep = np.nonzero(fill > min_fill)[0]
    if len(keep) == 0:
        raise ValueError("%s time %s: no column holds melt above fill %g"
                         % (case, time, min_fill))
    data = {"h": Mcol/area}
    for k, name in (("T", "T"), ("X", "X")):
        f = tdir / name
        if f.is_file():
            data[k] = np.bincount(col, m*foamcase.read_internal(f, len(V)),
                                  size)/np.maximum(Mcol, 1e-300)
    if (tdir / "A").is_file():
        A = foamcase.read_internal(tdir / "A", len(V)).reshape(len(V), -1)
        A = sheetio.sym6(A)
        data["A"] = np.stack([np.bincount(col, m*A[:, k], size)
                              for k in range(6)], axis=1) \
            / np.maximum(Mcol, 1e-300)[:, None]
    # mid-surface: each point half-way to the upper tool's point above it
    # (the columns stand along e, so the two lie on one line along e)
    used = sorted({p for i in keep for p in lf[i]})
    if upper not in boundary:
        raise ValueError("%s: no patch %s (patches %s)"
                         % (case, upper, " ".join(boundary)))
    us, un = int(boundary[upper]["startFace"]), \
        int(boundary[upper]["nFaces"])
    upts = sorted({p for i in range(us, us + un) for p in faces_all[i]})
    j = cKDTree(planar(points[upts])).query(planar(points[used]))[1]
    height = (points[upts][j] - points[used]) @ e
    renum = {p: k for k, p in enumerate(used)}
    mid = points[used] + 0.5*np.outer(height, e)
    faces = [[renum[p] for p in lf[i]] for i in keep]
    out = {k: v[keep] for k, v in data.items()}
    out["fill"] = fill[keep]
    return mid, faces, out


def material_lines(card):
    """*MATERIAL lines from the solidState StVenantKirchhoffCoeffs of a
    card (dict of floats E1 E2 nu12 G12 [G13 G23] rho) or []."""
    if not card:
        return []
    E1, E2 = card["E1"], card.get("E2", card["E1"])
    nu12, G12 = card.get("nu12", 0.3), card["G12"]
    G13, G23 = card.get("G13", G12), card.get("G23", G12)
    out = ["*MATERIAL, NAME=PART",
           "** solidState StVenantKirchhoffCoeffs of the material card,"
           " material axes 1 = fibre direction",
           "*ELASTIC, TYPE=LAMINA",
           "%.8g, %.8g, %.8g, %.8g, %.8g, %.8g"
           % (E1, E2, nu12, G12, G13, G23)]
    if "rho" in card:
        out += ["*DENSITY", "%.8g" % card["rho"]]
    return out


def write_inp(path, points, faces, data, title="formFlowFoam part",
              card=None):
    """Write an Abaqus INP of a shell (see the module).  data needs h;
    T, X, A are optional (without A the material axes are Abaqus'
    default projection and no *ORIENTATION is written).  Returns the
    path."""
    points = np.asarray(points, float)
    nf = len(faces)
    h = np.asarray(data["h"], float).reshape(nf)
    if not (h > 0).all():
        raise ValueError("thickness h = %g of element %d is not positive"
                         % (h.min(), int(np.argmin(h)) + 1))
    for f in faces:
        if len(f) not in ELEMENT_TYPE:
            raise ValueError("a face of %d points: S3/S4 shells need 3 or 4"
                             % len(f))
    normals = face_normals(points, faces)
    lam = axis1 = axis2 = None
    if "A" in data:
        lam, axis1, axis2 = orientation(np.asarray(data["A"], float),
                                        normals)
    L = ["*HEADING", title,
         "** written by formFlowFoam scripts/partExport: one element set,"
         " section and orientation per element (thickness and material"
         " axes of the formed part), SI units (m, kg, s, K)",
         "*NODE, NSET=ALLNODES"]
    L += ["%d, %.12g, %.12g, %.12g" % (i + 1, *p) for i, p in
          enumerate(points)]
    for n, kind in sorted(ELEMENT_TYPE.items()):
        ids = [i for i, f in enumerate(faces) if len(f) == n]
        if not ids:
            continue
        L.append("*ELEMENT, TYPE=%s, ELSET=PART" % kind)
        L += ["%d, %s" % (i + 1, ", ".join(str(int(k) + 1)
                                          for k in faces[i])) for i in ids]
    mat = material_lines(card)
    if not mat:
        mat = ["*MATERIAL, NAME=PART",
               "** no material card given (partExport --card): define the"
               " elastic constants here"]
    for i in range(nf):
        L.append("*ELSET, ELSET=E%d" % (i + 1))
        L.append("%d" % (i + 1))
        if axis1 is not None:
            L.append("*ORIENTATION, NAME=OR%d, SYSTEM=RECTANGULAR" % (i + 1))
            L.append("%.9g, %.9g, %.9g, %.9g, %.9g, %.9g"
                     % (*axis1[i], *axis2[i]))
            L.append("3, 0.")
            L.append("*SHELL SECTION, ELSET=E%d, MATERIAL=PART,"
                     " ORIENTATION=OR%d" % (i + 1, i + 1))
        else:
            L.append("*SHELL SECTION, ELSET=E%d, MATERIAL=PART" % (i + 1))
        L.append("%.9g, 5" % h[i])
    L += mat
    if "T" in data:
        T = np.asarray(data["T"], float).reshape(nf)
        Tn = np.zeros(len(points))
        cnt = np.zeros(len(points))
        for i, f in enumerate(faces):
            Tn[list(f)] += T[i]
            cnt[list(f)] += 1
        Tn = Tn/np.maximum(cnt, 1)
        L.append("** nodal temperatures: means of the adjacent elements")
        L.append("*INITIAL CONDITIONS, TYPE=TEMPERATURE")
        L += ["%d, %.9g" % (i + 1, t) for i, t in enumerate(Tn) if cnt[i]]
    cols = ["h"] + [k for k in ("T", "X") if k in data]
    if "A" in data:
        cols += ["Axx", "Axy", "Axz", "Ayy", "Ayz", "Azz",
                 "lambda1", "lambda2", "lambda3"]
    L.append("** ELEMENT DATA: element, " + ", ".join(cols))
    for i in range(nf):
        row = [h[i]]
        row += [float(np.asarray(data[k]).reshape(nf)[i])
                for k in ("T", "X") if k in data]
        if "A" in data:
            row += list(np.asarray(data["A"], float)[i]) + list(lam[i])
        L.append("**D %d, %s" % (i + 1, ", ".join("%.9g" % v for v in row)))
    path = pathlib.Path(path)
    path.write_text("\n".join(L) + "\n")
    return path


def read_inp(path):
    """Read what write_inp wrote: dict with points (n, 3), faces (0-based
    lists), thickness (nf,) and axis1, axis2 (nf, 3) of each element (from
    the *SHELL SECTION and *ORIENTATION of its element set; nan where
    none), and the ELEMENT DATA table as columns."""
    lines = pathlib.Path(path).read_text().splitlines()
    points, faces, nodes_id = [], [], {}
    elsets, orient, section = {}, {}, {}
    table, cols = {}, []
    i, n = 0, len(lines)
    key, opts = None, {}

    def options(line):
        words = [w.strip() for w in line.split(",")]
        o = {}
        for w in words[1:]:
            if "=" in w:
                a, b = w.split("=", 1)
                o[a.strip().upper()] = b.strip()
        return words[0].upper(), o
    while i < n:
        line = lines[i].strip()
        i += 1
        if line.startswith("** ELEMENT DATA:"):
            cols = [c.strip() for c in line.split(":", 1)[1].split(",")][1:]
            continue
        if line.startswith("**D "):
            v = [float(w) for w in line[4:].split(",")]
            table[int(v[0])] = v[1:]
            continue
        if not line or line.startswith("**"):
            continue
        if line.startswith("*"):
            key, opts = options(line)
            if key == "*ORIENTATION":
                a = [float(w) for w in lines[i].split(",")]
                orient[opts["NAME"].upper()] = (np.array(a[0:3]),
                                                np.array(a[3:6]))
                i += 2
                key = None
            elif key == "*SHELL SECTION":
                section[opts["ELSET"].upper()] = (
                    float(lines[i].split(",")[0]),
                    opts.get("ORIENTATION", "").upper())
                i += 1
                key = None
            continue
        if key == "*NODE":
            w = line.split(",")
            nodes_id[int(w[0])] = len(points)
            points.append([float(x) for x in w[1:4]])
        elif key == "*ELEMENT":
            w = [int(x) for x in line.split(",")]
            faces.append((w[0], w[1:]))
        elif key == "*ELSET":
            elsets.setdefault(opts["ELSET"].upper(), []).extend(
                int(x) for x in line.split(",") if x.strip())
    faces.sort()
    elem_id = {e: i for i, (e, _) in enumerate(faces)}
    faces = [[nodes_id[k] for k in f] for _, f in faces]
    nf = len(faces)
    h = np.full(nf, np.nan)
    a1 = np.full((nf, 3), np.nan)
    a2 = np.full((nf, 3), np.nan)
    for name, (t, oname) in section.items():
        for e in elsets.get(name, []):
            h[elem_id[e]] = t
            if oname:
                a1[elem_id[e]], a2[elem_id[e]] = orient[oname]
    data = {c: np.full(nf, np.nan) for c in cols}
    for e, row in table.items():
        for c, v in zip(cols, row):
            data[c][elem_id[e]] = v
    return {"points": np.array(points), "faces": faces, "thickness": h,
            "axis1": a1, "axis2": a2, "data": data}


def write_vtu(path, points, faces, data):
    """The shell as VTU (meshio): cell data h, h_mm, T, X, A (9
    components), the eigenvalues lambda (3) and the material axes axis1,
    axis2 and normal, in the face order within each cell type."""
    import meshio
    nf = len(faces)
    normals = face_normals(points, faces)
    cell = {"h": np.asarray(data["h"], float).reshape(nf)}
    cell["h_mm"] = 1e3*cell["h"]
    for k in ("T", "X"):
        if k in data:
            cell[k] = np.asarray(data[k], float).reshape(nf)
    cell["normal"] = normals
    if "A" in data:
        lam, a1, a2 = orientation(np.asarray(data["A"], float), normals)
        cell["A"] = sheetio.full9(data["A"])
        cell["lambda"] = lam
        cell["axis1"] = a1
        cell["axis2"] = a2
    groups = {}
    for i, f in enumerate(faces):
        groups.setdefault({3: "triangle", 4: "quad"}[len(f)], []).append(i)
    cells = [(k, np.array([faces[i] for i in idx])) for k, idx in
             groups.items()]
    cd = {k: [v[idx] for idx in groups.values()] for k, v in cell.items()}
    meshio.write(str(path), meshio.Mesh(np.asarray(points, float), cells,
                                        cell_data=cd))
    return path
