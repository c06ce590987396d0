"""Flow through a fixed bed (cases/verification/ergunBed, particles frozen,
formulation A) against Ergun's equation
    dP/L = 150 mu (1-eps)^2 U/(eps^3 d^2) + 1.75 rho (1-eps) U^2/(eps^3 d),
U the superficial velocity, eps from the lattice (independent of the code).
Within 2 % over a velocity ramp, for cells holding 8 particles (centre and
divided models) and for particles larger than the cells (bigParticle), serial
and on 2 ranks."""
from __future__ import annotations

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem import diagnostics
from cfddem.closures import ergun_gradient
from cfddem.ergun import EPS, N_LAT, N_LAYERS, NU, RHO, D, L, W
from cfddem.foamcase import copy_case, run, set_entries, set_entry

TOL = 0.02

# superficial velocity, void-fraction model, cells across, cells along, ranks
TABLE = [
    (0.002, "centre", 4, 8, 1),
    (0.01, "centre", 4, 8, 1),
    (0.02, "centre", 4, 8, 1),
    (0.01, "divided", 4, 8, 1),
    (0.002, "bigParticle", 16, 32, 1),
    (0.02, "bigParticle", 16, 32, 1),
    (0.01, "centre", 4, 8, 2),
    (0.01, "bigParticle", 16, 32, 2),
]


@pytest.mark.parametrize("row", TABLE, ids=[f"U{r[0]}-{r[1]}-np{r[4]}" for r in TABLE])
def test_ergun_pressure_drop(tmp_path, row):
    U, model, nx, nz, ranks = row
    case = copy_case("verification/ergunBed", tmp_path)
    set_entries(case, "system/blockMeshDict", {"L": L, "W": W, "nx": nx, "nz": nz})
    set_entry(case, "constant/couplingProperties", "voidFractionModel", model)
    set_entry(case, "constant/transportProperties", "rho", RHO)
    set_entry(case, "constant/transportProperties", "nu", NU)
    set_entry(case, "0/U", "boundaryField/inlet/value", f"uniform (0 0 {U / EPS!r})")
    set_entry(case, "system/controlDict", "writePrecision", 15)
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case)

    steps = diagnostics.table(case)
    assert steps["demAtoms"][-1] == steps["particles"][-1] == N_LAYERS * N_LAT**2
    assert steps["volumeError"][-1] < 1e-12

    p = np.asarray(FoamFieldFile(case / "0.03/p").internal_field, float)
    eps = np.asarray(FoamFieldFile(case / "0.03/voidfraction").internal_field, float)
    assert eps.min() == pytest.approx(EPS, rel=1e-9) and eps.max() == pytest.approx(EPS, rel=1e-9)
    # blockMesh numbers cells x fastest, then y, then z
    pz = p.reshape(nz, nx * nx).mean(axis=1)
    z = (np.arange(nz) + 0.5) * L / nz
    dp_sim = -np.polyfit(z, pz, 1)[0] * RHO * L
    dp_ref = ergun_gradient(U, EPS, D, RHO, NU) * L
    print(f"U={U} {model} np{ranks}: dP sim {dp_sim:.4f} Pa, Ergun {dp_ref:.4f} Pa, "
          f"error {(dp_sim - dp_ref) / dp_ref:.2e}")
    assert dp_sim == pytest.approx(dp_ref, rel=TOL)
