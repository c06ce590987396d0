"""A liquid-fluidized bed (cases/verification/fluidizedBed: 2,025 glass beads of 1 mm in
water, 0.03 m/s, about 4 U_mf), coupled, against physics nobody here wrote
(cfddem/fluidbed.py):
- the frictional pressure drop equals the buoyant weight of the bed per area (exact at
  steady fluidization, whatever the drag law), within TOL_DP;
- the force of the fluid on the beads (libcoupling's diagnostics table: drag + buoyancy in
  formulation B) carries their weight on average, within TOL_DP (measured 0.10 %, serial);
- the bed expansion against Richardson-Zaki (semi-empirical: it judges the drag closure),
  within the tolerance of each row: a regression check (marker `regression`), the tolerance
  set from the value measured when the row was written;
- no particle is lost and the superficial inflow is the inlet velocity (the inlet's void
  fraction is fixedValue 1: a bed touching the inlet does not throttle it)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem import diagnostics
from cfddem.closures import G
from cfddem.fluidbed import evaluate
from cfddem.foamcase import copy_case, run, set_entry

CP = "constant/couplingProperties"
BED = dict(n=2025, d=1e-3, rho_p=2500.0, rho_f=1000.0, nu=1e-6, width=0.01, length=0.06,
           U=0.03, dt_dem=1e-5)
TOL_DP = 0.05
T_END, T_FROM = 0.6, 0.2

# name, drag model, ranks, expansion tolerance vs Richardson-Zaki (measured: see the README)
TABLE = [
    ("GidaspowErgunWenYu", "GidaspowErgunWenYu", 1, 0.15),
    ("DiFelice-2ranks", "DiFelice", 2, 0.08),
]


@pytest.fixture(scope="module", params=TABLE, ids=[r[0] for r in TABLE])
def bed(request, tmp_path_factory):
    """One run of the bed per row, shared by the checks below."""
    name, drag, ranks, tol_eps = request.param
    case = copy_case("verification/fluidizedBed", tmp_path_factory.mktemp(name))
    set_entry(case, CP, "forceModels/drag", f"{{ type {drag}; }}")
    set_entry(case, "system/controlDict", "endTime", T_END)
    set_entry(case, "system/controlDict", "writeInterval", T_END)
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case, timeout=600)
    r = evaluate(case, t_from=T_FROM, **BED)
    print(f"{name}: dP_fr {r['dp_fr']:.2f} Pa vs {r['dp_theory']:.2f} Pa (error "
          f"{100 * r['dp_error']:.2f} %, standard error {r['dp_sem']:.2f} Pa); eps "
          f"{r['eps_bed']:.4f} vs Richardson-Zaki {r['eps_rz']:.4f} ({100 * r['eps_error']:.1f} %)")
    return name, case, r, tol_eps


def test_pressure_drop_is_the_buoyant_weight(bed):
    name, case, r, _ = bed
    assert set(diagnostics.table(case)["particles"][1:]) == {BED["n"]}
    assert r["dp_error"] < TOL_DP


def test_fluid_carries_the_bed(bed):
    """Formulation B: the force the fluid exerts on the beads (drag + buoyancy, libcoupling's
    table) carries their weight, on average over the fluidized state."""
    name, case, r, _ = bed
    t = diagnostics.table(case)
    late = t["time"] >= T_FROM
    weight = BED["n"] * BED["rho_p"] * math.pi / 6 * BED["d"] ** 3 * G
    err = abs(np.mean(t["Fz"][late]) - weight) / weight
    print(f"{name}: fluid force on the beads {np.mean(t['Fz'][late]):.4e} N, weight {weight:.4e} N "
          f"({100 * err:.2f} %)")
    assert err < TOL_DP


def test_inflow_is_the_inlet_velocity(bed):
    name, case, r, _ = bed
    phi = np.asarray(FoamFieldFile(case / f"{T_END:g}" / "phi").boundary_field["inlet"]["value"])
    n_faces = 25                       # 5 x 5 inlet faces (reconstructPar may write "uniform")
    inflow = -(phi.sum() if phi.ndim else phi * n_faces)
    assert inflow == pytest.approx(BED["U"] * BED["width"] ** 2, rel=1e-9)


@pytest.mark.regression
def test_expansion_against_richardson_zaki(bed):
    """Regression check: the tolerance of each row is the error measured when it was written."""
    name, case, r, tol_eps = bed
    assert r["eps_error"] < tol_eps, f"{name}: eps {r['eps_bed']:.4f}, R-Z {r['eps_rz']:.4f}"
