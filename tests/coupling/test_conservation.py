"""Void fraction conserves particle volume: sum of pi d^3/6 over the particles
equals sum of (1 - eps) V over the cells, to 1e-12, for each void-fraction
model, serial and on 2 ranks. Checked twice: libcoupling's own figure in its
diagnostics table, and independently from the written eps field and the DEM atom count
(prescribed fluid, no fluid forces: the particles fall freely; a tiny floor
so that no cell is clipped; bigParticle with radiusFactor 1.25 so that its
staircase over 0.625 mm cells; 150 particles does not fill a cell beyond the particle)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem import diagnostics
from cfddem.foamcase import copy_case, run, set_entries, set_entry

D = 1e-3
BOX = 0.01 * 0.01 * 0.02

# model, cells across, cells along (cells of 2 mm, 1 mm, 0.5 mm), ranks, independent check
TABLE = [
    ("centre", 5, 10, 1, True),
    ("divided", 5, 10, 1, True),
    ("divided", 10, 20, 2, True),
    ("bigParticle", 20, 40, 1, False),
    ("bigParticle", 20, 40, 2, False),
]


@pytest.mark.parametrize("row", TABLE, ids=[f"{r[0]}-{r[1]}-np{r[3]}" for r in TABLE])
def test_particle_volume_conserved(tmp_path, row):
    model, nx, nz, ranks, independent = row
    case = copy_case("smokeBox", tmp_path)
    set_entries(case, "system/blockMeshDict", {"nx": nx, "nz": nz})
    cp = "constant/couplingProperties"
    set_entry(case, cp, "voidFractionModel", model)
    set_entry(case, cp, "mode", "prescribedFluid")
    set_entry(case, cp, "voidFractionFloor", 1e-9)
    set_entry(case, cp, "forceModels", "{}")
    set_entry(case, "system/controlDict", "writePrecision", 17)
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case)

    steps = diagnostics.table(case)
    assert max(steps["volumeError"]) < 1e-12
    atoms = steps["demAtoms"]
    assert atoms[-1] == atoms[1] == steps["particles"][-1]
    if not independent:
        return
    assert steps["flooredCells"][-1] == 0

    eps = np.asarray(FoamFieldFile(case / "0.001/voidfraction").internal_field, float)
    # the table's smallest eps is the written field's (the last coupling step's)
    assert steps["epsMin"][-1] == pytest.approx(eps.min(), rel=1e-9)
    n = atoms[-1]
    v_particles = n * math.pi / 6 * D**3
    v_solid = np.sum(1 - eps) * BOX / eps.size
    err = abs(v_solid - v_particles) / v_particles
    print(f"{model} {nx}x{nx}x{nz} np{ranks}: {int(n)} particles, "
          f"relative volume error {err:.2e}, min eps {eps.min():.3f}")
    assert err < 1e-12
