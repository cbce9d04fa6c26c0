"""The sheet exchange file of formFlowFoam (src/sheet/README.md), in Python.

A sheet is the deformed mid-surface of a formed part: points (n, 3), faces
(lists of point labels, any polygon) and per-face arrays:

    h        (nf,)     thickness [m] (required, > 0)
    T        (nf,)     temperature [K]
    theta    (nf,)     Nakamura integral [-]
    X        (nf,)     relative crystallinity [-]
    A        (nf, 6)   fibre orientation xx xy xz yy yz zz [-]
    Emolten  (nf, 6)   molten-state Green-Lagrange strain [-]
    Tlayers  (nf, N)   temperatures at N equally spaced points from -h/2
                       to +h/2 along the face normal [K]

The file is legacy VTK ASCII POLYDATA with the arrays as CELL_DATA FIELD
arrays; write_sheet writes version 4.2, read_sheet reads 4.2 and 5.1.
"""

import pathlib

import numpy as np

SCALARS = ("h", "T", "theta", "X")
# Where a forming case keeps the sheet of a time (formingSheet::casePath)
CASE_DIR = pathlib.Path("postProcessing", "sheet")
TENSORS = ("A", "Emolten")
KNOWN = SCALARS + TENSORS + ("Tlayers",)


def sheet_path(case, time, existing=True):
    """The sheet file of a forming case's time: postProcessing/sheet/<time>/
    sheet.vtk, or (existing, and only that one is there) the <time>/sheet.vtk
    of earlier versions."""
    case = pathlib.Path(case)
    new = case / CASE_DIR / str(time) / "sheet.vtk"
    old = case / str(time) / "sheet.vtk"
    if existing and not new.is_file() and old.is_file():
        return old
    return new


def sheet_times(case):
    """The times (names, ascending by value) of a forming case that have a
    sheet file, in either place."""
    case = pathlib.Path(case)
    names = set()
    for top in (case / CASE_DIR, case):
        for d in top.glob("*"):
            if (d / "sheet.vtk").is_file():
                try:
                    float(d.name)
                except ValueError:
                    continue
                names.add(d.name)
    return sorted(names, key=float)


def sym6(t):
    """(..., 9) or (..., 3, 3) tensors to (..., 6) xx xy xz yy yz zz,
    symmetrised."""
    t = np.asarray(t, float)
    if t.shape[-1] == 6:
        return t
    if t.shape[-1] == 9:
        t = t.reshape(t.shape[:-1] + (3, 3))
    t = 0.5*(t + np.swapaxes(t, -1, -2))
    return np.stack([t[..., 0, 0], t[..., 0, 1], t[..., 0, 2],
                     t[..., 1, 1], t[..., 1, 2], t[..., 2, 2]], axis=-1)


def full9(v):
    """(..., 6) xx xy xz yy yz zz to (..., 9) row-major full tensors."""
    xx, xy, xz, yy, yz, zz = np.moveaxis(np.asarray(v, float), -1, 0)
    return np.stack([xx, xy, xz, xy, yy, yz, xz, yz, zz], axis=-1)


def check_sheet(points, faces, data, name="sheet"):
    """Raise ValueError unless the sheet is usable by mapFormingToFlow."""
    if len(faces) == 0:
        raise ValueError("%s: no faces" % name)
    if "h" not in data:
        raise ValueError("%s: no thickness h" % name)
    h = np.asarray(data["h"], float)
    if h.shape != (len(faces),):
        raise ValueError("%s: h has shape %s for %d faces"
                         % (name, h.shape, len(faces)))
    if not np.all(h > 0):
        bad = int(np.argmin(h > 0))
        raise ValueError("%s: thickness h = %g of face %d is not positive"
                         % (name, h[bad], bad))
    for f in faces:
        if len(f) < 3:
            raise ValueError("%s: a face with %d points" % (name, len(f)))
        if min(f) < 0 or max(f) >= len(points):
            raise ValueError("%s: a face refers to a missing point" % name)


def write_sheet(path, points, faces, data, title="formFlowFoam sheet"):
    """Write a sheet file (legacy VTK 4.2 ASCII POLYDATA, FIELD arrays)."""
    check_sheet(points, faces, data, str(path))
    path = pathlib.Path(path)
    nf = len(faces)
    lines = ["# vtk DataFile Version 4.2", title, "ASCII",
             "DATASET POLYDATA", "POINTS %d double" % len(points)]
    lines += ["%.12g %.12g %.12g" % tuple(p) for p in np.asarray(points)]
    lines.append("POLYGONS %d %d" % (nf, sum(len(f) + 1 for f in faces)))
    lines += ["%d %s" % (len(f), " ".join(str(int(i)) for i in f))
              for f in faces]
    arrays = [(k, np.asarray(data[k], float).reshape(nf, -1))
              for k in KNOWN if k in data]
    lines.append("CELL_DATA %d" % nf)
    lines.append("FIELD FieldData %d" % len(arrays))
    for name, values in arrays:
        lines.append("%s %d %d double" % (name, values.shape[1], nf))
        lines += [" ".join("%.12g" % v for v in row) for row in values]
    path.write_text("\n".join(lines) + "\n")
    return path


def _tokens(path):
    """Whitespace tokens of a file, METADATA blocks removed."""
    out = []
    skipping = False
    with open(path) as f:
        for i, line in enumerate(f):
            if i < 2:
                out.append(line.strip())
                continue
            words = line.split()
            if skipping:
                if not words:
                    skipping = False
                continue
            if words and words[0] == "METADATA":
                skipping = True
                continue
            out.extend(words)
    return out


def read_sheet(path):
    """Read a sheet file: (points, faces, data).  CELL_DATA arrays of
    any name are returned (SCALARS, FIELD, VECTORS, NORMALS, TENSORS);
    POINT_DATA is skipped."""
    tok = _tokens(path)
    if "vtk DataFile" not in tok[0]:
        raise ValueError("%s: not a legacy VTK file" % path)
    v5 = "Version 5" in tok[0]
    pos = 2
    if tok[pos] != "ASCII" or tok[pos + 1:pos + 3] != ["DATASET",
                                                      "POLYDATA"]:
        raise ValueError("%s: not ASCII POLYDATA" % path)
    pos += 3
    points, faces, data = np.zeros((0, 3)), [], {}
    section, ndata = None, 0

    def nums(n, conv=float):
        nonlocal pos
        vals = np.array(tok[pos:pos + n], dtype=float)
        pos += n
        return vals.astype(conv) if conv is int else vals

    while pos < len(tok):
        key = tok[pos]
        pos += 1
        if key == "POINTS":
            n = int(tok[pos])
            pos += 2
            points = nums(3*n).reshape(n, 3)
        elif key in ("POLYGONS", "VERTICES", "LINES", "TRIANGLE_STRIPS"):
            a, b = int(tok[pos]), int(tok[pos + 1])
            pos += 2
            if v5:
                pos += 2                                 # OFFSETS type
                offsets = nums(a, int)
                pos += 2                                 # CONNECTIVITY type
                conn = nums(b, int)
                cells = [list(conn[offsets[i]:offsets[i + 1]])
                         for i in range(a - 1)]
            else:
                flat = nums(b, int)
                cells, i = [], 0
                while i < len(flat):
                    cells.append(list(flat[i + 1:i + 1 + flat[i]]))
                    i += flat[i] + 1
            if key == "POLYGONS":
                faces = cells
            elif cells:
                raise ValueError("%s: %d %s (a sheet has POLYGONS only)"
                                 % (path, len(cells), key))
        elif key in ("POINT_DATA", "CELL_DATA"):
            section, ndata = key, int(tok[pos])
            pos += 1
        elif key == "SCALARS":
            name = tok[pos]
            pos += 2
            ncomp = 1
            if tok[pos] != "LOOKUP_TABLE":
                ncomp = int(tok[pos])
                pos += 1
            pos += 2
            vals = nums(ndata*ncomp).reshape(ndata, ncomp).squeeze(axis=1) \
                if ncomp == 1 else nums(ndata*ncomp).reshape(ndata, ncomp)
            if section == "CELL_DATA":
                data[name] = vals
        elif key in ("VECTORS", "NORMALS", "TENSORS", "TENSORS6"):
            name = tok[pos]
            pos += 2
            ncomp = {"TENSORS": 9, "TENSORS6": 6}.get(key, 3)
            vals = nums(ndata*ncomp).reshape(ndata, ncomp)
            if key == "TENSORS6":        # VTK order xx yy zz xy yz xz
                vals = vals[:, [0, 3, 5, 1, 4, 2]]
            if section == "CELL_DATA":
                data[name] = vals
        elif key == "FIELD":
            narrays = int(tok[pos + 1])
            pos += 2
            for _ in range(narrays):
                name, ncomp, ntup = tok[pos], int(tok[pos + 1]), \
                    int(tok[pos + 2])
                pos += 4
                vals = nums(ncomp*ntup).reshape(ntup, ncomp)
                if ncomp == 1:
                    vals = vals[:, 0]
                if section == "CELL_DATA":
                    data[name] = vals
        else:
            raise ValueError("%s: unsupported keyword %s" % (path, key))
    for name in TENSORS:
        if name in data:
            data[name] = sym6(data[name])
    return points, faces, data
