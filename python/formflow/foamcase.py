"""Small helpers shared by the formFlowFoam scripts: the OpenFOAM
environment of etc/bashrc, OpenFOAM dictionary files, timed runs."""

import os
import pathlib
import re
import resource
import subprocess
import time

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


def set_entry(path, key, value, nested=False):
    """Replace the value of the 'key value;' entry of a dictionary file:
    the one top-level entry of that key, or with nested the first entry of
    that key at any depth (an indented entry of a sub-dictionary).  A
    missing (or, top-level, repeated) key raises LookupError."""
    path = pathlib.Path(path)
    pattern = r"(?m)^(%s%s\s+)[^;]*;" % (r"\s*" if nested else "",
                                        re.escape(key))
    text, n = re.subn(pattern, lambda m: m.group(1) + str(value) + ";",
                      path.read_text(), count=1 if nested else 0)
    if n != 1:
        raise LookupError("no single entry %s in %s" % (key, path))
    path.write_text(text)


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


__all__ = ["REPO", "foam_env", "write_foam_dict", "Timing", "resource"]
