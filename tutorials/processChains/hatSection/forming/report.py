#!/usr/bin/env python3
"""Summary of the hat-section forming run (tutorials/processChains/hatSection/forming).

Reads postProcessing/sheet/<time>/sheet.vtk, postProcessing/membrane/0/membrane.dat and
log.membraneFormingFoam and prints: run cost (steps, CPU time), the added
mass of the mass scaling, the kinetic energy against the external work
(quasi-static check), the thickness range, the contact state on each tool
(node mid-surface within 1 % of h of its offset surface, from the
hatGeometry profiles), the temperatures of the bottom (-n, lower tool) and
top (+n, upper tool) surfaces and of the core, the largest crystallinity
the number of folded faces and the position of the blank ends against the
cavity ends.

    report.py [-time 8] [-d 0.00025]
"""

import argparse
import os
import pathlib
import re
import sys

import numpy as np

from formflow import hatGeometry as g  # noqa: E402
from formflow import sheetio  # noqa: E402
from formflow.studies import load_dat  # noqa: E402

AVRAMI_N = 2.5      # etc/materials/PA6GF47, crystallisation


def polylineDistance(p, poly):
    """Signed distance of the (x, z) points p from a polyline running
    towards +x (positive above it, along its left normal)."""
    best = np.full(len(p), np.inf)
    sign = np.ones(len(p))
    for a, b in zip(poly[:-1], poly[1:]):
        t = b - a
        L2 = t @ t
        s = np.clip(((p - a) @ t)/L2, 0, 1)
        q = a + s[:, None]*t
        r = p - q
        d = np.linalg.norm(r, axis=1)
        nrm = np.array([-t[1], t[0]])/np.sqrt(L2)
        closer = d < best
        best[closer] = d[closer]
        sign[closer] = np.where(r[closer] @ nrm >= 0, 1, -1)
    return sign*best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-time", default="8")
    ap.add_argument("-d", type=float, default=0.00025)
    args = ap.parse_args()

    out = {}
    log = pathlib.Path("log.membraneFormingFoam").read_text()
    m = re.search(r"added mass (\S+) kg \((\S+)% of (\S+) kg\)", log)
    if m:
        out["added mass [kg]"] = float(m.group(1))
        out["added mass / physical"] = float(m.group(2))/100
    m = re.findall(r"(\d+) steps, \S+ element-steps", log)
    if m:
        out["steps"] = int(m[-1])
    m = re.findall(r"ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", log)
    if m:
        out["CPU time [s]"] = float(m[-1][0])
        out["clock time [s]"] = float(m[-1][1])
    out["squeeze reports"] = log.count("squeezed between two tools")

    mon = load_dat("postProcessing/membrane/0/membrane.dat")
    t, K, W = mon["time"], mon["kineticEnergy"], mon["externalWork"]
    Wmax = max(np.max(np.abs(W)), 1e-300)
    out["max kinetic energy / max external work"] = float(K.max()/Wmax)
    # The press stage: the kinetic energy against the energy the press
    # puts into the sheet (its viscous dissipation, D column)
    press = t > 6
    if press.any():
        D = mon["dissipatedEnergy"]
        dD = D[press][-1] - D[~press][-1]
        out["press 6-8 s: max K [J]"] = float(K[press].max())
        out["press 6-8 s: dissipated energy [J]"] = float(dD)
        out["press 6-8 s: max K / dissipated"] = float(
            K[press].max()/max(dD, 1e-300))
    out["kinetic energy at the end [J]"] = float(K[-1])
    out["external work at the end [J]"] = float(W[-1])

    points, faces, data = sheetio.read_sheet(
        sheetio.sheet_path(".", args.time))
    points = np.asarray(points)
    h = np.asarray(data["h"])
    out["h min, max [mm]"] = (1e3*h.min(), 1e3*h.max())

    # Node thickness: mean of the adjacent faces
    hn = np.zeros(len(points))
    wn = np.zeros(len(points))
    for f, hf in zip(faces, h):
        hn[list(f)] += hf
        wn[list(f)] += 1
    hn /= np.maximum(wn, 1)

    # Folded faces: the normal of every face of the hat's sheet points up
    # (n_z >= cos 45 deg on the walls); a fold turns it down
    nz = []
    for f in faces:
        p = points[list(f)]
        n = np.cross(p[1] - p[0], p[2] - p[0])
        nz.append(n[2]/np.linalg.norm(n))
    out["folded faces (n_z < 0)"] = int(np.sum(np.array(nz) < 0))

    xz = points[:, [0, 2]]
    dLow = polylineDistance(xz, g.lowerProfile()) - 0.5*hn
    up = g.upperProfile(args.d)
    dUp = -polylineDistance(xz, up) - 0.5*hn
    tol = 0.01*hn
    out["nodes on the lower tool"] = float(np.mean(np.abs(dLow) < tol))
    out["nodes on the upper tool"] = float(np.mean(np.abs(dUp) < tol))
    out["nodes on both"] = float(np.mean((np.abs(dLow) < tol)
                                         & (np.abs(dUp) < tol)))
    out["min clearance to the lower / upper offset surface [mm]"] = (
        1e3*dLow.min(), 1e3*dUp.min())

    if "Tlayers" in data:
        TL = np.asarray(data["Tlayers"])
        core = TL[:, TL.shape[1]//2]
        out["T bottom (-n, lower tool) min, max [K]"] = (
            TL[:, 0].min(), TL[:, 0].max())
        out["T top (+n, upper tool) min, max [K]"] = (
            TL[:, -1].min(), TL[:, -1].max())
        out["T core min, max [K]"] = (core.min(), core.max())
    if "T" in data:
        out["T mean min, max [K]"] = (np.min(data["T"]), np.max(data["T"]))
    if "theta" in data:
        X = 1 - np.exp(-np.asarray(data["theta"])**AVRAMI_N)
        out["X mean max [-]"] = float(X.max())

    # Blank ends (along x) against the cavity ends
    xe = g.lowerProfile()[-1, 0]
    out["blank ends x [mm]"] = (1e3*points[:, 0].min(),
                                1e3*points[:, 0].max())
    out["cavity end x [mm]"] = 1e3*xe

    for k, v in out.items():
        if isinstance(v, tuple):
            v = ", ".join("%.6g" % x for x in v)
        elif isinstance(v, float):
            v = "%.6g" % v
        print("%-55s %s" % (k, v))


if __name__ == "__main__":
    main()
