"""Pictures of the tutorials (issue 12): one PNG or more per tutorial,
written by its Allrun through scripts/plotTutorial into
<case>/postProcessing/plots/<name>.png.

Every picture is drawn from the case's monitor files (.dat,
README.md "Output files") and, for the fibre orientation, its fields;
the closed forms are those the tests compare against:

stefan      press force against L/h (R/h) from pressForce.dat with the
            lubrication closed forms of formflow.stefanTheory (free front:
            flat-front and end-corrected forms, L h = L0 h0; squeeze film:
            L fixed, the disc film on its wedge), relative error below
thermal     squeeze flow with energy on: enthalpy change against heat from
            the tools + source heat - vent outflow (energy.dat) and the
            imbalance, the press force (pressForce.dat), crystallinity and
            largest eigenvalue of A (fieldExtrema.dat)
fibres      fibre orientation A at one time: largest eigenvalue over the
            melt cells with the first eigenvector as arrows, and the
            components through the gap (fields read with foamlib; the cell
            centres C from `postProcess -func writeCellCentres`)
inflation   pole height of the clamped disc against pressure
            (membrane.dat) with the axisymmetric shooting reference of
            formflow.membraneReference, relative error below
energy      membrane energy balance (membrane.dat): external + contact work
            against internal + kinetic + dissipated energy, the residual

A missing input raises PlotInputError naming the file.
"""

import math
import pathlib
import re

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import stefanTheory  # noqa: E402
from .studies import load_dat  # noqa: E402

OUTPUT = pathlib.Path("postProcessing") / "plots"
DPI = 110


class PlotInputError(RuntimeError):
    """An input file of a picture is missing or unreadable."""


# ---------------------------------------------------------------------------
# Inputs
# ---------------------------------------------------------------------------

def _isTime(name):
    return re.fullmatch(r"[-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?", name) \
        is not None


def monitorFiles(case, name):
    """postProcessing/<name>/<time>/<name>.dat of a case, by start time."""
    case = pathlib.Path(case)
    top = case / "postProcessing" / name
    files = []
    if top.is_dir():
        files = sorted((d / (name + ".dat") for d in top.iterdir()
                        if _isTime(d.name) and (d / (name + ".dat")).is_file()),
                       key=lambda p: float(p.parent.name))
    if not files:
        raise PlotInputError(
            "missing input file %s (no postProcessing/%s/<time>/%s.dat in "
            "the case %s: did the run write the %s monitor?)"
            % (top / "<time>" / (name + ".dat"), name, name, case, name))
    return files


def _readDat(path):
    """One .dat monitor through studies.load_dat, its errors as
    PlotInputError naming the file."""
    try:
        return load_dat(path)
    except (OSError, ValueError, IndexError) as e:
        raise PlotInputError("cannot read %s: %s" % (path, e)) from e


def monitor(case, name, columns=()):
    """The columns of monitor `name`, the files of successive start times
    (restarts) joined: rows of a later file replace those of an earlier
    one from its first time on."""
    parts = [(_readDat(p), p) for p in monitorFiles(case, name)]
    for d, p in parts:
        missing = [c for c in columns if c not in d]
        if missing:
            raise PlotInputError("%s has no column %s (columns: %s)"
                                 % (p, ", ".join(missing), " ".join(d)))
        if len(d["time"]) == 0:
            raise PlotInputError("%s has no rows" % p)
    names = list(parts[0][0])
    out = {n: [] for n in names}
    for i, (d, p) in enumerate(parts):
        keep = np.ones(len(d["time"]), bool)
        if i + 1 < len(parts):
            keep = d["time"] < parts[i + 1][0]["time"][0] - 1e-12
        for n in names:
            out[n].append(d[n][keep])
    return {n: np.concatenate(v) for n, v in out.items()}


def timeDirectories(case):
    """The time directories of a case (no 0), sorted by time."""
    case = pathlib.Path(case)
    return sorted((d for d in case.iterdir()
                   if d.is_dir() and _isTime(d.name) and float(d.name) > 0),
                  key=lambda d: float(d.name))


# ---------------------------------------------------------------------------
# Output
# ---------------------------------------------------------------------------

def outputPath(case, name, output=None):
    out = pathlib.Path(output) if output else pathlib.Path(case) / OUTPUT
    out.mkdir(parents=True, exist_ok=True)
    return out / (name + ".png")


def save(fig, path):
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print("plotTutorial: wrote %s" % pathlib.Path(path).resolve())
    return pathlib.Path(path)


def _title(case, title):
    return title or pathlib.Path(case).resolve().name


# ---------------------------------------------------------------------------
# stefan: press force against the lubrication closed forms
# ---------------------------------------------------------------------------

def wedgeFilmFactor(halfAngleDeg, forceScale):
    """The exact lubrication force of the squeeze film on a wedge of
    half-angle a (rim at R cos a, side planes z = +-x tan a), times
    forceScale, over the disc's 3 pi mu V R^4/(2 h^3):
    forceScale tan(a) cos(a)^4/pi (tests/test_squeezeFlow_stefanFilm.py)."""
    a = math.radians(halfAngleDeg)
    return forceScale*math.tan(a)*math.cos(a)**4/math.pi


def stefanReferences(d, geometry, mu, length0, h0, film=False,
                     wedgeFactor=1.0):
    """(L/h, {label: reference force}) of a pressForce monitor; L the melt
    half-length (planar) or radius (disc)."""
    h, V = d["gap"], d["velocity"]
    if geometry == "planar":
        L = np.full_like(h, length0) if film \
            else stefanTheory.planarLength(length0, h0, h)
        refs = {("lubrication, 8 mu V L^3/h^3" if film else
                 "flat front, 8 mu V L^3/h^3"):
                stefanTheory.planarForce(mu, V, L, h)}
        if not film:
            refs["free front, L - (pi/8) h"] = \
                stefanTheory.planarForceEndCorrected(mu, V, L, h)
    elif geometry == "disc":
        L = np.full_like(h, length0) if film \
            else stefanTheory.discRadius(length0, h0, h)
        label = ("lubrication" if film else "flat front") \
            + ", 3 pi mu V R^4/(2 h^3)"
        if wedgeFactor != 1.0:
            label = "film on the wedge, %.5f x 3 pi mu V R^4/(2 h^3)" \
                % wedgeFactor
        refs = {label: wedgeFactor*stefanTheory.discForce(mu, V, L, h)}
        if not film:
            refs["free front, R - (pi/8) h"] = \
                stefanTheory.discForceEndCorrected(mu, V, L, h)
    else:
        raise ValueError("geometry planar or disc, not %r" % geometry)
    return L/h, refs


def plotStefan(case, geometry, mu, length0, h0, film=False, wedgeAngle=None,
               forceScale=72.0, title=None, name="pressForce", output=None):
    d = monitor(case, "pressForce", ("gap", "velocity", "force"))
    wf = 1.0 if wedgeAngle is None else wedgeFilmFactor(wedgeAngle,
                                                        forceScale)
    LbyH, refs = stefanReferences(d, geometry, mu, length0, h0, film, wf)
    sym = "L/h" if geometry == "planar" else "R/h"
    unit = "F/W [N/m]" if geometry == "planar" else "F [N]"
    front = "squeeze film (%s fixed)" % sym[0] if film \
        else "free front (%s h = const)" % ("L" if geometry == "planar"
                                            else "R^2")

    fig, (ax, ex) = plt.subplots(2, 1, figsize=(7.5, 7.5), sharex=True,
                                 gridspec_kw={"height_ratios": (3, 2)})
    ax.plot(LbyH, d["force"], "k-", lw=2.5, label="squeezeFlowFoam")
    styles = ["C0--", "C3-."]
    for (label, F), st in zip(refs.items(), styles):
        ax.plot(LbyH, F, st, lw=1.5, label=label)
        ex.plot(LbyH, 100*(d["force"]/F - 1), st, lw=1.5,
                label="against " + label)
    if not film and LbyH.min() < 10 < LbyH.max():
        # The tests compare from L/h = 10 on: shorter, the front's end
        # region is not small against the melt
        for a in (ax, ex):
            a.axvspan(LbyH.min(), 10, color="0.9", zorder=0)
        ex.text(10, ex.get_ylim()[0], " tests: %s >= 10" % sym, va="bottom",
                fontsize=8, color="0.4")
    ax.set_yscale("log")
    ax.set_ylabel("press force " + unit)
    ax.set_title("%s: press force, %s\nmu = %g Pa s, %s0 = %g mm, h0 = %g mm"
                 % (_title(case, title), front, mu, sym[0], 1e3*length0,
                    1e3*h0))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    ex.axhline(0, color="0.5", lw=0.8)
    ex.set_xlabel("%s [-] (the gap h closes from %.3g to %.3g mm)"
                  % (sym, 1e3*d["gap"][0], 1e3*d["gap"][-1]))
    ex.set_ylabel("relative error of the force [%]")
    ex.grid(True, alpha=0.3)
    ex.legend(loc="best", fontsize=9)
    fig.tight_layout()
    for label, F in refs.items():
        e = d["force"]/F - 1
        print("plotTutorial: force against %s: %+.2f %% to %+.2f %% "
              "(%s %.3g to %.3g)" % (label, 100*e.min(), 100*e.max(), sym,
                                     LbyH.min(), LbyH.max()))
    return save(fig, outputPath(case, name, output))


# ---------------------------------------------------------------------------
# thermal: energy balance, force and crystallinity of a squeeze flow
# ---------------------------------------------------------------------------

def plotThermal(case, title=None, name="thermal", output=None,
                forceUnit="N/m"):
    e = monitor(case, "energy", ("enthalpy", "heatFromTools", "sourceHeat",
                                 "ventEnthalpyOutflow"))
    f = monitor(case, "pressForce", ("force",))
    x = monitor(case, "fieldExtrema", ("minX", "maxX", "maxEigenvalueA"))
    t = e["time"]
    dH = e["enthalpy"] - e["enthalpy"][0]
    rhs = e["heatFromTools"] + e["sourceHeat"] - e["ventEnthalpyOutflow"]

    fig, axs = plt.subplots(2, 2, figsize=(11, 8))
    ax = axs[0, 0]
    ax.plot(t, dH, "k-", lw=2.5, label="enthalpy change H(t) - H(0)")
    ax.plot(t, rhs, "C3--", lw=1.5,
            label="heat from tools + source heat - vent outflow")
    ax.plot(t, e["heatFromTools"], "C0:", lw=1.2, label="heat from tools")
    ax.plot(t, e["sourceHeat"], "C2:", lw=1.2, label="source heat")
    ax.plot(t, -e["ventEnthalpyOutflow"], "C1:", lw=1.2,
            label="- vent enthalpy outflow")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("energy [J] (over the mesh's depth)")
    ax.set_title("energy balance")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)

    ax = axs[0, 1]
    scale = np.max(np.abs(e["heatFromTools"]))
    if scale <= 0:
        scale = max(np.max(np.abs(dH)), 1e-300)
    ax.plot(t, 100*(dH - rhs)/scale, "k-")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("(dH - heat in) / max|heat from tools| [%]")
    ax.set_title("energy balance residual")
    ax.grid(True, alpha=0.3)

    ax = axs[1, 0]
    ax.plot(f["time"], f["force"], "k-")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("press force [%s]" % forceUnit)
    ax.set_title("press force")
    ax.grid(True, alpha=0.3)

    ax = axs[1, 1]
    ax.plot(x["time"], x["maxX"], "C3-", lw=2, label="max X")
    ax.plot(x["time"], x["minX"], "C0--", lw=1.5, label="min X")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("relative crystallinity X [-]")
    if np.max(x["maxX"]) > 0 and np.max(x["maxX"]) < 1e-2:
        ax.set_yscale("symlog", linthresh=max(1e-12, 1e-4*x["maxX"].max()))
    ax.set_title("crystallinity and fibre alignment")
    ax.grid(True, alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(x["time"], x["maxEigenvalueA"], "C2-.", lw=1.5,
             label="max eigenvalue of A (right)")
    ax2.set_ylabel("largest eigenvalue of A [-]")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper left")
    fig.suptitle("%s: squeeze flow with heat transfer" % _title(case, title))
    fig.tight_layout()
    print("plotTutorial: energy balance at %g s: dH = %.6g J, heat in = "
          "%.6g J (%+.3f %% of max|heat from tools|); max X = %.4g"
          % (t[-1], dH[-1], rhs[-1], 100*(dH[-1] - rhs[-1])/scale,
             x["maxX"][-1]))
    return save(fig, outputPath(case, name, output))


# ---------------------------------------------------------------------------
# fibres: the orientation tensor over the cells
# ---------------------------------------------------------------------------

def _field(case, time, field):
    """internal_field of a volume field with foamlib; PlotInputError when
    the file is not there."""
    path = pathlib.Path(case) / time / field
    if not path.is_file():
        raise PlotInputError("missing input file %s" % path)
    from foamlib import FoamCase
    try:
        value = FoamCase(case)[time][field].internal_field
    except Exception as e:   # foamlib's parse errors
        raise PlotInputError("cannot read %s: %s" % (path, e)) from e
    return np.asarray(value, dtype=float)


def principal(A):
    """Largest eigenvalue and its unit eigenvector per cell of a symmTensor
    field (n, 6: xx xy xz yy yz zz) or tensor field (n, 9)."""
    A = np.atleast_2d(A)
    if A.shape[1] == 6:
        xx, xy, xz, yy, yz, zz = A.T
        M = np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1),
                      np.stack([xz, yz, zz], -1)], 1)
    elif A.shape[1] == 9:
        M = 0.5*(A.reshape(-1, 3, 3) + A.reshape(-1, 3, 3).transpose(0, 2, 1))
    else:
        raise ValueError("A: 6 or 9 components per cell, not %d" % A.shape[1])
    w, v = np.linalg.eigh(M)
    return w[:, -1], v[:, :, -1], M


def arrowCells(x, y, maxArrows):
    """Indices of about maxArrows cells on a regular pick of the rows and
    columns of cell centres (every cell of a small mesh)."""
    ux = np.unique(np.round(x, 9))
    uy = np.unique(np.round(y, 9))
    if len(ux)*len(uy) > 4*len(x):       # not a structured grid
        return np.arange(0, len(x), max(1, len(x)//maxArrows))
    ny = min(len(uy), max(1, int(round(math.sqrt(
        maxArrows*len(uy)/max(len(ux), 1))))))
    nx = max(1, maxArrows//ny)
    kx = max(1, int(math.ceil(len(ux)/nx)))
    ky = max(1, int(math.ceil(len(uy)/ny)))
    keep = np.isin(np.round(x, 9), ux[kx//2::kx]) \
        & np.isin(np.round(y, 9), uy[ky//2::ky])
    return np.nonzero(keep)[0]


def plotFibres(case, time=None, title=None, name="fibres", output=None,
               alphaField="alpha.melt", maxArrows=150):
    case = pathlib.Path(case)
    if time is None:
        times = [d for d in timeDirectories(case) if (d / "A").is_file()]
        if not times:
            raise PlotInputError("missing input file %s (no time directory "
                                 "of %s holds the field A)"
                                 % (case / "<time>" / "A", case))
        time = times[-1].name
    A = _field(case, time, "A")
    if not (case / time / "C").is_file():
        raise PlotInputError(
            "missing input file %s (run `postProcess -func writeCellCentres "
            "-time %s` first)" % (case / time / "C", time))
    C = _field(case, time, "C")
    lam, v, M = principal(A)
    melt = np.ones(len(lam), bool)
    if (case / time / alphaField).is_file():
        melt = _field(case, time, alphaField) > 0.5
    x, y = 1e3*C[melt, 0], 1e3*C[melt, 1]
    lam, v, M = lam[melt], v[melt], M[melt]
    # The 2D cases lie in x-y: the arrows show the eigenvector's in-plane
    # part, sign-free (a fibre direction), at its true angle
    u, w = v[:, 0], v[:, 1]
    flip = u < 0
    u, w = np.where(flip, -u, u), np.where(flip, -w, w)

    fig, (ax, bx) = plt.subplots(2, 1, figsize=(11, 8),
                                 gridspec_kw={"height_ratios": (3, 2)})
    try:
        sc = ax.tripcolor(x, y, lam, shading="gouraud", cmap="viridis")
    except (ValueError, RuntimeError):     # too few or collinear cells
        sc = ax.scatter(x, y, c=lam, s=12, marker="s", cmap="viridis")
    cb = fig.colorbar(sc, ax=ax)
    cb.set_label("largest eigenvalue of A [-]\n(1/3 random, 1/2 planar "
                 "random, 1 aligned)")
    pick = arrowCells(x, y, maxArrows)
    # Bars of the in-plane part of the first eigenvector: full length for
    # a direction in the x-y plane, short for one out of it (along z)
    ax.quiver(x[pick], y[pick], u[pick], w[pick], angles="uv",
              pivot="mid", headwidth=0, headlength=0, headaxislength=0,
              width=0.0025, color="k",
              scale=2.0*max(len(np.unique(np.round(x[pick], 9))), 8))
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm] (stretched)")
    ax.set_title("melt cells (alpha > 0.5): colour the largest eigenvalue, "
                 "bars its eigenvector's x-y part at its true angle "
                 "(short: out of plane)", fontsize=9)

    # Through the gap at the middle of the melt
    xm = np.median(x)
    col = np.abs(x - x[np.argmin(np.abs(x - xm))]) < 1e-9
    order = np.argsort(y[col])
    yy = y[col][order]
    bx.plot(yy, lam[col][order], "-", color="0.7", lw=5,
            label="largest eigenvalue")
    for (i, j), label, st in [((0, 0), "A_xx", "C0-"),
                              ((1, 1), "A_yy", "C3-"),
                              ((2, 2), "A_zz", "C2-"),
                              ((0, 1), "A_xy", "C1--")]:
        bx.plot(yy, M[col][order][:, i, j], st, marker=".", label=label)
    bx.set_xlabel("y [mm] across the gap at x = %.3g mm" % x[col][0])
    bx.set_ylabel("orientation tensor A [-]")
    bx.legend(fontsize=8, ncol=5)
    bx.grid(True, alpha=0.3)
    fig.suptitle("%s: fibre orientation A at %s s" % (_title(case, title),
                                                      time))
    fig.tight_layout()
    print("plotTutorial: fibre orientation at %s s: largest eigenvalue "
          "%.4f to %.4f over %d melt cells" % (time, lam.min(), lam.max(),
                                              len(lam)))
    return save(fig, outputPath(case, name, output))


# ---------------------------------------------------------------------------
# membrane: inflation against the shooting reference, energy balance
# ---------------------------------------------------------------------------

def plotInflation(case, title=None, name="inflation", output=None,
                  nReference=25):
    from . import membraneReference as mr
    m = monitor(case, "membrane", ("pressure", "maxDisplacement"))
    p, H = m["pressure"], m["maxDisplacement"]
    pmax = p.max()
    if pmax <= 0:
        raise PlotInputError("no positive pressure in postProcessing/"
                             "membrane of %s" % case)
    pr = np.linspace(0.05*pmax, pmax, nReference)
    Hr = np.array([mr.reference_pole_height(pk) for pk in pr])
    ramp = np.diff(p, prepend=-1) > 0
    sel = p > 0.1*pmax
    err = H[sel]/np.interp(p[sel], pr, Hr) - 1

    fig, (ax, ex) = plt.subplots(2, 1, figsize=(7.5, 7.5), sharex=True,
                                 gridspec_kw={"height_ratios": (3, 2)})
    ax.plot(1e-3*p[ramp], 1e3*H[ramp], "k-", lw=2.5,
            label="membraneFormingFoam (ramp)")
    ax.plot(1e-3*p[~ramp], 1e3*H[~ramp], "ks", ms=4,
            label="membraneFormingFoam (hold)")
    ax.plot(1e-3*pr, 1e3*Hr, "C3--", lw=1.5,
            label="axisymmetric shooting reference")
    ax.set_ylabel("pole height [mm]")
    ax.set_title("%s: pole height of the clamped disc\n"
                 "Mooney-Rivlin C10 = %g Pa, C01 = %g Pa, h0 = %g mm, "
                 "radius %g mm"
                 % (_title(case, title), mr.C10, mr.C01, 1e3*mr.H0,
                    1e3*mr.RADIUS))
    ax.legend(loc="lower right")
    ax.grid(True, alpha=0.3)
    ex.plot(1e-3*p[sel], 100*err, "k.", ms=3)
    ex.axhline(0, color="0.5", lw=0.8)
    ex.set_xlabel("differential pressure [kPa]")
    ex.set_ylabel("pole height against reference [%]")
    ex.set_title("p > %g kPa (below it the start of the ramp lags the "
                 "static curve)" % (1e-3*0.1*pmax), fontsize=9)
    ex.grid(True, alpha=0.3)
    fig.tight_layout()
    print("plotTutorial: pole height against the reference: %+.2f %% to "
          "%+.2f %% (p > %g Pa)" % (100*err.min(), 100*err.max(),
                                    0.1*pmax))
    return save(fig, outputPath(case, name, output))


def plotEnergy(case, title=None, name="energy", output=None):
    m = monitor(case, "membrane", ("kineticEnergy", "externalWork",
                                   "internalEnergy", "dissipatedEnergy",
                                   "contactWork"))
    t = m["time"]
    W = m["externalWork"] + m["contactWork"]
    U, K, D = m["internalEnergy"], m["kineticEnergy"], m["dissipatedEnergy"]
    scale = max(np.max(np.abs(W)), 1e-300)

    fig, (ax, ex) = plt.subplots(2, 1, figsize=(7.5, 7.5), sharex=True,
                                 gridspec_kw={"height_ratios": (3, 2)})
    ax.plot(t, W, "k-", lw=2.5, label="external work + contact work")
    ax.plot(t, U + K + D, "C3--", lw=1.5,
            label="internal + kinetic + dissipated")
    ax.plot(t, U, "C0:", label="internal energy")
    ax.plot(t, K, "C2:", label="kinetic energy")
    ax.plot(t, D, "C1:", label="dissipated energy")
    if np.any(m["contactWork"] != 0):
        ax.plot(t, m["contactWork"], "C4:", label="contact work")
    ax.set_ylabel("energy [J]")
    ax.set_title("%s:\nenergy balance of the sheet" % _title(case, title))
    ax.legend(loc="upper left", fontsize=9)
    ax.grid(True, alpha=0.3)
    res = (W - (U + K + D))/scale
    ex.plot(t, 100*res, "k-")
    ex.axhline(0, color="0.5", lw=0.8)
    ex.set_xlabel("time [s]")
    ex.set_ylabel("(work - energy) / max|work| [%]")
    ex.grid(True, alpha=0.3)
    fig.tight_layout()
    print("plotTutorial: energy balance residual at most %.3f %% of the "
          "final work" % (100*np.max(np.abs(res))))
    return save(fig, outputPath(case, name, output))


__all__ = [
    "PlotInputError", "monitor", "monitorFiles", "timeDirectories",
    "outputPath", "wedgeFilmFactor", "stefanReferences", "principal",
    "plotStefan", "plotThermal", "plotFibres", "plotInflation",
    "plotEnergy",
]
