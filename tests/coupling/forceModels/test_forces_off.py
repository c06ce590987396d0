"""Switching fluid forces off changes nothing else: the smoke scene run in
mode dry, and run coupled-one-way with no force model at all (the coupling
fixes present, their force zero), give the particle trajectories of LIGGGHTS
alone on the same input, to round-off."""
from __future__ import annotations

import numpy as np
import pytest

from cfddem.foamcase import copy_case, run, set_entry

# what libcoupling defines for this case (smokeBox: 1 x 1 x 2 cm box, serial)
VARIABLES = {
    "dt_dem": "2e-06", "couple_every": "50", "rho_f": "1000", "nu_f": "1e-06",
    "g_mag": "9.81", "g_x": "0", "g_y": "0", "g_z": "-1",
    "mesh_xmin": "0", "mesh_ymin": "0", "mesh_zmin": "0",
    "mesh_xmax": "0.01", "mesh_ymax": "0.01", "mesh_zmax": "0.02",
    "procs_x": "1", "procs_y": "1", "procs_z": "1",
    "dp": "0.001", "rhop": "2500", "nParticles": "300", "dumpEvery": "250",
    "restart": "0", "restartFile": "none",
}


def read_dump(path):
    lines = path.read_text().splitlines()
    start = lines.index(next(ln for ln in lines if ln.startswith("ITEM: ATOMS"))) + 1
    data = np.array([[float(v) for v in ln.split()] for ln in lines[start:]])
    return data[np.argsort(data[:, 0])]


@pytest.mark.parametrize("mode", ["dry", "prescribedFluid"])
def test_no_force_matches_liggghts_alone(tmp_path, mode):
    ref = copy_case("smokeBox", tmp_path / "ref")
    (ref / "dem/out").mkdir(parents=True, exist_ok=True)
    (ref / "in.alone").write_text("include dem/in.liggghts\nrun 500\n")
    args = ["liggghts", "-in", "in.alone", "-log", "log.alone", "-screen", "none.screen"]
    for k, v in VARIABLES.items():
        args += ["-var", k, v]
    run(args, cwd=ref)

    case = copy_case("smokeBox", tmp_path / "lib")
    set_entry(case, "constant/couplingProperties", "mode", mode)
    set_entry(case, "constant/couplingProperties", "forceModels", "{}")
    run(["./Allrun"], cwd=case)

    a = read_dump(ref / "dem/out/dump.500.liggghts")
    b = read_dump(case / "dem/out/dump.500.liggghts")
    assert a.shape == b.shape and a.shape[0] > 250
    diff = np.max(np.abs(a[:, 2:8] - b[:, 2:8]) / (np.abs(a[:, 2:8]) + 1e-3))
    print(f"{mode}: {a.shape[0]} particles, max relative difference {diff:.2e}")
    assert diff < 1e-12
