"""A single sphere settling in liquid at rest (cases/verification/settlingSphere,
one-way, prescribed quiescent fluid) against the Schiller-Naumann ODE
    m dv/dt = (m - rho_f V) g - 3 pi mu d (1 + 0.15 Re^0.687) v,
integrated independently (RK4, cfddem/settling.py). Terminal velocity within 1 %, the whole
velocity history within 2 % of u_t, serial and on 2 ranks (the sphere falls
across the processor boundary)."""
from __future__ import annotations

import numpy as np
import pytest

from cfddem import diagnostics
from cfddem.foamcase import copy_case, run, set_entries, set_entry
from cfddem.settling import schiller_naumann_ode

# name, d [m], rho_p, rho_f, nu, column height H, end time, DEM dt, steps per coupling,
# expected u_t from the issue (None: from the ODE only), ranks, DEM processor grid
# (None: the one OpenFOAM uses; "2 1 1": cut across the other axis, so that the
# sphere sits in cells of the rank that does not own it and its force travels back)
TABLE = [
    ("100um-gas", 1e-4, 3000.0, 10.0, 1e-5, 0.03, 0.1, 1e-5, 10, None, 1, None),
    ("1mm-glass-water", 1e-3, 2500.0, 1000.0, 1e-6, 0.04, 0.15, 1e-5, 20, 0.146, 1, None),
    ("1mm-glass-water-2ranks", 1e-3, 2500.0, 1000.0, 1e-6, 0.04, 0.15, 1e-5, 20, 0.146, 2, None),
    ("1mm-glass-water-2ranks-misaligned", 1e-3, 2500.0, 1000.0, 1e-6, 0.04, 0.15, 1e-5, 20,
     0.146, 2, "2 1 1"),
]
TOL_TERMINAL = 0.01
TOL_HISTORY = 0.02


@pytest.mark.parametrize("row", TABLE, ids=[r[0] for r in TABLE])
def test_settling_velocity(tmp_path, row):
    name, d, rho_p, rho_f, nu, H, t_end, dt_dem, steps, ut_expected, ranks, grid = row
    case = copy_case("verification/settlingSphere", tmp_path)
    if grid:
        dem = case / "dem/in.liggghts"
        dem.write_text(dem.read_text().replace("${procs_x} ${procs_y} ${procs_z}", grid))
    cp = "constant/couplingProperties"
    set_entry(case, cp, "dem/variables/dp", d)
    set_entry(case, cp, "dem/variables/rhop", rho_p)
    set_entry(case, cp, "dem/timeStep", dt_dem)
    set_entry(case, cp, "dem/stepsPerCoupling", steps)
    set_entry(case, "constant/transportProperties", "rho", rho_f)
    set_entry(case, "constant/transportProperties", "nu", nu)
    set_entries(case, "system/blockMeshDict", {"H": H})
    set_entry(case, "system/controlDict", "endTime", t_end)
    set_entry(case, "system/controlDict", "deltaT", dt_dem * steps)
    set_entry(case, "system/controlDict", "writeInterval", t_end)
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case)

    steps = diagnostics.table(case)
    assert steps["demAtoms"][-1] == 1, "the sphere left the mesh"
    assert steps["particles"][-1] == 1
    if grid:
        assert max(steps["misfits"]) == 1, "the exchange was not exercised"
    data = np.loadtxt(case / "dem/out/particle.txt")
    t_sim, v_sim = data[:, 0], -data[:, 1]

    t, v, ut = schiller_naumann_ode(d, rho_p, rho_f, nu, t_end)
    if ut_expected is not None:
        assert ut == pytest.approx(ut_expected, rel=0.01), "ODE reference drifted"

    terminal_err = abs(v_sim[-1] - ut) / ut
    history_err = np.max(np.abs(v_sim - np.interp(t_sim, t, v))) / ut
    print(f"{name}: u_t sim {v_sim[-1]:.6f} ODE {ut:.6f} m/s, terminal error "
          f"{terminal_err:.2e}, history error {history_err:.2e}")
    assert terminal_err < TOL_TERMINAL
    assert history_err < TOL_HISTORY


def test_particle_dumps_for_paraview(tmp_path):
    """Without dem/variables/dumpEvery the case writes no dumps and Allrun only the fluid's
    settlingSphere.foam; with it, LIGGGHTS dumps every dumpEvery steps and Allrun converts them
    (dem/out/particles.pvd) at the fluid's times, the sphere included."""
    from vtkfiles import check_against_dumps

    case = copy_case("verification/settlingSphere", tmp_path)
    set_entry(case, "system/controlDict", "endTime", 0.01)
    set_entry(case, "system/controlDict", "writeInterval", 0.005)
    out = run(["./Allrun"], cwd=case).stdout
    assert "no particle dumps" in out and (case / "settlingSphere.foam").is_file()
    assert not list((case / "dem/out").glob("dump*"))

    run(["./Allclean"], cwd=case)
    set_entry(case, "constant/couplingProperties", "dem/variables/dumpEvery", 250)
    out = run(["./Allrun"], cwd=case).stdout
    assert "particlevtk: 5 frame(s) converted" in out
    frames = check_against_dumps(case, 1e-5)
    assert [t for t, _ in frames] == pytest.approx([0, 0.0025, 0.005, 0.0075, 0.01])
    fluid = sorted(float(d.name) for d in case.iterdir() if d.is_dir() and d.name[0].isdigit())
    assert fluid == pytest.approx([0, 0.005, 0.01])
    assert all(any(abs(t - f) < 1e-12 for f, _ in frames) for t in fluid)  # the fluid's instants
