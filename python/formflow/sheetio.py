"""The sheet exchange file of formFlowFoam (src/formingSheet/README.md), in Python.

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


# Checks of a sheet (the C++ reader's, formingSheet::check/checkRanges)
TENSOR_TOL = 1e-3           # |tr A - 1|, -min eigenvalue of A
T_RANGE = (200.0, 1000.0)   # plausible sheet temperatures [K]


def _first(bad):
    """Index of the first True (face) of a boolean (nf,) or (nf, k)
    array, or None."""
    bad = np.asarray(bad).reshape(len(bad), -1).any(axis=1)
    return int(np.argmax(bad)) if bad.any() else None


def check_sheet(points, faces, data, name="sheet"):
    """Raise ValueError unless the sheet is usable by mapFormingToFlow:
    faces of >= 3 existing points, finite points and arrays, h > 0,
    theta >= 0, 0 <= X <= 1, T and Tlayers in T_RANGE (kelvin), A of unit
    trace and positive semi-definite within TENSOR_TOL.  The message
    names the sheet (name), the field and the first bad face."""
    nf = len(faces)
    if nf == 0:
        raise ValueError("%s: no faces" % name)
    points = np.asarray(points, float)
    for i, f in enumerate(faces):
        if len(f) < 3:
            raise ValueError("%s: face %d has %d points (at least 3)"
                             % (name, i, len(f)))
        if min(f) < 0 or max(f) >= len(points):
            raise ValueError("%s: face %d refers to a missing point (of %d)"
                             % (name, i, len(points)))
    bad = _first(~np.isfinite(points)) if len(points) else None
    if bad is not None:
        raise ValueError("%s: point %d = %s is not finite"
                         % (name, bad, points[bad]))
    for i, f in enumerate(faces):
        p = points[list(f)]
        edges = np.roll(p, -1, axis=0) - p
        c = p.mean(axis=0)
        area = 0.5*np.linalg.norm(np.cross(p - c, np.roll(p, -1, axis=0) - c)
                                  .sum(axis=0))
        if not area > 1e-12*max((edges**2).sum(axis=1).max(), 0) \
                or not edges.any():
            raise ValueError("%s: face %d %s is degenerate: area %g (its"
                             " points coincide or are collinear)"
                             % (name, i, [int(j) for j in f], area))
    if "h" not in data:
        raise ValueError("%s: no thickness h" % name)
    arrays = {}
    for key in KNOWN:
        if key not in data:
            continue
        v = np.asarray(data[key], float)
        if v.shape[0:1] != (nf,):
            raise ValueError("%s: %s has shape %s for %d faces"
                             % (name, key, v.shape, nf))
        bad = _first(~np.isfinite(v))
        if bad is not None:
            raise ValueError("%s: %s of face %d is not finite (%s)"
                             % (name, key, bad, v[bad]))
        arrays[key] = v
    h = arrays["h"]
    if h.shape != (nf,):
        raise ValueError("%s: h has shape %s for %d faces"
                         % (name, h.shape, nf))
    bad = _first(~(h > 0))
    if bad is not None:
        raise ValueError("%s: thickness h = %g of face %d is not positive"
                         % (name, h[bad], bad))
    if "theta" in arrays:
        bad = _first(arrays["theta"] < 0)
        if bad is not None:
            raise ValueError("%s: theta = %g of face %d is negative"
                             % (name, arrays["theta"][bad], bad))
    if "X" in arrays:
        X = arrays["X"]
        bad = _first((X < 0) | (X > 1))
        if bad is not None:
            raise ValueError("%s: X = %g of face %d is outside [0, 1]"
                             % (name, X[bad], bad))
    for key in ("T", "Tlayers"):
        if key not in arrays:
            continue
        T = arrays[key].reshape(nf, -1)
        bad = _first(T < T_RANGE[0])
        if bad is not None:
            raise ValueError("%s: %s = %g K of face %d is below %g K: kelvin"
                             " expected (a file in degrees Celsius?)"
                             % (name, key, T[bad].min(), bad, T_RANGE[0]))
        bad = _first(T > T_RANGE[1])
        if bad is not None:
            raise ValueError("%s: %s = %g K of face %d is above %g K: not a"
                             " polymer sheet temperature in kelvin"
                             % (name, key, T[bad].max(), bad, T_RANGE[1]))
    if "A" in arrays:
        A = arrays["A"].reshape(nf, -1)
        if A.shape[1] not in (6, 9):
            raise ValueError("%s: A has %d components (6 or 9)"
                             % (name, A.shape[1]))
        if A.shape[1] == 9:
            full = A.reshape(nf, 3, 3)
            skew = np.abs(full - np.swapaxes(full, 1, 2)).max(axis=(1, 2))
            bad = _first(skew > TENSOR_TOL*np.maximum(
                1, np.linalg.norm(full, axis=(1, 2))))
            if bad is not None:
                raise ValueError("%s: A of face %d is not symmetric: %s"
                                 % (name, bad, A[bad]))
            A = sym6(A)
        trace = A[:, 0] + A[:, 3] + A[:, 5]
        bad = _first(np.abs(trace - 1) > TENSOR_TOL)
        if bad is not None:
            raise ValueError("%s: fibre orientation A of face %d has trace %g"
                             " (1 expected within %g): %s"
                             % (name, bad, trace[bad], TENSOR_TOL, A[bad]))
        lam = np.linalg.eigvalsh(full9(A).reshape(nf, 3, 3))
        bad = _first(lam.min(axis=1) < -TENSOR_TOL)
        if bad is not None:
            raise ValueError("%s: fibre orientation A of face %d is not"
                             " positive semi-definite: eigenvalues %s (>= -%g"
                             " expected)" % (name, bad, lam[bad], TENSOR_TOL))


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
    """Whitespace tokens of a file, METADATA blocks removed, and the line
    number of each."""
    out, lines = [], []
    skipping = False
    try:
        with open(path) as f:
            for i, line in enumerate(f):
                if i < 2:
                    out.append(line.strip())
                    lines.append(i + 1)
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
                lines.extend([i + 1]*len(words))
    except UnicodeDecodeError:
        raise ValueError("%s: not a text file (an ASCII legacy VTK file is"
                         " expected)" % path) from None
    except OSError as err:
        raise ValueError("%s: cannot read: %s" % (path, err.strerror)) \
            from None
    return out, lines


def read_sheet(path):
    """Read a sheet file: (points, faces, data).  CELL_DATA arrays of
    any name are returned (SCALARS, FIELD, VECTORS, NORMALS, TENSORS);
    POINT_DATA is skipped.  A malformed file (truncated, wrong counts, a
    token that is not a number, nan, inf or a number beyond the range of a
    double such as 1e999) raises ValueError naming the file and the line
    (and the array and face of a bad value)."""
    tok, lines = _tokens(path)
    pos = 0

    def fail(msg, at=None):
        i = pos if at is None else at
        line = lines[min(max(i, 0), len(lines) - 1)] if lines else 1
        raise ValueError("%s, line %d: %s" % (path, line, msg))

    def word(what):
        nonlocal pos
        if pos >= len(tok):
            fail("unexpected end of file reading %s" % what, len(tok) - 1)
        pos += 1
        return tok[pos - 1]

    def count(what):
        w = word(what)
        try:
            n = int(w)
        except ValueError:
            fail("expected an integer for %s, found '%s'" % (what, w),
                 pos - 1)
        if n < 0 or n > len(tok):
            fail("impossible %s %d: %s (wrong count or truncated file)"
                 % (what, n, "negative" if n < 0
                    else "more values than the file holds"), pos - 1)
        return n

    def nums(n, what, ncomp=1, item="face", conv=float):
        nonlocal pos
        if pos + n > len(tok):
            fail("unexpected end of file in %s: %d values expected, %d left"
                 " (truncated file or wrong count)"
                 % (what, n, len(tok) - pos), len(tok) - 1)
        words = tok[pos:pos + n]

        def where(k):
            w = "%s, %s %d" % (what, item, k//ncomp)
            return w + (" component %d" % (k % ncomp) if ncomp > 1 else "")
        try:
            vals = np.array(words, dtype=float)
        except ValueError:
            for k, w in enumerate(words):
                try:
                    float(w)
                except ValueError:
                    fail("%s: '%s' is not a number" % (where(k), w), pos + k)
        bad = ~np.isfinite(vals)
        if bad.any():
            k = int(np.argmax(bad))
            fail("%s: '%s' is not finite (nan, inf, or beyond the range of a"
                 " double, about 1.8e308)" % (where(k), words[k]), pos + k)
        if conv is int:
            if np.any(vals != np.round(vals)):
                k = int(np.argmax(vals != np.round(vals)))
                fail("%s: '%s' is not an integer" % (where(k), words[k]),
                     pos + k)
            vals = vals.astype(int)
        pos += n
        return vals

    if len(tok) < 2 or "vtk DataFile" not in tok[0]:
        fail("not a legacy VTK file (first line '%s')"
             % (tok[0] if tok else ""), 0)
    v5 = "Version 5" in tok[0]
    pos = 2
    if word("the format") != "ASCII":
        fail("not ASCII (only ASCII legacy VTK is read)", pos - 1)
    if word("DATASET") != "DATASET" or word("the type") != "POLYDATA":
        fail("expected DATASET POLYDATA", pos - 1)
    points, faces, data = np.zeros((0, 3)), [], {}
    section, ndata = None, 0

    while pos < len(tok):
        key = word("a keyword")
        if key == "POINTS":
            n = count("the number of POINTS")
            word("the POINTS data type")
            points = nums(3*n, "POINTS", 3, "point").reshape(n, 3)
        elif key in ("POLYGONS", "VERTICES", "LINES", "TRIANGLE_STRIPS"):
            a, b = count("the cell count"), count("the cell list size")
            at = pos
            if v5:
                if word("OFFSETS") != "OFFSETS":
                    fail("expected OFFSETS after %s" % key, pos - 1)
                word("the OFFSETS data type")
                offsets = nums(a, "OFFSETS", conv=int)
                if word("CONNECTIVITY") != "CONNECTIVITY":
                    fail("expected CONNECTIVITY after OFFSETS", pos - 1)
                word("the CONNECTIVITY data type")
                conn = nums(b, "CONNECTIVITY", conv=int)
                if a and (offsets[0] != 0 or offsets[-1] != b
                          or np.any(np.diff(offsets) < 0)):
                    fail("bad OFFSETS of %s %d %d" % (key, a, b), at)
                cells = [list(conn[offsets[i]:offsets[i + 1]])
                         for i in range(a - 1)]
            else:
                flat = nums(b, key, conv=int)
                cells, i = [], 0
                while i < len(flat):
                    if flat[i] < 0 or i + 1 + flat[i] > len(flat):
                        fail("%s %d %d: polygon %d of size %d runs past the"
                             " list" % (key, a, b, len(cells), flat[i]), at)
                    cells.append(list(flat[i + 1:i + 1 + flat[i]]))
                    i += flat[i] + 1
                if len(cells) != a:
                    fail("%s %d %d: the list holds %d cells, not %d"
                         % (key, a, b, len(cells), a), at)
            if key == "POLYGONS":
                faces = cells
            elif cells:
                fail("%d %s (a sheet has POLYGONS only)" % (len(cells), key),
                     at)
        elif key in ("POINT_DATA", "CELL_DATA"):
            section, ndata = key, count("the number of " + key)
            if key == "CELL_DATA" and ndata != len(faces):
                fail("CELL_DATA %d does not match the %d POLYGONS"
                     % (ndata, len(faces)), pos - 1)
        elif section is None:
            fail("unexpected '%s'" % key, pos - 1)
        elif key == "SCALARS":
            name = word("a SCALARS name")
            word("the SCALARS data type")
            ncomp = 1
            if pos < len(tok) and tok[pos] != "LOOKUP_TABLE":
                ncomp = count("the SCALARS components")
            if word("LOOKUP_TABLE") != "LOOKUP_TABLE":
                fail("expected LOOKUP_TABLE after SCALARS %s" % name,
                     pos - 1)
            word("the LOOKUP_TABLE name")
            item = "face" if section == "CELL_DATA" else "point"
            vals = nums(ndata*ncomp, "%s array %s" % (section, name), ncomp,
                        item).reshape(ndata, ncomp)
            if section == "CELL_DATA":
                data[name] = vals[:, 0] if ncomp == 1 else vals
        elif key in ("VECTORS", "NORMALS", "TENSORS", "TENSORS6"):
            name = word("an array name")
            word("the data type")
            ncomp = {"TENSORS": 9, "TENSORS6": 6}.get(key, 3)
            item = "face" if section == "CELL_DATA" else "point"
            vals = nums(ndata*ncomp, "%s array %s" % (section, name), ncomp,
                        item).reshape(ndata, ncomp)
            if key == "TENSORS6":        # VTK order xx yy zz xy yz xz
                vals = vals[:, [0, 3, 5, 1, 4, 2]]
            if section == "CELL_DATA":
                data[name] = vals
        elif key == "FIELD":
            word("the FIELD name")
            narrays = count("the FIELD array count")
            for _ in range(narrays):
                name = word("a FIELD array name")
                try:
                    float(name)
                    fail("unexpected '%s' where the name of a FIELD array is"
                         " expected (more values than the count before"
                         " says?)" % name, pos - 1)
                except ValueError:
                    pass
                ncomp = count("the components of %s" % name)
                ntup = count("the tuples of %s" % name)
                word("the data type of %s" % name)
                if ntup != ndata:
                    fail("FIELD array %s has %d tuples, expected %d"
                         % (name, ntup, ndata), pos - 2)
                if ncomp < 1:
                    fail("FIELD array %s has %d components" % (name, ncomp),
                         pos - 3)
                item = "face" if section == "CELL_DATA" else "point"
                vals = nums(ncomp*ntup, "%s array %s" % (section, name),
                            ncomp, item).reshape(ntup, ncomp)
                if ncomp == 1:
                    vals = vals[:, 0]
                if section == "CELL_DATA":
                    data[name] = vals
        else:
            try:
                float(key)
                hint = " (more values than the count before says?)"
            except ValueError:
                hint = ""
            fail("unsupported keyword '%s'%s" % (key, hint), pos - 1)
    for name in TENSORS:
        if name in data:
            if data[name].ndim != 2 or data[name].shape[1] not in (6, 9):
                fail("CELL_DATA array %s has %s components (6 or 9 expected)"
                     % (name, data[name].shape[1:] or 1), len(tok) - 1)
            data[name] = sym6(data[name])
    return points, faces, data
