"""Squeeze-flow sections of scripts/benchmark (issue 7).

squeeze:  squeezeFlowFoam against stock compressibleInterFoam on the same
          mesh, the same fixed time step and the same number of steps and
          outer iterations; then the added cost of each physics.
parallel: stefanFilm refined, on 1 and 2 MPI ranks (hierarchical).
"""

import pathlib
import re
import shutil

from .foamcase import (REPO, Timing, entry_text, foam_env, set_entry,
                       write_foam_dict)
from .studies import load_dat

# ---------------------------------------------------------------------------
# Common mesh: the stefanFilm channel (half film, symmetry at x = 0, vent at
# x = L), static, the flow driven by the upper wall sliding at U_LID.
# ---------------------------------------------------------------------------

L_MM = 20.0     # [mm] plate half-length
H_MM = 2.0      # [mm] gap
U_LID = 1e-3    # [m/s] upper wall speed (x)
DT = 1e-4       # [s] fixed time step
ETA = 1e4       # [Pa s] melt viscosity
N_OUTER = 3     # outer iterations per step, fixed (no residualControl)

BLOCKMESH = """
scale 1e-3;
vertices
(
    (0 0 0) (%(L)g 0 0) (%(L)g %(h)g 0) (0 %(h)g 0)
    (0 0 1) (%(L)g 0 1) (%(L)g %(h)g 1) (0 %(h)g 1)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%(nx)d %(ny)d 1) simpleGrading (1 1 1) );
boundary
(
    lowerWall { type wall; faces ((0 1 5 4)); }
    upperWall { type wall; faces ((3 7 6 2)); }
    symmetry { type symmetryPlane; faces ((0 4 7 3)); }
    vent { type patch; faces ((1 2 6 5)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
"""

CONTROL = """
application %(app)s;
startFrom startTime; startTime 0; stopAt endTime; endTime %(end).12g;
deltaT %(dt)g; writeControl timeStep; writeInterval %(steps)d;
writeFormat binary; writePrecision 12; timeFormat general;
timePrecision 12; runTimeModifiable false;
adjustTimeStep no; maxCo 1e6; maxAlphaCo 1e6; maxDeltaT 1;
maxGapFraction 1;
"""

SOLVERS = """
    "(p|p_rgh)(Final)?"
    { solver GAMG; smoother DIC; tolerance 1e-8; relTol 1e-6; }
    "U(Final)?"
    { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }
    "(T|theta|A)(Final)?"
    { solver PBiCGStab; preconditioner DILU; tolerance 1e-10; relTol 0; }
"""

RELAX = """
relaxationFactors
{
    fields { p 0.3; pFinal 0.3; p_rgh 0.3; p_rghFinal 0.3; }
    equations { U 0.7; UFinal 0.7; }
}
"""

FVSOLUTION_SQUEEZE = """
solvers
{
    "alpha.melt.*" { nLimiterIter 3; }
%s
}
PIMPLE
{
    momentumPredictor yes; consistent no; nOuterCorrectors %d;
    nCorrectors 1; nNonOrthogonalCorrectors 0;
}
%s
"""

FVSOLUTION_CIF = """
solvers
{
    "alpha.melt.*"
    {
        nAlphaCorr 1; nAlphaSubCycles 1; cAlpha 1; MULESCorr no;
        nLimiterIter 3;
    }
%s
}
PIMPLE
{
    momentumPredictor yes; transonic no; nOuterCorrectors %d;
    nCorrectors 1; nNonOrthogonalCorrectors 0;
}
%s
"""

FVSCHEMES = """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default Gauss linear;
    div(rhoPhi,U) Gauss linearUpwind grad(U);
    div(phi,alpha) Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(phi,rho) Gauss upwind;
    div(rhoCpPhi,T) Gauss upwind;
    div(rhoPhi,T) Gauss upwind;
    div(rhoPhi,K) Gauss upwind;
    div(phi,p) Gauss upwind;
    div(phi,k) Gauss upwind;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""

PATCHES = ["lowerWall", "upperWall", "symmetry", "vent", "frontAndBack"]


def field(path, cls, dims, internal, patches):
    body = "dimensions %s;\ninternalField uniform %s;\nboundaryField\n{\n" % (
        dims, internal)
    for name in PATCHES:
        bc = patches.get(name, "type zeroGradient;")
        if name == "symmetry":
            bc = "type symmetryPlane;"
        elif name == "frontAndBack":
            bc = "type empty;"
        body += "    %s { %s }\n" % (name, bc)
    body += "}\n"
    write_foam_dict(path, body, cls=cls)


def common_case(case, app, nx, ny, steps):
    case = pathlib.Path(case)
    shutil.rmtree(case, ignore_errors=True)
    write_foam_dict(case / "system" / "blockMeshDict",
                    BLOCKMESH % {"L": L_MM, "h": H_MM, "nx": nx, "ny": ny})
    write_foam_dict(case / "system" / "controlDict",
                    CONTROL % {"app": app, "end": steps * DT, "dt": DT,
                               "steps": steps})
    write_foam_dict(case / "system" / "fvSchemes", FVSCHEMES)
    lid = "type fixedValue; value uniform (%g 0 0);" % U_LID
    wall = "type fixedValue; value uniform (0 0 0);"
    vent = "type pressureInletOutletVelocity; value uniform (0 0 0);"
    field(case / "0" / "U", "volVectorField", "[0 1 -1 0 0 0 0]",
          "(0 0 0)", {"lowerWall": wall, "upperWall": lid, "vent": vent})
    field(case / "0" / "alpha.melt", "volScalarField", "[0 0 0 0 0 0 0]",
          "1", {"vent": "type inletOutlet; inletValue uniform 1; "
                "value uniform 1;"})
    field(case / "0" / "T", "volScalarField", "[0 0 0 1 0 0 0]", "500",
          {"vent": "type inletOutlet; inletValue uniform 500; "
           "value uniform 500;"})
    return case


MELT_CARD = {
    "rhoConst": "equationOfState { model rhoConst; "
                "rhoConstCoeffs { rho 1000; } }\n",
    "viscosity": "viscosity { model Newtonian; NewtonianCoeffs "
                 "{ eta %g; } }\n" % ETA,
}


def card_block(name):
    """A family block of the shipped PA6GF47 card (foamcase.entry_text)."""
    return entry_text(REPO / "etc" / "materials" / "PA6GF47", name) + "\n"


def squeeze_case(case, nx, ny, steps, physics=None):
    case = common_case(case, "squeezeFlowFoam", nx, ny, steps)
    field(case / "0" / "p", "volScalarField", "[1 -1 -2 0 0 0 0]", "1e5",
          {"vent": "type fixedValue; value uniform 1e5;"})
    write_foam_dict(case / "system" / "fvSolution",
                    FVSOLUTION_SQUEEZE % (SOLVERS, N_OUTER, RELAX))
    card = MELT_CARD["rhoConst"] + MELT_CARD["viscosity"]
    # verbose: run_timed reads the ExecutionTime line of every step
    props = {"thermal": "off", "crystallisation": "off",
             "fibreOrientation": "off", "verbose": "on"}
    if physics == "Tait":
        card = card_block("equationOfState") + MELT_CARD["viscosity"]
    elif physics == "thermal":
        props["thermal"] = "on"
        card += card_block("thermal")
    elif physics == "crystallisation":
        props["crystallisation"] = "on"
        card += card_block("crystallisation") + card_block("thermal")
    elif physics == "fibres":
        props["fibreOrientation"] = "on"
        card += card_block("fibreOrientation")
    write_foam_dict(case / "constant" / "materialProperties", card)
    write_foam_dict(
        case / "constant" / "squeezeFlowProperties",
        "".join("%s %s;\n" % kv for kv in props.items())
        + "air { R 287; mu 1.8e-5; viscosityRatioMin 1e-4; Cp 1005; "
          "kappa 0.026; }\n")
    # a press that does not move: the mesh is static
    write_foam_dict(
        case / "constant" / "pressProperties",
        "gapDirection (0 1 0); lowerTool lowerWall; upperTool upperWall;\n"
        "vents (vent); profile velocity; velocity constant 0;\n"
        "finalGap %g; forceScale 2000; pRef 1e5;\n" % (0.5e-3 * H_MM))
    return case


def cif_case(case, nx, ny, steps, physics=None):
    case = common_case(case, "compressibleInterFoam", nx, ny, steps)
    field(case / "0" / "p", "volScalarField", "[1 -1 -2 0 0 0 0]", "1e5",
          {"vent": "type calculated; value uniform 1e5;",
           "lowerWall": "type calculated; value uniform 1e5;",
           "upperWall": "type calculated; value uniform 1e5;"})
    field(case / "0" / "p_rgh", "volScalarField", "[1 -1 -2 0 0 0 0]",
          "1e5", {"vent": "type fixedValue; value uniform 1e5;",
                  "lowerWall": "type fixedFluxPressure; value uniform 1e5;",
                  "upperWall": "type fixedFluxPressure; value uniform 1e5;"})
    solvers = SOLVERS
    if physics == "T1":
        # the energy equation cannot be switched off: one iteration only
        solvers += ('    "T(Final)?" { solver PBiCGStab; preconditioner '
                    'DILU; tolerance 1e-10; relTol 0; maxIter 1; }\n')
    write_foam_dict(case / "system" / "fvSolution",
                    FVSOLUTION_CIF % (solvers, N_OUTER, RELAX))
    c = case / "constant"
    write_foam_dict(c / "g", "dimensions [0 1 -2 0 0 0 0];\n"
                    "value (0 0 0);\n")
    write_foam_dict(c / "turbulenceProperties", "simulationType laminar;\n")
    write_foam_dict(c / "thermophysicalProperties",
                    "phases (melt air);\npMin 1e3;\nsigma 0;\n")
    thermo = ("thermoType { type heRhoThermo; mixture pureMixture; "
              "transport const; thermo hConst; equationOfState %s; "
              "specie specie; energy sensibleInternalEnergy; }\n"
              "mixture { specie { molWeight %g; } %s thermodynamics "
              "{ Cp %g; Hf 0; } transport { mu %g; Pr 1; } }\n")
    write_foam_dict(c / "thermophysicalProperties.melt",
                    thermo % ("rhoConst", 100, "equationOfState "
                              "{ rho 1000; }", 1500, ETA))
    # the air viscosity at squeezeFlowFoam's floor, 1e-4 of the melt
    write_foam_dict(c / "thermophysicalProperties.air",
                    thermo % ("perfectGas", 28.9, "", 1005, 1e-4 * ETA))
    return case


TIME_RE = re.compile(r"(?m)^ExecutionTime = ([0-9.eE+-]+) s\s+"
                     r"ClockTime = ([0-9.eE+-]+) s")


def run_timed(case, app, parallel=0):
    """Run blockMesh (+ decomposePar) and app; per-step CPU seconds of the
    time loop from the ExecutionTime lines (first step dropped)."""
    env = foam_env()
    Timing().run(["blockMesh"], case, env=env)
    timing = Timing()
    if parallel:
        Timing().run(["decomposePar", "-force"], case, env=env)
        timing.run(["mpirun", "-np", str(parallel), app, "-parallel"],
                   case, env=env, log="log." + app)
    else:
        timing.run([app], case, env=env)
    log = (case / ("log." + app)).read_text()
    t = [(float(a), float(b)) for a, b in TIME_RE.findall(log)]
    steps = len(t)
    cells = int(re.search(r"nCells: (\d+)",
                          (case / "log.blockMesh").read_text()).group(1))
    loop = (t[-1][0] - t[0][0]) / max(steps - 1, 1)
    loopWall = (t[-1][1] - t[0][1]) / max(steps - 1, 1)
    return {"cells": cells, "steps": steps, "stepCpu": loop,
            "stepWall": loopWall, "wall": timing.wall, "cpu": timing.cpu,
            "memMB": timing.peakMB, "log": log}


def bench_squeeze(args, work):
    nx, ny = (160, 16) if args.quick else (320, 32)
    steps = args.steps or (20 if args.quick else 40)
    rows = []
    runs = [("compressibleInterFoam", None), ("compressibleInterFoam", "T1"),
            ("squeezeFlowFoam", None),
            ("squeezeFlowFoam", "thermal"),
            ("squeezeFlowFoam", "crystallisation"),
            ("squeezeFlowFoam", "fibres"), ("squeezeFlowFoam", "Tait")]
    for app, physics in runs:
        label = app + ("_" + physics if physics else "")
        case = work / label
        if app == "compressibleInterFoam":
            cif_case(case, nx, ny, steps, physics)
        else:
            squeeze_case(case, nx, ny, steps, physics)
        r = run_timed(case, app)
        r.update(app=app, physics=physics or "none")
        r["perCell"] = r["stepCpu"] / r["cells"]
        r["iters"] = {}
        for eq, n in re.findall(r"Solving for (\w+), .*No Iterations (\d+)",
                                r["log"]):
            r["iters"][eq] = r["iters"].get(eq, 0) + int(n)
        r["selected"] = re.findall(r"Selecting (\w+ model (?:type )?\w+)",
                                   r["log"])
        rows.append(r)
        print("benchmark squeeze: %-22s %-15s %6d cells %3d steps "
              "%.3g s/step %.3g s/(cell step)"
              % (app, r["physics"], r["cells"], r["steps"], r["stepCpu"],
                 r["perCell"]), flush=True)
        if not args.keep:
            shutil.rmtree(case, ignore_errors=True)
    cif, cif1, base = rows[0], rows[1], rows[2]
    lines = [
        "## Squeeze flow",
        "",
        "`scripts/benchmark squeeze%s`: the stefanFilm channel (L = %g mm, "
        "gap %g mm, %d x %d = %d cells, 2D), STATIC mesh (squeezeFlowFoam's "
        "press at velocity 0, stock compressibleInterFoam has no press), "
        "the flow driven by the upper wall sliding at %g m/s, the melt "
        "(eta = %g Pa s, rhoConst 1000 kg/m3) filling the channel, vent "
        "at 1e5 Pa.  Both solvers: fixed deltaT = %g s, %d steps, exactly "
        "%d outer iterations a step (no residualControl), 1 pressure "
        "corrector, the same linear solvers and tolerances (GAMG p / "
        "p_rgh 1e-8, PBiCGStab U 1e-12, T theta A 1e-10), the same "
        "relaxation, MULES with 3 limiter iterations, air viscosity 1e-4 of the melt in both.  "
        "Cost = CPU seconds per step of the time loop (from the solvers' "
        "ExecutionTime, the first step dropped), one process; CPU rather "
        "than wall seconds because the 2-core machine was shared with the "
        "test suite (wall per step is listed for reference)."
        % (" --quick" if args.quick else "", L_MM, H_MM, nx, ny,
           base["cells"], U_LID, ETA, DT, steps, N_OUTER),
        "",
        "| solver | physics | cells | steps | CPU s/step | "
        "CPU us/(cell step) | wall s/step | vs squeezeFlowFoam bare | "
        "linear-solver iterations a step | models selected |",
        "|---|---|---:|---:|---:|---:|---:|---:|---|---|",
    ]
    for r in rows:
        lines.append("| %s | %s | %d | %d | %.4g | %.3g | %.3g | x%.2f | %s "
                     "| %s |"
                     % (r["app"], r["physics"], r["cells"], r["steps"],
                        r["stepCpu"], 1e6 * r["perCell"], r["stepWall"],
                        r["perCell"] / base["perCell"],
                        " ".join("%s %.0f" % (k, v / r["steps"])
                                 for k, v in sorted(r["iters"].items())),
                        ", ".join(sorted(set(r["selected"])))))
    ratio = base["perCell"] / cif["perCell"]
    lines += [
        "",
        "Ratio squeezeFlowFoam (all extra physics off) / "
        "compressibleInterFoam, time per cell per step: **%.2f** (goal "
        "<= 1.15).  Note: compressibleInterFoam always solves its energy "
        "equation (it cannot be switched off); with its T solver limited "
        "to one iteration a solve (row T1, the energy equation assembled "
        "but hardly solved) the ratio is **%.2f**; squeezeFlowFoam with "
        "`thermal on` against the full compressibleInterFoam: %.2f."
        % (ratio, base["perCell"] / cif1["perCell"],
           rows[3]["perCell"] / cif["perCell"]),
        "",
        "Added cost of each physics alone (time per cell per step, "
        "relative to the bare squeezeFlowFoam): "
        + ", ".join("%s %+.0f %%" % (r["physics"],
                                     100 * (r["perCell"] / base["perCell"]
                                            - 1))
                    for r in rows[3:]) + ".  thermal: energy equation "
        "(PA6GF47 Cp, kappa); crystallisation: Nakamura theta transport "
        "and increment (with the thermal block on the card; `thermal "
        "off`, T constant); fibres: Jeffery + IBOF, A transport and RK4; "
        "Tait: the PA6GF47 two-domain Tait equation of state instead of "
        "rhoConst.  Repeated runs differ by up to about 5 percentage "
        "points per row (shared machine): only the fibre cost (+6 to "
        "+14 %% in three runs) and the Tait saving (-11 to -13 %%: the "
        "compressible pressure equation, diagonally dominant, needs fewer "
        "GAMG iterations, see the iteration column) are above that noise.  "
        "T starts uniform and the wall is adiabatic, so thermal and "
        "crystallisation cost little here (2 T iterations a step); in a "
        "cooling press (nonIsothermal) the T solve costs more.",
    ]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------
# Parallel: stefanFilm refined, 1 and 2 ranks
# ---------------------------------------------------------------------------

DECOMPOSE = """
numberOfSubdomains %d;
method hierarchical;
coeffs { n (%d 1 1); order xyz; }
"""


def stefan_film_case(case, refine, steps, dt):
    """The stefanFilm tutorial, refine x finer in both directions, a fixed
    time step and number of steps."""
    case = pathlib.Path(case)
    shutil.rmtree(case, ignore_errors=True)
    src = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilm"
    shutil.copytree(src / "system", case / "system")
    shutil.copytree(src / "constant", case / "constant")
    shutil.copytree(src / "0.orig", case / "0")
    bmd = case / "system" / "blockMeshDict"
    set_entry(bmd, "nX", 160 * refine)
    set_entry(bmd, "nGap", 16 * refine)
    cd = case / "system" / "controlDict"
    for key, value in [("endTime", "%.12g" % (steps * dt)),
                       ("deltaT", "%g" % dt), ("adjustTimeStep", "no"),
                       ("writeInterval", "%.12g" % (steps * dt)),
                       ("writeFormat", "binary")]:
        set_entry(cd, key, value)
    return case


def last_force(case):
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    return float(d["time"][-1]), float(d["force"][-1])


def bench_parallel(args, work):
    refine = 4 if args.quick else 8
    steps = args.steps or (5 if args.quick else 5)
    dt = 1e-3
    rows = []
    for ranks in (1, 2):
        case = stefan_film_case(work / ("np%d" % ranks), refine, steps, dt)
        if ranks > 1:
            write_foam_dict(case / "system" / "decomposeParDict",
                            DECOMPOSE % (ranks, ranks))
        r = run_timed(case, "squeezeFlowFoam",
                      parallel=ranks if ranks > 1 else 0)
        r["time"], r["force"] = last_force(case)
        r["ranks"] = ranks
        r["outer"] = len(re.findall(r"(?m)^PIMPLE: iteration", r["log"]))
        rows.append(r)
        print("benchmark parallel: %d rank(s) %d cells %d steps %d outer "
              "wall %.1f s (loop %.3g s/step) force %.10g N/m"
              % (ranks, r["cells"], r["steps"], r["outer"], r["wall"],
                 r["stepWall"], r["force"]), flush=True)
        if not args.keep:
            shutil.rmtree(case, ignore_errors=True)
    one, two = rows
    lines = [
        "## Parallel",
        "",
        "`scripts/benchmark parallel%s`: squeezeFlowFoam on the stefanFilm "
        "tutorial refined %d x in both directions (%d x %d = %d cells), "
        "%d steps at a fixed deltaT = %g s (the press closing at 1 mm/s, "
        "residualControl as in the tutorial), on 1 rank and on 2 MPI ranks "
        "(`decomposePar`, `hierarchical (2 1 1)`, `mpirun -np 2 "
        "squeezeFlowFoam -parallel`).  Wall seconds of the solver run "
        "(start-up included) and of the time loop per step (ClockTime, "
        "whole seconds: coarse).  The machine was shared with the test "
        "suite, so the 2-rank figure is a lower bound of the speed-up."
        % (" --quick" if args.quick else "", refine, 160 * refine,
           16 * refine, one["cells"], steps, dt),
        "",
        "| ranks | cells | steps | outer iterations | wall s (solver) | "
        "CPU s (all ranks) | force at t = %g s [N/m] |" % one["time"],
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append("| %d | %d | %d | %d | %.1f | %.1f | %.12g |"
                     % (r["ranks"], r["cells"], r["steps"], r["outer"],
                        r["wall"], r["cpu"], r["force"]))
    lines += [
        "",
        "Speed-up on 2 ranks (solver wall time): **%.2f**; relative "
        "difference of the final press force: **%.2g** (the decomposition "
        "changes the order of the sums and the GAMG agglomeration, so the "
        "results agree to the linear-solver tolerance, not bit for bit).  "
        "%s"
        % (one["wall"] / two["wall"],
           abs(two["force"] - one["force"]) / abs(one["force"]),
           "Every step ran the cap of 100 outer iterations "
           "(residualControl p 1e-6 not reached at this fixed step, 10 "
           "times the tutorial's first step): both runs did the same work."
           if one["outer"] >= 100 * one["steps"] else ""),
        "",
        "On a cluster: the same commands with more ranks: set "
        "`numberOfSubdomains N` and `coeffs { n (N 1 1); }` (or `(Nx Ny 1)`"
        " with Nx Ny = N, split along the plates, never across a 2D "
        "case's empty direction) in `system/decomposeParDict`, run "
        "`blockMesh`, `decomposePar`, `mpirun -np N squeezeFlowFoam "
        "-parallel` (in the batch script, with the site's MPI and the same "
        "OpenFOAM v1912 build and `etc/bashrc` on every node), then "
        "`reconstructPar`.  The tutorials' `./Allrun -parallel` does this "
        "for 2 ranks.  Keep at least about 1e4 cells per rank; the press "
        "force and the monitors are reduced over the ranks.  `scotch` is "
        "a stub in this Debian build (use `hierarchical` or `simple`); "
        "as root, Open MPI needs OMPI_ALLOW_RUN_AS_ROOT=1 and "
        "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 (set by etc/bashrc).",
    ]
    return "\n".join(lines) + "\n"
