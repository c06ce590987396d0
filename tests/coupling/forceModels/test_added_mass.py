"""Added mass: a sphere released from rest in still liquid, no drag, follows
    (m_p + C_a m_f) dv/dt = (m_p - m_f) g,   v = (rho_p - rho_f) g t/(rho_p + C_a rho_f)
to 1 %, for a heavy, a near-neutral and a light (rising) particle: the
apparent mass keeps the light one stable."""
from __future__ import annotations

import numpy as np
import pytest

from cfddem.closures import G
from cfddem.foamcase import copy_case, run, set_entry

# rho_p, rho_f, addedMass entries, C_a expected at eps ~ 1
TABLE = [
    (2500.0, 1000.0, "", 0.5),
    (1050.0, 1000.0, "coefficient Zuber;", 0.5),
    (500.0, 1000.0, "Ca 0.5;", 0.5),
    (2500.0, 1000.0, "Ca 1.0;", 1.0),
]


@pytest.mark.parametrize("row", TABLE, ids=[f"rho{r[0]:g}-{r[2] or 'default'}" for r in TABLE])
def test_release_from_rest(tmp_path, row):
    rho_p, rho_f, entries, ca = row
    case = copy_case("verification/settlingSphere", tmp_path)
    cp = "constant/couplingProperties"
    set_entry(case, cp, "dem/variables/rhop", rho_p)
    set_entry(case, "constant/transportProperties", "rho", rho_f)
    set_entry(case, cp, "forceModels",
              f"{{ buoyancy {{ type archimedes; }} am {{ type addedMass; {entries} }} }}")
    set_entry(case, "system/controlDict", "endTime", 0.02)
    set_entry(case, "system/controlDict", "writeInterval", 0.02)
    if rho_p < rho_f:   # a rising particle starts near the bottom
        dem = case / "dem/in.liggghts"
        dem.write_text(dem.read_text().replace("$(v_mesh_zmax-2*v_dp)", "$(v_mesh_zmin+2*v_dp)"))
    run(["./Allrun"], cwd=case)
    t, vz, _ = np.loadtxt(case / "dem/out/particle.txt", unpack=True)
    v_exact = -(rho_p - rho_f) * G * t / (rho_p + ca * rho_f)
    scale = abs(v_exact[-1])
    err = np.max(np.abs(vz - v_exact)) / scale
    print(f"rho_p {rho_p} C_a {ca}: v(T) {vz[-1]:.6f} exact {v_exact[-1]:.6f}, max error {err:.2e}")
    assert err < 0.01
