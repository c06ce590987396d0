"""Hard cases of the coupled solver: each a small edit of
tests/solvers/hardCases/column (a column of water, flow upwards, particles on a lattice),
run to its end. Each must finish without NaN/Inf in U and p, with both void fractions (the
particles' `voidfraction`, the fluid's rate-limited `voidfractionFluid`) within
[floor, 1], the continuity error of every step bounded and the particle count
conserved. A setting that is genuinely unstable must stop early with a FatalError
naming the limit it violates (the `error` rows)."""
from __future__ import annotations

import math
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem import diagnostics
from cfddem.closures import G
from cfddem.foamcase import log_numbers, run, set_entries, set_entry

BASE = Path(__file__).resolve().parent / "hardCases" / "column"
CP = "constant/couplingProperties"
FLOOR = 0.3
MAX_CONTINUITY = 1e-8       # "sum local" of every step (measured: <= 1e-10)


def u_mf(d, rho_p, rho_f, nu, eps=0.36, g=G):
    """Minimum fluidization (superficial) velocity from Ergun's balance at eps."""
    mu = nu * rho_f
    a = 1.75 * rho_f * (1 - eps) / (eps**3 * d)
    b = 150 * mu * (1 - eps) ** 2 / (eps**3 * d**2)
    c = (rho_p - rho_f) * (1 - eps) * g
    return (-b + math.sqrt(b * b + 4 * a * c)) / (2 * a)


U_MF = u_mf(1e-3, 2500, 1000, 1e-6)          # 6.4 mm/s
JUMP = ("{ type uniformFixedValue; uniformValue table ((0 (0 0 0.005)) (0.01 (0 0 0.005)) "
        "(0.0101 (0 0 0.05)) (1 (0 0 0.05))); }")

# name, blockMeshDict macros, [(file, entry, value)], endTime, expected error fragment or None
TABLE = [
    # fcc at a = 1.485 d_p: eps = 0.36, two clear cells below, 3 U_mf superficial
    ("dense_bed_3Umf", {}, [
        (CP, "dem/variables/fcc", 1), (CP, "dem/variables/spacing", 0.001485),
        (CP, "dem/variables/zlo", 0.006), (CP, "dem/variables/zhi", 0.026),
        ("0/U", "boundaryField/inlet/value", f"uniform (0 0 {3 * U_MF:.6g})")], 0.05, None),
    # 6 mm particles in 3 mm cells: bigParticle staircase
    ("big_particles_2x_cell", {"W": 0.018, "L": 0.09, "nx": 6, "nz": 30}, [
        (CP, "voidFractionModel", "bigParticle"), (CP, "dem/variables/dp", 0.006),
        (CP, "dem/variables/spacing", 0.0065), (CP, "dem/variables/zlo", 0.006),
        (CP, "dem/variables/zhi", 0.045),
        ("0/U", "boundaryField/inlet/value", "uniform (0 0 0.05)")], 0.05, None),
    # rho_p/rho_f = 1.05: the added mass is half the particle's own
    ("near_neutral_added_mass", {}, [
        (CP, "dem/variables/rhop", 1050),
        (CP, "forceModels/addedMass", "{ type addedMass; Ca 0.5; }"),
        ("0/U", "boundaryField/inlet/value", "uniform (0 0 0.005)")], 0.05, None),
    # 200 DEM steps per coupling, 10 CFD steps in each interval
    ("interval_200_steps", {}, [
        (CP, "dem/stepsPerCoupling", 200), ("system/controlDict", "deltaT", 2e-4),
        ("0/U", "boundaryField/inlet/value", "uniform (0 0 0.005)")], 0.1, None),
    # inflow x10 within one step at t = 0.01 s
    ("sudden_inflow_jump", {}, [("0/U", "boundaryField/inlet", JUMP)], 0.03, None),
    # carried up against the top wall (the DEM's screen under the outlet) until jammed
    ("piling_against_wall", {"L": 0.03, "nz": 10}, [
        (CP, "dem/variables/rhop", 1050), (CP, "dem/variables/zlo", 0.006),
        (CP, "dem/variables/zhi", 0.018),
        ("0/U", "boundaryField/inlet/value", "uniform (0 0 0.3)")], 0.15, None),
    # unstable: 200 DEM steps per coupling in a viscous liquid (1 Pa s): the coupling
    # interval 2e-3 s is many particle response times (explicit drag in the DEM)
    ("interval_200_viscous_unstable", {}, [
        (CP, "dem/stepsPerCoupling", 200), ("system/controlDict", "deltaT", 2e-4),
        ("constant/transportProperties", "nu", 1e-3)], 0.1,
        "x the particle response time"),
]


def field(case: Path, t: str, name: str) -> np.ndarray:
    return np.asarray(FoamFieldFile(case / t / name).internal_field, float)


@pytest.mark.parametrize("name,mesh,edits,end,error", TABLE, ids=[r[0] for r in TABLE])
def test_hard_case(tmp_path, name, mesh, edits, end, error):
    case = tmp_path / name
    shutil.copytree(BASE, case)
    if mesh:
        set_entries(case, "system/blockMeshDict", mesh)
    for file, entry, value in edits:
        set_entry(case, file, entry, value)
    set_entry(case, "system/controlDict", "endTime", end)
    set_entry(case, "system/controlDict", "writeInterval", end)

    start = time.monotonic()
    proc = run(["./Allrun"], cwd=case, timeout=300, check=error is None)
    wall = time.monotonic() - start
    log = (case / "log.vansDemFoam").read_text()
    steps = log_numbers(log, "\nTime =")
    cont = log_numbers(log, "sum local =")
    co = log_numbers(log, "Courant Number mean:")
    co_max = max(log_numbers(log, " max:") or [0])

    if error:
        print(f"{name}: stopped after {len(steps)} steps ({wall:.1f} s): "
              + log[log.find("FOAM FATAL"):][:400])
        assert proc.returncode != 0
        assert "FOAM FATAL ERROR" in log and error in log
        assert "End\n" not in log
        assert len(steps) <= 3, "the violated limit must be reported early"
        return

    assert "End\n" in log, log[-3000:]
    assert steps and steps[-1] == pytest.approx(end)
    coupling_steps = diagnostics.table(case)
    n, atoms = list(coupling_steps["particles"]), list(coupling_steps["demAtoms"])
    assert n[0] > 0 and set(n) == {n[0]} and set(atoms) == {n[0]}
    t = f"{end:g}"
    U, p = field(case, t, "U"), field(case, t, "p")
    assert np.isfinite(U).all() and np.isfinite(p).all()
    eps_p, eps_f = field(case, t, "voidfraction"), field(case, t, "voidfractionFluid")
    for e in (eps_p, eps_f):
        assert e.min() >= FLOOR - 1e-12 and e.max() <= 1 + 1e-12
    assert max(cont) < MAX_CONTINUITY
    limited = log.count("rate-limited")
    print(f"{name}: {int(n[0])} particles, {len(steps)} steps, wall {wall:.1f} s, "
          f"continuity max {max(cont):.2e}, eps particles [{eps_p.min():.3f}, {eps_p.max():.3f}]"
          f" fluid [{eps_f.min():.3f}, {eps_f.max():.3f}], Courant max {co_max:.3g} "
          f"(mean {max(co):.3g}), rate-limited steps {limited}, "
          f"|U| max {np.linalg.norm(U, axis=1).max():.3g} m/s")
