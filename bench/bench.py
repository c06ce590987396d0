"""bench/run: speed against error, where the time goes, scaling, peers and memory
of vansDemFoam + libcoupling, regenerating bench/RESULTS.md and bench/results/*.png.

Every number in RESULTS.md comes from the runs of one invocation. The machine is
shared, so absolute times are noisy; ratios are taken between runs of the same
invocation (a few seconds apart), never against stored numbers.
"""
from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from bench import peers, process, report
from bench.process import RunError
from cfddem import diagnostics
from cfddem import ergun as ergun_bed  # the ergunBed lattice, as its test runs it
from cfddem.caselayer import set_entries, set_entry
from cfddem.closures import G, ergun_gradient
from cfddem.fluidbed import evaluate as fluidbed_evaluate
from cfddem.foamcase import copy_case, project_env
from cfddem.settling import schiller_naumann_ode, settling_errors

ROOT = Path(__file__).resolve().parents[1]

# ----------------------------------------------------------------------------
# running a command: wall time and peak RSS of the process tree


def timed(cmd: list[str], cwd: Path, log: str, timeout: float = 900) -> dict:
    """bench.process.timed in the project environment."""
    return process.timed(cmd, cwd, log, ENV, timeout)


def run_solver(case: Path, ranks: int, solver: str = "vansDemFoam") -> dict:
    """blockMesh (+ decomposePar), then the solver, timed alone."""
    (case / "dem/out").mkdir(parents=True, exist_ok=True)
    timed(["blockMesh"], case, "log.blockMesh")
    if ranks > 1:
        timed(["decomposePar", "-force"], case, "log.decomposePar")
        res = timed(["mpirun", "-np", str(ranks), solver, "-parallel"], case, f"log.{solver}")
    else:
        res = timed([solver], case, f"log.{solver}")
    res["log"] = (case / f"log.{solver}").read_text()
    return res


_NUM = r"([-+0-9.eE]+)"


# the timing summary's stage keys -> the names of the log's Timing summary (RESULTS.md's columns)
STAGE_NAMES = {"DEM": "DEM", "locate": "locate", "exchange": "exchange",
               "voidFraction": "void fraction", "forces": "forces", "pairs": "lubrication pairs",
               "checks": "checks", "fluid": "fluid solve"}


def timing_summary(case: Path) -> dict:
    """vansDemFoam's timing summary of a case (postProcessing/coupling/<start>/timing.json,
    rank 0's totals): stage -> seconds, 'loop' (the time loop's wall time), 'throughput'
    (DEM particle-steps/s), 'coupling', and 'smoothing' when the run smoothed."""
    try:
        t = diagnostics.timing(case)
    except FileNotFoundError as e:
        raise RunError(str(e)) from e
    out = {"loop": t["wallTime"], "throughput": t["demThroughput"],
           "coupling": t["coupling"]["seconds"]}
    for key, s in t["stages"].items():
        out[STAGE_NAMES.get(key, key)] = s["seconds"]
    if "smoothing" in t:
        out["smoothing"] = t["smoothing"]["seconds"]
    return out


# ----------------------------------------------------------------------------
# speed against error: settling sphere (prescribedFluid, one-way)

SETTLE = dict(d=1e-3, rho_p=2500.0, rho_f=1000.0, nu=1e-6, W=0.01, H=0.04, t_end=0.15)
SETTLE_BASE = dict(dt=1e-5, spc=20, n=2, model="centre", drag="SchillerNaumann", ranks=1)
_ODE = {}


def settle_ref():
    if "ref" not in _ODE:
        s = SETTLE
        _ODE["ref"] = schiller_naumann_ode(s["d"], s["rho_p"], s["rho_f"], s["nu"], s["t_end"])
    return _ODE["ref"]


def settling_run(work: Path, tag: str, dt, spc, n, model, drag, ranks, bandwidth=None) -> dict:
    """One settling-sphere run; bandwidth [d_p]: the diffusion smoothing's (None: none)."""
    s = SETTLE
    case = copy_case("verification/settlingSphere", work / tag)
    cp = "constant/couplingProperties"
    if bandwidth is not None:
        set_entry(case / cp, "smoothing", f"{{ model diffusion; bandwidth {bandwidth}; }}")
    set_entry(case / cp, "dem/timeStep", dt)
    set_entry(case / cp, "dem/stepsPerCoupling", spc)
    set_entry(case / cp, "dem/variables/printEvery", max(1, round(5e-4 / dt)))
    set_entry(case / cp, "voidFractionModel", model)
    set_entry(case / cp, "forceModels/drag/type", drag)
    bm = case / "system/blockMeshDict"
    bm.write_text(re.sub(r"\(2 2 8\)", f"({n} {n} {4 * n})", bm.read_text()))
    set_entry(case / "system/controlDict", "endTime", s["t_end"])
    set_entry(case / "system/controlDict", "deltaT", dt * spc)
    set_entry(case / "system/controlDict", "writeInterval", s["t_end"])
    res = run_solver(case, ranks)
    data = np.loadtxt(case / "dem/out/particle.txt")
    term, hist = settling_errors(data[:, 0], -data[:, 1], settle_ref())
    ts = timing_summary(case)
    return dict(case="settling", knob=None, dt=dt, spc=spc, cells_per_d=s["d"] * n / s["W"],
                model=model, drag=drag, ranks=ranks, error=hist, terminal_error=term,
                loop=ts["loop"], wall=res["wall"], rss=res["rss"], bandwidth=bandwidth,
                smoothing_s=ts.get("smoothing", 0.0))


def attempt(fn, work, tag, **p) -> dict:
    """One run of a sweep; a failed run is a row too (error inf, the solver's reason)."""
    try:
        return fn(work, tag, **p)
    except RunError as e:
        m = re.search(r"FOAM FATAL ERROR:\s*\n(.*)", str(e))
        why = report.relative((m.group(1) if m else str(e).splitlines()[0])[:160])
        print(f"  {tag} failed: {why}", flush=True)
        return dict(p, case=None, knob=None, error=float("inf"), terminal_error=float("inf"),
                    loop=float("nan"), wall=float("nan"), rss=0, failed=why,
                    stopped_by_solver=m is not None)


def sweep(fn, work: Path, case: str, base: dict, knobs: dict, cells_per_d, **fixed) -> list[dict]:
    """The baseline (which must run), then one knob varied at a time; every row records its
    knob, case and cells per diameter (cells_per_d(parameters))."""
    r = fn(work, f"{case}-base", **base, **fixed)
    r["knob"] = "baseline"
    rows = [r]
    i = 0
    for knob, variants in knobs.items():
        for v in variants:
            i += 1
            p = dict(base, **v)
            r = attempt(fn, work, f"{case}-{i}", **p, **fixed)
            r.update(knob=knob, case=case, cells_per_d=cells_per_d(p))
            rows.append(r)
    return rows


def settling_sweep(work: Path, quick: bool) -> list[dict]:
    b = SETTLE_BASE
    if quick:
        knobs = {
            "DEM time step": [dict(dt=2e-5, spc=10)],
            "coupling interval": [dict(spc=100)],
            "cells per diameter": [dict(n=4)],
            "void fraction model": [dict(model="bigParticle")],
            "drag model": [dict(drag="DiFelice")],
            "ranks": [],
        }
    else:
        knobs = {
            # the coupling interval dt*spc held at 2e-4 s
            "DEM time step": [dict(dt=dt, spc=round(2e-4 / dt)) for dt in (2e-6, 5e-6, 2e-5, 5e-5)],
            "coupling interval": [dict(spc=s) for s in (5, 10, 50, 100, 200)],
            "cells per diameter": [dict(n=n) for n in (1, 4, 5)]
                                  + [dict(n=n, model="bigParticle") for n in (4, 5, 10)],
            "void fraction model": [dict(model="divided"), dict(model="bigParticle")],
            "drag model": [dict(drag=d) for d in ("DiFelice", "Beetstra", "GidaspowErgunWenYu")],
            "ranks": [dict(ranks=2)],
        }
    return sweep(settling_run, work, "settling", b, knobs,
                 lambda p: SETTLE["d"] * p["n"] / SETTLE["W"])


# ----------------------------------------------------------------------------
# speed against error: Ergun fixed bed (frozenParticles)

ERGUN_BASE = dict(nx=4, model="centre", drag="GidaspowErgunWenYu", ranks=1, U=0.01)


def ergun_run(work: Path, tag: str, nx, model, drag, ranks, U) -> dict:
    from foamlib import FoamFieldFile
    e = ergun_bed
    case = copy_case("verification/ergunBed", work / tag)
    nz = 2 * nx
    set_entries(case / "system/blockMeshDict", {"L": e.L, "W": e.W, "nx": nx, "nz": nz})
    set_entry(case / "constant/couplingProperties", "voidFractionModel", model)
    set_entry(case / "constant/couplingProperties", "forceModels/drag/type", drag)
    set_entry(case / "constant/transportProperties", "rho", e.RHO)
    set_entry(case / "constant/transportProperties", "nu", e.NU)
    set_entry(case / "0/U", "boundaryField/inlet/value", f"uniform (0 0 {U / e.EPS!r})")
    set_entry(case / "system/controlDict", "writePrecision", 15)
    res = run_solver(case, ranks)
    if ranks > 1:
        timed(["reconstructPar", "-latestTime"], case, "log.reconstructPar")
    p = np.asarray(FoamFieldFile(case / "0.03/p").internal_field, float)
    pz = p.reshape(nz, nx * nx).mean(axis=1)
    z = (np.arange(nz) + 0.5) * e.L / nz
    dp_sim = -np.polyfit(z, pz, 1)[0] * e.RHO * e.L
    dp_ref = ergun_gradient(U, e.EPS, e.D, e.RHO, e.NU) * e.L
    ts = timing_summary(case)
    return dict(case="ergun", knob=None, dt=None, spc=None, cells_per_d=e.D * nx / e.W,
                model=model, drag=drag, ranks=ranks, error=abs(dp_sim - dp_ref) / dp_ref,
                dp_sim=dp_sim, dp_ref=dp_ref, loop=ts["loop"], wall=res["wall"], rss=res["rss"])


def ergun_sweep(work: Path, quick: bool) -> list[dict]:
    b = ERGUN_BASE
    if quick:
        knobs = {"cells per diameter": [dict(nx=8)], "void fraction model": [dict(model="divided")],
                 "drag model": [dict(drag="Beetstra")], "ranks": []}
    else:
        knobs = {
            "cells per diameter": [dict(nx=2), dict(nx=8), dict(nx=8, model="bigParticle"),
                                   dict(nx=16, model="bigParticle")],
            "void fraction model": [dict(model="divided"), dict(model="bigParticle"),
                                    dict(nx=8, model="divided")],
            "drag model": [dict(drag="Beetstra"), dict(drag="DiFelice")],
            "ranks": [dict(ranks=2)],
        }
    return sweep(ergun_run, work, "ergun", b, knobs,
                 lambda p: ergun_bed.D * p["nx"] / ergun_bed.W)


# ----------------------------------------------------------------------------
# speed against error: liquid-fluidized bed (coupled), cases/verification/fluidizedBed

FB = dict(n=2025, d=1e-3, rho_p=2500.0, rho_f=1000.0, nu=1e-6, width=0.01, length=0.06,
          U=0.03)
FB_BASE = dict(dt=1e-5, spc=10, nx=5, model="divided", drag="DiFelice", ranks=1)


def fluidbed_case(work: Path, tag: str, dt, spc, nx, model, drag, t_end, W=0.01, L=0.06,
                  zhi=None) -> Path:
    case = copy_case("verification/fluidizedBed", work / tag)
    cp = "constant/couplingProperties"
    nz = round(nx * L / W)
    set_entries(case / "system/blockMeshDict", {"W": W, "L": L, "nx": nx, "nz": nz})
    set_entry(case / cp, "dem/timeStep", dt)
    set_entry(case / cp, "dem/stepsPerCoupling", spc)
    set_entry(case / cp, "dem/variables/bedEvery", max(1, round(1e-3 / dt)))
    if zhi is not None:
        set_entry(case / cp, "dem/variables/zhi", zhi)
    set_entry(case / cp, "voidFractionModel", model)
    set_entry(case / cp, "forceModels/drag", f"{{ type {drag}; }}")
    set_entry(case / "system/controlDict", "deltaT", dt * spc)
    set_entry(case / "system/controlDict", "endTime", t_end)
    set_entry(case / "system/controlDict", "writeInterval", t_end)
    return case


def fluidbed_run(work: Path, tag: str, dt, spc, nx, model, drag, ranks, t_end=0.4,
                 t_from=0.15) -> dict:
    case = fluidbed_case(work, tag, dt, spc, nx, model, drag, t_end)
    res = run_solver(case, ranks)
    r = fluidbed_evaluate(case, t_from=t_from, dt_dem=dt, **FB)
    ts = timing_summary(case)
    return dict(case="fluidbed", knob=None, dt=dt, spc=spc, cells_per_d=FB["d"] * nx / FB["width"],
                model=model, drag=drag, ranks=ranks, error=r["dp_error"], dp_fr=r["dp_fr"],
                dp_theory=r["dp_theory"], dp_sem=r["dp_sem"], eps_bed=r["eps_bed"],
                eps_rz=r["eps_rz"], eps_error=r["eps_error"], t_end=t_end,
                particle_steps=FB["n"] * round(t_end / dt), loop=ts["loop"], wall=res["wall"],
                rss=res["rss"])


def fluidbed_sweep(work: Path, quick: bool) -> list[dict]:
    b = FB_BASE
    t = dict(t_end=0.1, t_from=0.05) if quick else {}
    if quick:
        knobs = {"coupling interval": [dict(spc=50)], "drag model": [dict(drag="GidaspowErgunWenYu")]}
    else:
        knobs = {
            "DEM time step": [dict(dt=5e-6, spc=20), dict(dt=2e-5, spc=5)],
            "coupling interval": [dict(spc=s) for s in (25, 50, 100)],
            "cells per diameter": [dict(nx=4), dict(nx=10)],
            "void fraction model": [dict(model="centre"), dict(model="bigParticle", nx=10)],
            "drag model": [dict(drag=d) for d in ("GidaspowErgunWenYu", "Beetstra")],
            "ranks": [dict(ranks=2)],
        }
    return sweep(fluidbed_run, work, "fluidbed", b, knobs,
                 lambda p: FB["d"] * p["nx"] / FB["width"], **t)


def fluidbed_stages(work: Path, quick: bool) -> list[dict]:
    """The 20k-bead fluidized bed (2 x 2 x 12 cm, 18 x 18 x 62 lattice) at several coupling
    intervals: where the time goes in a bed whose particles move."""
    W, L, nx = (0.01, 0.06, 5) if quick else (0.02, 0.12, 10)
    zhi = 0.02675 if quick else 0.0657
    t_end = 0.01 if quick else 0.05
    rows = []
    for spc in ((10, 50) if quick else (10, 25, 50, 100)):
        tag = f"fb-stages-{spc}"
        case = fluidbed_case(work, tag, 1e-5, spc, nx, "divided", FB_BASE["drag"], t_end,
                             W=W, L=L, zhi=zhi)
        res = run_solver(case, 1)
        ts = timing_summary(case)
        steps = diagnostics.table(case)
        n = steps["particles"]
        rows.append(dict(spc=spc, dt=1e-5, particles=int(n[-1]), cells=nx * nx * round(nx * L / W),
                         steps=round(t_end / 1e-5), timing=ts, wall=res["wall"], rss=res["rss"],
                         reused=sum(steps["reused"]) / max(sum(n), 1)))
    return rows


def chute_stages(work: Path, quick: bool) -> dict:
    """cases/chuteSlurry's small preset, shortened (the inflow has filled part of the chute
    by then): the stage shares of the coupled chute scene."""
    t_end = 0.05 if quick else 0.5
    case = copy_case("chuteSlurry", work)
    preset = case / "presets" / "small"
    text = re.sub(r"(?m)^(\s*endTime\s+)[^;]*;", rf"\g<1>{t_end};", preset.read_text())
    text = re.sub(r"(?m)^(\s*writeInterval\s+)[^;]*;", rf"\g<1>{t_end};", text, count=1)
    preset.write_text(text)
    res = timed(["./Allrun", "small"], case, "log.Allrun", timeout=1800)
    log = (case / "log.vansDemFoam").read_text()
    steps = diagnostics.table(case)
    n = steps["particles"]
    spc = int(re.search(r"= (\d+) DEM steps of", log).group(1))
    return dict(t_end=t_end, particles=int(n[-1]) if len(n) else 0, spc=spc,
                timing=timing_summary(case), wall=res["wall"],
                reused=sum(steps["reused"]) / max(sum(n), 1))


# the chute's walls: the same dry chute and inflow with its walls as they were (every wall an STL
# face, the input of BEFORE_WALLS) and as they are (planes as primitive walls), then with the
# paper's particle contraction walls and a particle floor: the DEM's cost per simulated second
BEFORE_WALLS = "7ef9974"     # the last commit whose chute input had only STL walls
CHUTE_WALL_VARIANTS = [
    ("STL walls (before)", "before", 0, 0),
    ("primitive planes + STL contraction", "now", 0, 0),
    ("primitive planes + particle contraction walls", "now", 1, 0),
    ("+ particle floor (d_p/2)", "now", 1, 1),
]


def chute_walls(work: Path, quick: bool) -> list[dict]:
    """cases/chuteDry's small preset, serial, shortened; each variant twice, alternated (the
    fastest of each kept: a load spike only slows a run)."""
    t_end = 0.05 if quick else 0.3
    old = subprocess.run(["git", "-C", str(ROOT), "show",
                          f"{BEFORE_WALLS}:cases/chuteShared/in.liggghts"],
                         capture_output=True, text=True)
    # a clone without that history (shallow) measures the rest against the primitive planes
    variants = [v for v in CHUTE_WALL_VARIANTS if v[1] != "before" or old.returncode == 0]
    best: dict[str, dict] = {}
    for rep in range(1 if quick else 2):
        for label, which, walls, floor in variants:
            case = copy_case("chuteDry", work / f"walls-{which}-{walls}{floor}-{rep}")
            preset = case / "presets" / "small"
            text = re.sub(r"(?m)^(\s*endTime\s+)[^;]*;", rf"\g<1>{t_end};", preset.read_text())
            text = re.sub(r"(?m)^(\s*writeInterval\s+)[^;]*;", rf"\g<1>{t_end};", text, count=1)
            text = text.replace("dumpEvery 1000;",
                                f"dumpEvery 1000; wallParticles {walls}; floorParticles {floor};")
            preset.write_text(text)
            if which == "before":
                (case / "dem").mkdir(exist_ok=True)
                (case / "dem/in.before.liggghts").write_text(old.stdout)
                cp = case / "constant/couplingProperties"
                cp.write_text(re.sub(r'input\s+"[^"]*";', 'input "dem/in.before.liggghts";',
                                     cp.read_text()))
            res = timed(["./Allrun", "small"], case, "log.Allrun", timeout=1800)
            ts = timing_summary(case)
            beads = len(np.loadtxt(sorted((case / "dem/out").glob("dump.*.liggghts"),
                                          key=lambda f: int(f.name.split(".")[1]))[-1],
                                   skiprows=9, ndmin=2))
            atoms = int(diagnostics.table(case)["demAtoms"][-1])
            row = dict(variant=label, t_end=t_end, dem_s=ts["DEM"], loop_s=ts["loop"],
                       beads=beads, atoms=atoms, wall=res["wall"])
            if label not in best or row["dem_s"] < best[label]["dem_s"]:
                best[label] = row
    rows = [best[label] for label, *_ in variants]
    for r in rows:
        r["dem_per_simulated_s"] = r["dem_s"] / t_end
        r["ratio_to_before"] = r["dem_s"] / rows[0]["dem_s"]
        r["baseline"] = rows[0]["variant"]
    return rows


# ----------------------------------------------------------------------------
# the chute's cost levers (the wet chute's pressure solver, the DEM's neighbour skin): the
# small preset filled once in this invocation, then every variant continued from that one
# checkpoint by the solver alone, the variants alternated (A B C A B C) so that a load change
# hits all of them; the rows compare only with each other

CHUTE_DT = 2.5e-5            # the chutes' DEM time step (couplingProperties dem/timeStep)


def chute_filled(work: Path, scene: str, t_fill: float) -> Path:
    """cases/<scene>'s small preset run serially to t_fill (written there with its DEM
    checkpoint; the stream has reached the outlet by 1 s)."""
    case = copy_case(scene, work / f"{scene}-fill")
    preset = case / "presets" / "small"
    text = re.sub(r"(?m)^(\s*endTime\s+)[^;]*;", rf"\g<1>{t_fill};", preset.read_text())
    text = re.sub(r"(?m)^(\s*writeInterval\s+)[^;]*;", rf"\g<1>{t_fill};", text, count=1)
    preset.write_text(text)
    timed(["./Allrun", "small"], case, "log.Allrun", timeout=1800)
    return case


def chute_continued(filled: Path, dest: Path, t_end: float, edit) -> tuple[Path, dict]:
    """A copy of the filled chute continued from its checkpoint to t_end by the solver alone
    (no post-processing, no write); edit(case) makes the variant."""
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(filled, dest, symlinks=True)
    for f in ["log.vansDemFoam", "log.liggghts", "log.liggghts.full", "postProcessing"]:
        p = dest / f
        shutil.rmtree(p) if p.is_dir() else p.unlink(missing_ok=True)
    shutil.rmtree(dest / "dem/out", ignore_errors=True)
    (dest / "dem/out").mkdir()
    set_entries(dest / "system/controlDict", {"endTime": t_end, "writeInterval": 100})
    # a bead that crossed the outlet face in the checkpoint's last step is counted there but
    # deleted only at the next neighbour-list rebuild, which the restart does not know of:
    # it then flows out of the fluid mesh (LIGGGHTS loses it at the box, lost ignore)
    set_entry(dest / "constant/couplingProperties", "ignoreOutsideParticles", "true")
    edit(dest)
    res = timed(["vansDemFoam"], dest, "log.vansDemFoam", timeout=900)
    res["log"] = (dest / "log.vansDemFoam").read_text()
    return dest, res


def chute_length(case: Path) -> float:
    """The chute's length [m] (the mesh generator's parameters)."""
    geo = json.loads((case / "dem/mesh/geometry.json").read_text())
    return float(geo["parameters"]["length"])


def chute_profile(case: Path, length: float, bins: int = 8) -> dict:
    """The beads of the continued run's dumps pooled by z bin: mean count per dump (the
    hold-up) and mean downstream velocity per bin."""
    from cfddem.dump import iter_dump
    edges = np.linspace(0.0, length, bins + 1)
    n, u, frames = np.zeros(bins), np.zeros(bins), 0
    for fr in iter_dump(str(case / "dem/out/dump.*.liggghts"), dt=CHUTE_DT):
        k = np.clip(np.digitize(fr["z"], edges) - 1, 0, bins - 1)
        n += np.bincount(k, minlength=bins)
        u += np.bincount(k, weights=fr["vz"], minlength=bins)
        frames += 1
    return dict(frames=frames, count=(n / max(frames, 1)).tolist(),
                u=(u / np.maximum(n, 1)).tolist())


def profile_change(p: dict, ref: dict) -> dict:
    """The largest relative change of the hold-up and of the velocity over the z bins."""
    c, c0 = np.array(p["count"]), np.array(ref["count"])
    u, u0 = np.array(p["u"]), np.array(ref["u"])
    ok = c0 > 10
    return dict(count=float(np.max(np.abs(c[ok] - c0[ok]) / c0[ok])) if ok.any() else 0.0,
                u=float(np.max(np.abs(u[ok] - u0[ok]) / np.abs(u0[ok]))) if ok.any() else 0.0)


def outflow_rate(case: Path, t0: float, t1: float) -> float:
    """Solid mass rate out of the chute [kg/s] over the continued run: the outlet fix's
    cumulative mass (thermo column f_out[1]) at its first and last thermo line."""
    rows = [line.split() for line in (case / "log.liggghts").read_text().splitlines()]
    rows = [r for r in rows if len(r) == 4 and r[0].isdigit()]
    if len(rows) < 2:
        return float("nan")
    (s0, m0), (s1, m1) = [(int(r[0]), float(r[2])) for r in (rows[0], rows[-1])]
    return (m1 - m0) / ((s1 - s0) * CHUTE_DT) if s1 > s0 else float("nan")


# the wet chute's pressure solve: PCG/DIC at the case's tolerance (the baseline), GAMG at the
# same tolerance, and a looser absolute tolerance on each (relTol 0 throughout)
P_SOLVERS = [
    ("PCG DIC", "solver PCG; preconditioner DIC;"),
    ("GAMG GaussSeidel", "solver GAMG; smoother GaussSeidel;"),
    ("GAMG DICGaussSeidel", "solver GAMG; smoother DICGaussSeidel;"),
]
P_TOLERANCES = (1e-10, 1e-8)
PRESSURE_FILL, PRESSURE_END = 1.0, 1.15


def _set_p_solver(case: Path, body: str, tol: float) -> None:
    f = case / "system/fvSolution"
    text = f.read_text()
    new, n = re.subn(r'("p\|pFinal"\s*\{)[^}]*\}',
                     rf"\g<1> {body} tolerance {tol:g}; relTol 0; }}", text)
    if n != 1:
        raise RunError(f"{f}: no \"p|pFinal\" solver block to replace")
    f.write_text(new)


def chute_pressure(work: Path, quick: bool) -> list[dict]:
    """cases/chuteSlurry's small preset, serial, filled to 1 s, then 0.15 s (150 fluid steps)
    per variant of the pressure solver, each variant twice, alternated: the fluid stage time
    (rank 0's timing summary), the iterations per p solve, the continuity error and the
    result against the first baseline run (the hold-up and u along z, the outflow)."""
    t_fill, t_end = (0.2, 0.25) if quick else (PRESSURE_FILL, PRESSURE_END)
    filled = chute_filled(work, "chuteSlurry", t_fill)
    length = chute_length(filled)
    variants = [(f"{name}, tol {tol:g}", body, tol) for tol in P_TOLERANCES
                for name, body in P_SOLVERS]
    if quick:
        variants = variants[:2]
    rows = []
    for rep in range(1 if quick else 2):
        for label, body, tol in variants:
            case, res = chute_continued(
                filled, work / f"pressure-{len(rows)}", t_end,
                lambda c, b=body, t=tol: _set_p_solver(c, b, t))
            log = res["log"]
            iters = [int(x) for x in re.findall(r"Solving for p,.*No Iterations (\d+)", log)]
            cont = [abs(float(x)) for x in
                    re.findall(r"continuity errors : sum local = " + _NUM, log)]
            ts = timing_summary(case)
            steps = diagnostics.table(case)
            rows.append(dict(
                variant=label, rep=rep + 1, t_fill=t_fill, t_end=t_end,
                fluid_s=ts["fluid solve"], loop_s=ts["loop"], dem_s=ts["DEM"],
                p_solves=len(iters), iterations=float(np.mean(iters)) if iters else 0.0,
                continuity=float(np.max(cont)) if cont else float("nan"),
                volume_error=float(np.max(np.abs(steps["volumeError"]))),
                momentum_error=float(np.max(np.abs(steps["momentumError"]))),
                **_continued_result(case, res, steps, t_fill, t_end, length)))
            shutil.rmtree(case / "dem/out", ignore_errors=True)
    return _against_first(rows)


def _continued_result(case: Path, res: dict, steps, t_fill, t_end, length) -> dict:
    """What every continued chute variant reports beside its own columns."""
    return dict(particles=int(steps["particles"][-1]), wall=res["wall"], cpu=res["cpu"],
                outflow=outflow_rate(case, t_fill, t_end), profile=chute_profile(case, length))


def _against_first(rows: list[dict]) -> list[dict]:
    """Each variant's result against the first run's (the reference)."""
    ref = rows[0]
    for r in rows:
        r.update(baseline=ref["variant"], change=profile_change(r["profile"], ref["profile"]))
    return rows


# the DEM's neighbour skin (dem.variables neighborSkin, in d_p)
SKINS = (0.3, 0.2, 0.5, 0.8)      # the earlier default first: the reference of the result
SKIN_FILL, SKIN_END = 1.0, 1.4
SKIN_REPS = 3                # the skins' differences are ~10 %, as large as the load's drift
SKIN_STATS_EVERY = 2000      # DEM steps between the neighbour-list statistics

# read every SKIN_STATS_EVERY steps (libcoupling's periodic input): a zero-step run without
# LIGGGHTS's set-up prints the neighbour-list builds since the last set-up (which libcoupling
# makes right after it), so the prints after the marker sum to the run's builds up to the
# last marker (the set-up itself adds one build per SKIN_STATS_EVERY steps, in every variant)
SKIN_STATS = 'print "bench neighbour statistics at step $(step)"\nrun 0 pre no post yes\n'


def _skin_variant(case: Path, skin: float) -> None:
    set_entry(case / "constant/couplingProperties", "dem/variables/neighborSkin", skin)
    shared = ROOT / "cases/chuteShared"
    (case / "dem/neighbourStats.liggghts").write_text(SKIN_STATS)
    text = (shared / "in.liggghts").read_text().replace("${inputDir}", str(shared))
    text += (f"\nvariable        periodicEvery equal {SKIN_STATS_EVERY}\n"
             f"variable        periodicInput string {case / 'dem/neighbourStats.liggghts'}\n")
    (case / "dem/in.bench.liggghts").write_text(text)
    cp = case / "constant/couplingProperties"
    cp.write_text(re.sub(r'input\s+"[^"]*";', 'input "dem/in.bench.liggghts";', cp.read_text()))


def chute_skin(work: Path, quick: bool) -> list[dict]:
    """cases/chuteDry's small preset, serial, filled to 1 s (the stream through the
    contraction and out), then 0.4 s (16,000 DEM steps) per neighbour skin, each SKIN_REPS
    times, alternated: the DEM stage time, the neighbour-list builds and dangerous builds (LIGGGHTS's
    own counts), and the result against the first run of the current skin."""
    t_fill, t_end = (0.2, 0.25) if quick else (SKIN_FILL, SKIN_END)
    filled = chute_filled(work, "chuteDry", t_fill)
    length = chute_length(filled)
    rows = []
    for rep in range(1 if quick else SKIN_REPS):
        for skin in (SKINS[::2] if quick else SKINS):
            case, res = chute_continued(filled, work / f"skin-{len(rows)}", t_end,
                                        lambda c, s=skin: _skin_variant(c, s))
            start = round(t_fill / CHUTE_DT)
            stats = re.findall(r"bench neighbour statistics at step (\d+)\n(?:.*\n)*?"
                               r"Neighbor list builds = (\d+)\nDangerous builds = (\d+)",
                               (case / "log.liggghts").read_text())
            stats = [(int(s), int(b), int(d)) for s, b, d in stats if int(s) > start]
            if not stats:
                raise RunError(f"{case}/log.liggghts: no neighbour statistics after step {start}")
            counted = stats[-1][0] - start
            builds, danger = [s[1] for s in stats], [s[2] for s in stats]
            ts = timing_summary(case)
            steps = diagnostics.table(case)
            nsteps = round((t_end - t_fill) / CHUTE_DT)
            rows.append(dict(
                variant=f"skin {skin:g} d_p", skin=skin, rep=rep + 1, t_fill=t_fill,
                t_end=t_end, dem_s=ts["DEM"], loop_s=ts["loop"], steps=nsteps,
                counted_steps=counted, builds=sum(builds), dangerous=sum(danger),
                steps_per_build=counted / max(sum(builds), 1),
                **_continued_result(case, res, steps, t_fill, t_end, length)))
            shutil.rmtree(case / "dem/out", ignore_errors=True)
    return _against_first(rows)


def model_levels(work: Path, quick: bool) -> list[dict]:
    """The chute's model hierarchy on the dry Fig. 4 set-up, timed in this invocation: the
    inviscid theory and the shallow model with the friction calibrated in
    cases/shallowCalibration (side walls frictionless and with the beads' mu), each against
    the committed DEM run (cases/chuteDry/results/fig4; its cost is that run's, not this
    invocation's) by cfddem.modelerror."""
    calib = ROOT / "cases/shallowCalibration/results/shallowProperties"
    dem = ROOT / "cases/chuteDry/results/fig4/dry-profiles.csv"
    prov = json.loads((ROOT / "cases/chuteDry/results/fig4/dry-summary.json").read_text())
    prov = prov["provenance"]
    out = work / "model_levels"
    out.mkdir(parents=True, exist_ok=True)
    models = []
    for wall in ("0", "0.344"):
        folder = out / f"shallow-wallmu{wall}"
        timed([sys.executable, "-m", "cfddem.shallow", "--preset", "chute-wet", "--friction",
               "pouliquen", "--constants", str(calib), "--alpha-in",
               str(prov["inflow"]["alpha_in"]), "--wall-mu", wall, "--no-plot", "--out",
               str(folder)], ROOT, str(out / f"log.shallow{wall}"))
        models += ["--model", f"shallow, calibrated, mu_w {wall}={folder}"]
    table = out / "modelerror.csv"
    timed([sys.executable, "-m", "cfddem.modelerror", "--dem", str(dem), "--dem-cost",
           str(prov["ranks"] * prov["wall_time_s"]), "--dem-note",
           f"{prov['ranks']} ranks x {prov['wall_time_s']:.0f} s wall (committed run)",
           "--ratio", "0.417", *models, "--out", str(table)], ROOT, str(out / "log.modelerror"))
    import csv
    with table.open() as f:
        return list(csv.DictReader(f))


# cells across the 1 cm column (cells per diameter n/10) and the void-fraction model there:
# centre below one cell per diameter, bigParticle (the cells within d/2 share it) from one
SMOOTHING_MESHES = [(5, "centre"), (10, "bigParticle"), (20, "bigParticle")]
SMOOTHING_BANDWIDTH = 3.0


def smoothing_sweep(work: Path, quick: bool) -> list[dict]:
    """The settling sphere's error against cells per diameter, with the kernels alone and with
    the diffusion smoothing (bandwidth 3 d_p), each pair alternated in this invocation so that
    the cost ratio is taken between neighbouring runs."""
    meshes = SMOOTHING_MESHES[:1] if quick else SMOOTHING_MESHES
    rows = []
    for n, model in meshes:
        for bw in (None, SMOOTHING_BANDWIDTH):
            tag = f"smoothing-{n}-{'off' if bw is None else bw}"
            p = dict(SETTLE_BASE, n=n, model=model, bandwidth=bw)
            r = attempt(settling_run, work, tag, **p)
            r.update(case="settling", knob="smoothing", cells_per_d=SETTLE["d"] * n / SETTLE["W"],
                     bandwidth=bw)
            rows.append(r)
    return rows


# ----------------------------------------------------------------------------
# the bed: a packed lattice of beads at rest in a closed box of water (coupled),
# built from cases/smokeBox; the timing, scaling, memory and standalone cases

BED_D, BED_S = 1e-3, 1.0005e-3          # bead diameter; lattice spacing (touching)
BED_DT = 2e-6
# water: spc 50 and 100 pass the solver's response-time check (Ergun at rest: Ksl ~ 1e2 1/s,
# response time ~7e-3 s)
BED_RHO_F, BED_NU_F = 1000.0, 1e-6

INSERT = """# bench: a simple-cubic lattice of nLayers layers of touching beads on the floor
lattice         sc ${s} origin 0.5 0.5 0.5
region          bed block ${mesh_xmin} ${mesh_xmax} ${mesh_ymin} ${mesh_ymax} ${mesh_zmin} $(v_mesh_zmin+v_nLayers*v_s) units box
create_atoms    1 region bed units box
set             group all diameter ${dp} density ${rhop}
"""  # noqa: E501 (a LIGGGHTS input: one command a line)


def bed_geometry(nlat: int, layers: int, cell_d: float):
    W = nlat * BED_S
    H = 2 * layers * BED_S
    nx = max(1, round(W / (cell_d * BED_D)))
    nz = max(1, round(H / (cell_d * BED_D)))
    return W, H, nx, nz


def bed_variables(nlat, layers, cell_d, spc, procs=(1, 1, 1)) -> dict:
    W, H, nx, nz = bed_geometry(nlat, layers, cell_d)
    return {"dt_dem": repr(BED_DT), "couple_every": str(spc), "rho_f": repr(BED_RHO_F),
            "nu_f": repr(BED_NU_F),
            "g_mag": repr(G), "g_x": "0", "g_y": "0", "g_z": "-1",
            "mesh_xmin": "0", "mesh_ymin": "0", "mesh_zmin": "0",
            "mesh_xmax": repr(W), "mesh_ymax": repr(W), "mesh_zmax": repr(H),
            "procs_x": str(procs[0]), "procs_y": str(procs[1]), "procs_z": str(procs[2]),
            "dp": repr(BED_D), "rhop": "2500", "nParticles": "0", "dumpEvery": "100000000",
            "s": repr(BED_S), "nLayers": str(layers), "restart": "0", "restartFile": "none"}


def bed_case(work: Path, tag: str, nlat, layers, cell_d, spc, model, ncoupl) -> Path:
    case = copy_case("smokeBox", work / tag)
    W, H, nx, nz = bed_geometry(nlat, layers, cell_d)
    (case / "system/blockMeshDict").write_text(f"""FoamFile {{ version 2.0; format ascii; class dictionary; object blockMeshDict; }}
vertices ( (0 0 0) ({W!r} 0 0) ({W!r} {W!r} 0) (0 {W!r} 0) (0 0 {H!r}) ({W!r} 0 {H!r}) ({W!r} {W!r} {H!r}) (0 {W!r} {H!r}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {nx} {nz}) simpleGrading (1 1 1) );
boundary ( walls {{ type wall; faces ( (0 3 2 1) (4 5 6 7) (0 4 7 3) (2 6 5 1) (1 5 4 0) (3 7 6 2) ); }} );
""")  # noqa: E501 (a blockMeshDict: one entry a line)
    (case / "dem/insert.liggghts").write_text(INSERT)
    # the bed's void fraction as the initial field (the solver reads 0/voidfraction
    # if present), so the fluid does not have to be displaced by the bed appearing:
    # eps of the lattice times the share of each cell layer inside the bed
    eps_bed = 1 - math.pi * BED_D**3 / (6 * BED_S**3)
    dz, top = H / nz, layers * BED_S
    share = np.clip((top - np.arange(nz) * dz) / dz, 0, 1)
    eps_z = 1 - (1 - eps_bed) * share
    vals = "\n".join(repr(float(e)) for e in np.repeat(eps_z, nx * nx))
    (case / "0/voidfraction").write_text(
        "FoamFile { version 2.0; format ascii; class volScalarField; object voidfraction; }\n"
        "dimensions [0 0 0 0 0 0 0];\n"
        f"internalField nonuniform List<scalar> {nx * nx * nz}\n(\n{vals}\n);\n"
        "boundaryField { walls { type zeroGradient; } }\n")
    cp = "constant/couplingProperties"
    v = bed_variables(nlat, layers, cell_d, spc)
    set_entry(case / cp, "dem/variables", "{ " + " ".join(
        f"{k} {v[k]};" for k in ("dp", "rhop", "nParticles", "dumpEvery", "s", "nLayers")) + " }")
    set_entry(case / cp, "dem/timeStep", BED_DT)
    set_entry(case / "constant/transportProperties", "rho", BED_RHO_F)
    set_entry(case / "constant/transportProperties", "nu", BED_NU_F)
    set_entry(case / cp, "dem/stepsPerCoupling", spc)
    set_entry(case / cp, "voidFractionModel", model)
    set_entry(case / "system/controlDict", "deltaT", BED_DT * spc)
    set_entry(case / "system/controlDict", "endTime", BED_DT * spc * ncoupl)
    set_entry(case / "system/controlDict", "writeInterval", 100000)
    set_entry(case / "system/decomposeParDict", "coeffs/n", "(2 1 1)")
    return case


_BED_CACHE: dict = {}


def bed_run(work: Path, nlat, layers=10, cell_d=2.0, spc=50, model="divided", ncoupl=20,
            ranks=1, repeat=0) -> dict:
    key = (nlat, layers, cell_d, spc, model, ncoupl, ranks, repeat)
    if key in _BED_CACHE:
        return _BED_CACHE[key]
    tag = f"bed-{nlat}-{layers}-{cell_d}-{spc}-{model}-{ncoupl}-np{ranks}-r{repeat}"
    case = bed_case(work, tag, nlat, layers, cell_d, spc, model, ncoupl)
    res = run_solver(case, ranks)
    ts = timing_summary(case)
    W, H, nx, nz = bed_geometry(nlat, layers, cell_d)
    natoms = int(diagnostics.table(case)["demAtoms"][-1])
    out = dict(nlat=nlat, layers=layers, cell_d=cell_d, spc=spc, model=model, ncoupl=ncoupl,
               ranks=ranks, particles=natoms, cells=nx * nx * nz, steps=spc * ncoupl,
               # relative: no machine paths in results
               wall=res["wall"], rss=res["rss"], timing=ts, case=f"{case.parent.name}/{case.name}")
    _BED_CACHE[key] = out
    return out


def liggghts_alone(work: Path, nlat, layers=10, cell_d=2.0, spc=50, ncoupl=20,
                   segmented=False, repeat=0, ranks=1) -> dict:
    """The bed's LIGGGHTS input run by LIGGGHTS alone, with the variables libcoupling
    defines: one `run N` (or, segmented, ncoupl x `run spc` as the coupled run does);
    on `ranks` ranks cut along x as the coupled bed is (processors ranks 1 1)."""
    tag = (f"alone-{nlat}-{layers}-{cell_d}-{spc}-{ncoupl}-{'seg' if segmented else 'one'}"
           f"-np{ranks}-r{repeat}")
    if tag in _BED_CACHE:
        return _BED_CACHE[tag]
    case = copy_case("smokeBox", work / tag)
    (case / "dem/insert.liggghts").write_text(INSERT)
    (case / "dem/out").mkdir(parents=True, exist_ok=True)
    runs = (f"run {spc}\n" * ncoupl) if segmented else f"run {spc * ncoupl}\n"
    (case / "in.alone").write_text("include dem/in.liggghts\n" + runs)
    args = ["liggghts", "-in", "in.alone", "-log", "log.alone", "-screen", "screen.alone"]
    if ranks > 1:
        args = ["mpirun", "-np", str(ranks)] + args
    for k, v in bed_variables(nlat, layers, cell_d, spc, procs=(ranks, 1, 1)).items():
        args += ["-var", k, v]
    res = timed(args, case, "out.alone")
    log = (case / "log.alone").read_text()
    loops = re.findall(r"Loop time of " + _NUM + r" on \d+ procs for (\d+) steps with (\d+) atoms", log)
    loop = sum(float(row[0]) for row in loops)
    steps = sum(int(row[1]) for row in loops)
    atoms = int(loops[-1][2])
    out = dict(loop=loop, steps=steps, atoms=atoms, throughput=steps * atoms / loop,
               wall=res["wall"], rss=res["rss"])
    _BED_CACHE[tag] = out
    return out


# ----------------------------------------------------------------------------
# peers on the settling sphere


def peer_run(work: Path, solver: str) -> dict:
    s = SETTLE
    case = work / f"peer-{solver}"
    shutil.rmtree(case, ignore_errors=True)
    peers.write_settling_case(case, solver, s["d"], s["rho_p"], s["rho_f"], s["nu"], s["W"],
                              s["H"], 2, s["t_end"], 2e-4, 0.005)
    if solver == "MPPICFoam":
        # MPPICFoam applies the drag only with a two-way coupled cloud (tried: one-way
        # it falls freely); one bead in 1.25e-7 m^3 cells barely moves the water
        p = case / "constant/kinematicCloudProperties"
        p.write_text(p.read_text().replace("coupled         false", "coupled         true"))
    timed(["blockMesh"], case, "log.blockMesh")
    res = timed([solver], case, f"log.{solver}")
    t, v = peers.parcel_history(case)
    term, hist = settling_errors(t, v, settle_ref())
    log = (case / f"log.{solver}").read_text()
    exe = [float(x) for x in re.findall(r"ExecutionTime = " + _NUM, log)]
    return dict(solver=solver, error=hist, terminal_error=term, wall=res["wall"],
                loop=exe[-1] if exe else float("nan"), rss=res["rss"], samples=len(t))


def peers_bed(work: Path, quick: bool) -> dict:
    """DPMFoam (pairCollision, ErgunWenYuDrag, two-way) and vansDemFoam (GidaspowErgunWenYu,
    the same closure) on the same fluidized bed, same simulated time, serial."""
    t_end = 0.02 if quick else 0.25       # DPMFoam: ~20 CPU minutes per simulated second here
    dpm = peers.run_dpmfoam_bed(work, t_end=t_end, quick=quick)
    dpm.pop("history", None)
    dpm.pop("dp_history", None)
    p = dict(FB_BASE, drag="GidaspowErgunWenYu")
    ours = fluidbed_run(work, "fluidbed-peer", **p, t_end=t_end, t_from=t_end / 2)
    return dict(ours=ours, dpmfoam=dpm, t_end=t_end)


# ----------------------------------------------------------------------------


def machine_info() -> dict:
    model = "unknown"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            model = line.split(":", 1)[1].strip()
            break
    def out(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, env=ENV, cwd=ROOT,
                                  timeout=30).stdout.strip()
        except Exception:
            return ""
    commit = out(["git", "rev-parse", "--short", "HEAD"])
    dirty = out(["git", "status", "--porcelain", "--untracked-files=no"])
    lig = re.search(r"LIGGGHTS \(Version ([^)]*)\)", out(["bash", "-c", "echo | liggghts -log none"]))
    load = os.getloadavg()
    return dict(nproc=os.cpu_count(), cpu=model, date=datetime.datetime.now().astimezone()
                .strftime("%Y-%m-%d %H:%M %Z"), commit=commit + (" (+ local changes)" if dirty else ""),
                openfoam=ENV.get("WM_PROJECT_VERSION", "?"),
                liggghts=lig.group(1) if lig else "3.8.0 (Debian)",
                os=platform.platform(), python=platform.python_version(), load=load)


def main(argv=None) -> int:
    global ENV
    ap = argparse.ArgumentParser(prog="bench/run", description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="tiny sizes (CI smoke test, < 5 min)")
    ap.add_argument("--out", type=Path, default=ROOT / "bench",
                    help="where RESULTS.md, results/ and work/ go (default bench/)")
    ap.add_argument("--keep", action="store_true", help="keep the case folders (out/work)")
    ap.add_argument("--update", choices=sorted(UPDATABLE),
                    help="re-run this one self-contained stage and rewrite RESULTS.md from the "
                         "stored results/results.json with it replaced (the stage's own date "
                         "and commit are recorded beside the invocation's)")
    args = ap.parse_args(argv)
    ENV = project_env()
    out = args.out.resolve()
    work = out / "work"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    if args.update:
        return update(args.update, out, work, args.keep)
    (out / "results").mkdir(parents=True, exist_ok=True)
    for old in (out / "results").glob("*.png"):
        old.unlink()
    t_start = time.perf_counter()
    R: dict = {"quick": args.quick, "machine": machine_info(),
               "command": "bench/run" + (" --quick" if args.quick else "")
               + (f" --out {args.out}" if args.out.resolve() != (ROOT / "bench").resolve() else "")}

    def stamp(msg):
        print(f"[{time.perf_counter() - t_start:7.1f} s] {msg}", flush=True)

    q = args.quick

    def safe_run(label, fn, *a, **k):
        try:
            return fn(*a, **k)
        except RunError as e:
            print(f"  {label} failed: {str(e).splitlines()[0][:200]}", flush=True)
            R.setdefault("failures", []).append((label, report.relative(str(e).splitlines()[0][:200])))
            return None

    stamp("speed against error: settling sphere")
    R["settling"] = settling_sweep(work, q)
    stamp("speed against error: Ergun bed")
    R["ergun"] = ergun_sweep(work, q)
    stamp("speed against error: fluidized bed")
    R["fluidbed"] = fluidbed_sweep(work, q)

    stamp("peers: DPMFoam, MPPICFoam on the settling sphere")
    R["peers"] = [peer_run(work, s) for s in ("DPMFoam", "MPPICFoam")]
    stamp("peers: DPMFoam on the fluidized bed")
    R["peers_bed"] = safe_run("DPMFoam fluidized bed", peers_bed, work, q)

    # where the time goes: the bed at the reference size, coupling interval varied
    ref_nlat, ncoupl = (14, 10) if q else (44, 20)      # 1,960 / 19,360 beads
    stamp(f"where the time goes: bed {ref_nlat}^2 x 10")
    spcs = (10, 50) if q else (10, 25, 50, 100)
    R["stages"] = [bed_run(work, ref_nlat, spc=spc, ncoupl=max(2, ncoupl * 50 // spc))
                   for spc in spcs]
    R["alone"] = {"one": liggghts_alone(work, ref_nlat, spc=50, ncoupl=ncoupl),
                  "segmented": liggghts_alone(work, ref_nlat, spc=50, ncoupl=ncoupl,
                                              segmented=True)}
    R["stages_ref_spc"] = 50
    R["bed_fluid"] = dict(rho=BED_RHO_F, nu=BED_NU_F)
    # the throughput ratio scatters by tens of percent from run to run here: alternate
    # coupled and standalone runs, report every pair and the median
    R["throughput_pairs"] = []
    for k in range(1 if q else 5):
        c = bed_run(work, ref_nlat, spc=50, ncoupl=ncoupl, repeat=k + 1)
        a = liggghts_alone(work, ref_nlat, spc=50, ncoupl=ncoupl, repeat=k + 1)
        R["throughput_pairs"].append(dict(coupled=c["timing"]["throughput"],
                                          alone=a["throughput"]))
    stamp("where the time goes: fluidized bed")
    R["fb_stages"] = fluidbed_stages(work, q)
    stamp("where the time goes: chuteSlurry small")
    R["chute_stages"] = safe_run("chuteSlurry small", chute_stages, work, q)
    stamp("where the time goes: the chute's walls")
    R["chute_walls"] = safe_run("chuteDry walls", chute_walls, work, q)
    stamp("speed against error: the chute's model levels")
    R["model_levels"] = safe_run("chute model levels", model_levels, work, q)
    stamp("speed against error: smoothing against cells per diameter")
    R["smoothing"] = smoothing_sweep(work, q)
    # the recommended interval: the longest of the sweep within its tolerance
    ok = [r["spc"] for r in R["fluidbed"] if r["knob"] in ("baseline", "coupling interval")
          and r["dt"] == FB_BASE["dt"] and r["error"] <= report.TOL["fluidbed"]]
    R["fb_ref_spc"] = max([r["spc"] for r in R["fb_stages"] if r["spc"] <= max(ok, default=0)],
                          default=R["fb_stages"][0]["spc"])

    stamp("scaling: particles")
    nlats = (10, 18) if q else (10, 18, 32, 44, 100)       # 1e3 ... 1e5 beads
    R.setdefault("failures", [])

    def safe(label, fn, *a, **k):
        try:
            return fn(*a, **k)
        except RunError as e:
            m = re.search(r"FATAL (?:IO )?ERROR:\s*\n(.*)", str(e))
            why = (m.group(1) if m else str(e).splitlines()[0])[:200]
            R["failures"].append((label, report.relative(why)))
            print(f"  {label} failed", flush=True)
            return None

    R["scale_particles"] = []
    for nl in nlats:
        # loops of a second or less: the fastest of 3 alternated pairs (a load spike only
        # ever slows a run down); the 1e5 bed (8 s) once
        reps = (0,) if q or nl >= 100 else (0, 11, 12)
        runs = [(safe(f"bed {nl}^2 x 10", bed_run, work, nl, ncoupl=ncoupl, repeat=k),
                 safe(f"LIGGGHTS alone {nl}^2 x 10", liggghts_alone, work, nl, ncoupl=ncoupl,
                      repeat=k)) for k in reps]
        cs = [c for c, _ in runs if c]
        al = [a for _, a in runs if a]
        if cs and al:
            r = min(cs, key=lambda c: c["timing"]["loop"])
            a = min(al, key=lambda a: a["loop"])
            R["scale_particles"].append(dict(r, alone=a, repeats=len(reps)))
    stamp("scaling: cells")
    cell_nlat = 10 if q else 32
    cds = (4.0, 2.0, 1.0) if q else (4.0, 2.0, 1.0, 0.5)
    R["scale_cells"] = [r for cd in cds if (r := safe(
        f"bed {cell_nlat}^2 x 10, cells {cd} d", bed_run, work, cell_nlat, cell_d=cd,
        model="bigParticle", ncoupl=ncoupl))]
    stamp("scaling: 1 vs 2 ranks")
    rk_nlat = 14 if q else 32
    # a loop of about a second: alternate 1- and 2-rank runs, the report takes the median
    R["ranks"] = [[bed_run(work, rk_nlat, ncoupl=ncoupl, ranks=n, repeat=k + 1) for n in (1, 2)]
                  for k in range(1 if q else 3)]
    # the baseline: the DEM engine's own 2-rank efficiency on the same bed and steps
    R["ranks_alone"] = [[liggghts_alone(work, rk_nlat, ncoupl=ncoupl, ranks=n, repeat=k + 1)
                         for n in (1, 2)] for k in range(1 if q else 3)]

    R["elapsed"] = time.perf_counter() - t_start
    if not q:
        keep_update_only(R, out / "results/results.json")
    stamp("report")
    (out / "results/results.json").write_text(json.dumps(R, indent=1, default=str))
    report.write(R, out)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    stamp(f"done: {out / 'RESULTS.md'}")
    return 0


# stages whose rows compare only with each other or with committed runs, not with the other
# stages' timings: one of them may be re-run alone without breaking "ratios within one invocation"
UPDATABLE = {"model_levels": model_levels, "smoothing": smoothing_sweep,
             "chute_pressure": chute_pressure, "chute_skin": chute_skin}


# of those, the ones the full run does not run (a chute filled and continued per variant)
UPDATE_ONLY = ("chute_pressure", "chute_skin")


def keep_update_only(R: dict, stored: Path) -> None:
    """Into a full run's results: the stored rows of the stages run only by --update (minutes
    each, beyond the full run's half hour) with the date and commit of their own run."""
    old = json.loads(stored.read_text()) if stored.is_file() else {}
    for stage in UPDATE_ONLY:
        if stage in old and stage in old.get("updated", {}):
            R[stage] = old[stage]
            R.setdefault("updated", {})[stage] = old["updated"][stage]


def update(stage: str, out: Path, work: Path, keep: bool) -> int:
    stored = out / "results/results.json"
    if not stored.is_file():
        print(f"bench/run --update: {stored} does not exist: run bench/run first", file=sys.stderr)
        return 2
    R = json.loads(stored.read_text())
    R[stage] = UPDATABLE[stage](work, R["quick"])
    R.setdefault("updated", {})[stage] = machine_info()
    stored.write_text(json.dumps(R, indent=1, default=str))
    report.write(R, out)
    if not keep:
        shutil.rmtree(work, ignore_errors=True)
    print(f"bench/run --update {stage}: {out / 'RESULTS.md'}")
    return 0


ENV: dict = {}

if __name__ == "__main__":
    sys.exit(main())
