"""Lubrication: two spheres approaching head-on in liquid at rest
(cases/verification/lubricationPair, lubrication the only force) slow down as
the Stokes lubrication solution predicts,
    v(h) = v0 - (12 pi mu r*^2/m) [ln(h0/h) - (h0 - h)/hc],  h >= h_min,
to 5 % of v0 along the whole approach, and never touch."""
from __future__ import annotations

import numpy as np
import pytest

from cfddem import diagnostics
from cfddem.foamcase import copy_case, run, set_entry
from cfddem.lubrication import approach_speed

D, RHO_P, RHO_F, NU = 1e-3, 2500.0, 1000.0, 1e-5

# viscosity factor, initial speed v0, initial gap h0 (as in the case), cutoff (x r*)
TABLE = [
    (1.0, 0.02, 1e-4, 0.5),
    (3.0, 0.05, 1e-4, 0.5),
    (1.0, 0.02, 2e-4, 1.0),
]


@pytest.mark.parametrize("row", TABLE, ids=[f"nu{r[0]}-v{r[1]}-h{r[2]}-c{r[3]}" for r in TABLE])
def test_head_on_approach(tmp_path, row):
    fnu, v0, h0, cutoff = row
    nu = NU * fnu
    case = copy_case("verification/lubricationPair", tmp_path)
    cp = "constant/couplingProperties"
    set_entry(case, "constant/transportProperties", "nu", nu)
    set_entry(case, cp, "dem/variables/v0", v0)
    set_entry(case, cp, "dem/variables/gap0", h0)
    set_entry(case, cp, "forceModels/lubrication/cutoff", cutoff)
    run(["./Allrun"], cwd=case)
    t, h, v = np.loadtxt(case / "dem/out/pair.txt", unpack=True)
    hc = cutoff * D / 4
    v_ref = approach_speed(h, v0, h0, hc, D, RHO_P, RHO_F, nu)
    moving = v_ref > 0.05 * v0        # until the pair has (nearly) stopped
    err = np.max(np.abs(v[moving] - v_ref[moving])) / v0
    print(f"nu {nu:g} v0 {v0} h0 {h0} hc {hc:.3g}: min gap {h.min():.3e} m, "
          f"final speed {v[-1]:.3e} (analytic {v_ref[-1]:.3e}), max error {err:.2e} v0")
    assert err < 0.05
    assert h.min() > 0, "the spheres touched"
    # the cost of the pair force is reported, at every coupling step
    pairs = diagnostics.table(case)["pairs"]
    assert len(pairs) > 0 and all(pairs > 0)
