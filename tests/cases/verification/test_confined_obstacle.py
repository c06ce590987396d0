"""One fixed sphere on the axis of a pipe, d/D = 0.25 (cases/verification/confinedSphere): the
drag coefficient of the obstacle represented in vansDemFoam (frozen bigParticle staircase,
penalty drag: the force is the momentum the fluid loses in the covered cells) and of the
resolved obstacle (body-fitted gmsh tetrahedra turned into their polyhedral dual, OpenFOAM's
simpleFoam, `forces` function object),
against Haberman & Sayre's (1958) creeping-flow wall correction, Re_p = 0.1 on the centreline
velocity; and the represented obstacle at Re_p = 400 against the standard drag curve (Clift,
Grace & Weber 1978), whose large error at 4 cells per diameter is the measured one of README.md.

Each row: the run, the reference, the band its error against the reference must lie in (the
measured error of README.md with a margin: the represented obstacle is a known, large
under-estimate at these resolutions) and the value measured when the row was written (with a
tolerance for platform round-off and solver-tolerance changes). Both bands come from
measured values: these rows are regression checks (marker `regression`); what the represented
sphere's error against the reference is, is the README's measured result, not a verified bound."""
from __future__ import annotations

import time

import pytest

from cfddem.dragcoefficient import clift_grace_weber, confined_stokes_cd
from cfddem.foamcase import copy_case, run

HS = confined_stokes_cd(0.1, 0.25)     # 455.48
CGW = clift_grace_weber(400.0)         # 0.593, unbounded uniform flow

# regime, method, n (cells per d; resolved: on the sphere), reference, error band, measured, rel tol
TABLE = [
    ("lowRe", "represented", 2, HS, (-0.27, -0.21), 347.3, 0.01),
    ("lowRe", "represented", 4, HS, (-0.38, -0.32), 295.0, 0.01),
    ("lowRe", "resolved", 12, HS, (-0.07, -0.03), 432.4, 0.01),
    # Re 400, slip wall (blockage 6.25 %): time mean over 15-30 d/u0 of a steady staircase wake
    ("re400", "represented", 4, CGW, (0.60, 0.85), 1.017, 0.02),
]


@pytest.mark.regression
@pytest.mark.parametrize("row", TABLE, ids=[f"{r[0]}-{r[1]}-{r[2]}" for r in TABLE])
def test_confined_sphere_drag(tmp_path, row):
    regime, method, n, ref, (lo, hi), measured, tol = row
    case = copy_case("verification/confinedSphere", tmp_path)
    out = tmp_path / "runs" / f"{regime}-{method}-{n}"
    t0 = time.perf_counter()
    proc = run(["./Allrun", regime, method, str(n), str(out)], cwd=case, timeout=300)
    wall = time.perf_counter() - t0
    line = [ln for ln in proc.stdout.splitlines() if ln.startswith("confinedSphere:")][-1]
    cd = float(line.split()[6])
    assert (out / f"{out.name}.foam").is_file()          # what ParaView opens the run with
    err = (cd - ref) / ref
    print(f"{regime} {method} n={n}: Cd {cd:.5g}, reference {ref:.5g}, error {err:+.3%}, "
          f"{wall:.0f} s")
    assert lo <= err <= hi, f"error {err:+.3%} outside [{lo:+.0%}, {hi:+.0%}]"
    if measured is not None:
        assert cd == pytest.approx(measured, rel=tol)
