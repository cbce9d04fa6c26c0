"""Small helpers shared by the formFlowFoam scripts and tests: the
OpenFOAM environment of etc/bashrc, OpenFOAM files (fields, mesh lists and
dictionaries, all read and edited through foamlib), timed runs."""

import os
import pathlib
import resource
import subprocess
import time

import numpy as np
from foamlib import FoamFieldFile, FoamFile

REPO = pathlib.Path(__file__).resolve().parents[2]

FOAM_HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {name};
}}
"""

_ENV = None


def foam_env():
    """The environment of etc/bashrc, as a dict (sourced once)."""
    global _ENV
    if _ENV is None:
        out = subprocess.run(
            ["bash", "-c", ". '%s/etc/bashrc' >/dev/null 2>&1 && env -0"
             % REPO], check=True, capture_output=True).stdout
        _ENV = {}
        for item in out.split(b"\0"):
            if b"=" in item:
                key, _, value = item.partition(b"=")
                _ENV[key.decode()] = value.decode()
    return _ENV


def write_foam_dict(path, body, name=None, cls="dictionary"):
    """Write an OpenFOAM dictionary file with its FoamFile header (cls its
    class, e.g. areaScalarField for a finite-area field)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(FOAM_HEADER.format(name=name or path.name, cls=cls)
                    + body)
    return path


def _parsed(value):
    """value as foamlib data: a string is read as OpenFOAM text ("8",
    "(0 0 -9.81)", "uniform 300", "latestTime"), anything else is given to
    foamlib as it is."""
    if isinstance(value, str):
        return FoamFile.loads("v %s;" % value)["v"]
    return value


def _find_key(d, key, prefix=()):
    """Keywords of the first entry 'key' in a (sub-)dictionary, depth
    first in file order, or None."""
    for k, v in d.items():
        if k == key:
            return prefix + (k,)
        if isinstance(v, dict):
            found = _find_key(v, key, prefix + (k,))
            if found:
                return found
    return None


def set_entry(path, key, value, nested=False, add=False):
    """Set the value of the 'key value;' entry of a dictionary file (through
    foamlib: the rest of the file, comments included, is kept): the
    top-level entry of that key, or with nested the first entry of that key
    at any depth (an entry of a sub-dictionary, e.g. eta of NewtonianCoeffs).
    A string value is OpenFOAM text ("(0 0 -9.81)", "latestTime", "8").
    A missing key raises LookupError, unless add (a top-level entry is
    then appended)."""
    path = pathlib.Path(path)
    f = FoamFile(path)
    if nested:
        keywords = _find_key(f.as_dict(), key)
    else:
        keywords = (key,) if key in f or add else None
    if keywords is None:
        raise LookupError("no entry %s in %s" % (key, path))
    f[keywords] = _parsed(value)


def get_entry(path, key, nested=False):
    """The value of an entry of a dictionary file (key a keyword or a
    tuple of keywords of nested sub-dictionaries; with nested the first
    entry of that keyword at any depth), as foamlib gives it (numbers,
    numpy arrays, strings, sub-dictionaries as dicts).  A missing key
    raises KeyError."""
    f = FoamFile(path)
    if nested:
        return find_entry(f.as_dict(), key, str(path))
    return f[key]


def entry_text(path, key):
    """The top-level entry 'key' of a dictionary file as OpenFOAM text
    ('key { ... }' of a sub-dictionary, e.g. a family block of a material
    card to write into another case's card), re-written by foamlib."""
    value = FoamFile(path)[key]
    if isinstance(value, FoamFile.SubDict):
        value = value.as_dict()
    return FoamFile.dumps({key: value}, ensure_header=False).decode()


def find_entry(d, key, name="dictionary"):
    """The value of the first entry 'key' of a dict of foamlib data
    (FoamFile(...).as_dict()), depth first in file order; KeyError
    naming it when there is none."""
    keywords = _find_key(d, key)
    if keywords is None:
        raise KeyError("no entry %s in %s" % (key, name))
    for k in keywords:
        d = d[k]
    return d


# ---------------------------------------------------------------------------
# Fields and mesh lists (ascii or binary, vol or area fields)
# ---------------------------------------------------------------------------

def read_internal(path, n=None):
    """The internalField of an OpenFOAM field file (vol or finite-area,
    ascii or binary) as numpy: (n,) scalars, (n, 3) vectors, (n, 6)
    symmTensors (xx xy xz yy yz zz), (n, 9) tensors.  A uniform field is
    repeated n times when n is given, else returned as one value: shape (1,)
    for a scalar, (1, k) otherwise."""
    f = FoamFieldFile(path)
    values = np.asarray(f.internal_field, dtype=float)
    scalar = "Scalar" in (f.class_ or "") or values.ndim == 0
    uniform = values.ndim == 0 or (values.ndim == 1 and not scalar)
    if uniform:
        values = values.reshape(1, -1)
        if n is not None:
            values = np.tile(values, (n, 1))
        if scalar:
            values = values[:, 0]
    return values


def read_field(case, time, name, n=None):
    """The internal field of the field file case/time/name (read_internal)."""
    return read_internal(pathlib.Path(case) / str(time) / name, n)


def read_boundary(case, time, name):
    """The boundaryField of case/time/name: {patch: {entry: value}}, the
    values as foamlib gives them (numbers, numpy arrays, strings)."""
    bf = FoamFieldFile(pathlib.Path(case) / str(time) / name).boundary_field
    return {patch: dict(bf[patch].as_dict()) for patch in bf}


def read_list(path):
    """The list of a file without entries (polyMesh/points, owner, faces,
    faMesh/faceLevel, boundary, ...): numpy for points and labels, a list
    of label lists for faces (a binary faceCompactList, which foamlib gives
    as offsets and connectivity, is split into its faces), {patch: {entry:
    value}} for a boundary file."""
    f = FoamFile(path)
    data = f[None]
    if f.class_ == "faceCompactList" and f.format == "binary":
        offsets, conn = (np.asarray(a, dtype=int) for a in data)
        return [conn[a:b].tolist()
                for a, b in zip(offsets[:-1], offsets[1:])]
    if f.class_ in ("faceList", "faceCompactList"):
        return [[int(i) for i in face] for face in data]
    if f.class_ in ("polyBoundaryMesh", "faBoundaryMesh"):
        return {name: dict(patch) for name, patch in data}
    return np.asarray(data)


def time_dirs(case):
    """The time directories of a case (names), in time order."""
    times = []
    for d in pathlib.Path(case).iterdir():
        if d.is_dir():
            try:
                times.append((float(d.name), d.name))
            except ValueError:
                pass
    return [name for _, name in sorted(times)]


class Timing:
    """CPU seconds, wall seconds and peak memory of the runs it has timed."""

    def __init__(self):
        self.cpu = 0.0
        self.wall = 0.0
        self.peakMB = 0.0

    def run(self, args, cwd, env=None, log=None, check=True):
        """Run one command in cwd, adding its own CPU time and peak RSS."""
        cwd = pathlib.Path(cwd)
        logPath = cwd / (log or "log." + pathlib.Path(args[0]).name)
        start = time.perf_counter()
        with open(logPath, "w") as out:
            proc = subprocess.Popen(
                args, cwd=cwd, env=env or foam_env(), stdout=out,
                stderr=subprocess.STDOUT)
            _, status, usage = os.wait4(proc.pid, 0)
        self.wall += time.perf_counter() - start
        self.cpu += usage.ru_utime + usage.ru_stime
        self.peakMB = max(self.peakMB, usage.ru_maxrss / 1024.0)
        code = os.waitstatus_to_exitcode(status)
        if check and code != 0:
            raise RuntimeError(
                "%s failed (exit %d), see %s" % (args[0], code, logPath))
        return code


__all__ = ["REPO", "foam_env", "write_foam_dict", "set_entry", "get_entry",
           "find_entry", "entry_text",
           "read_internal", "read_field", "read_boundary", "read_list",
           "time_dirs", "Timing", "resource"]
