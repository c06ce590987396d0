"""The coupled chain end to end (cases/smokeBox): the solver opens LIGGGHTS in
its own process, advances a few coupling intervals and reads every particle
back, serial and on 2 MPI ranks; what the particles gain the fluid loses. The
run ends with the files ParaView opens: smokeBox.foam and the particles'
dem/out/particles.pvd at the fluid's times."""
from __future__ import annotations

import re

import pytest

from cfddem import diagnostics
from cfddem.foamcase import copy_case, run
from vtkfiles import check_against_dumps


# ranks, DEM processor grid (None: aligned with OpenFOAM's; "2 1 1": crossed,
# so that about half the particles are routed to the other rank every step)
@pytest.mark.parametrize("ranks,grid", [(1, None), (2, None), (2, "2 1 1")])
def test_smoke_coupled_chain(tmp_path, ranks, grid):
    case = copy_case("smokeBox", tmp_path)
    if grid:
        dem = case / "dem/in.liggghts"
        dem.write_text(dem.read_text().replace("${procs_x} ${procs_y} ${procs_z}", grid))
    out = run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case).stdout
    assert "results in" in out
    log = (case / "log.vansDemFoam").read_text()
    steps = diagnostics.table(case)
    held, atoms = steps["particles"], steps["demAtoms"]
    assert len(held) == 10, "one coupling step per CFD step expected"
    # every DEM atom was located in exactly one cell of one rank
    assert held[-1] == atoms[-1] and 250 <= atoms[-1] <= 300
    assert max(steps["volumeError"]) < 1e-12
    assert max(steps["momentumError"]) < 1e-12
    assert (case / "dem/out/dump.500.liggghts").is_file()
    # ParaView: the fluid's smokeBox.foam, the dumps' particles at step x dem/timeStep (2e-6 s)
    assert (case / "smokeBox.foam").is_file()
    frames = check_against_dumps(case, 2e-6)
    fluid = sorted(float(d.name) for d in case.iterdir()
                   if d.is_dir() and re.fullmatch(r"[0-9.]+(e-?[0-9]+)?", d.name))
    assert fluid == pytest.approx([0, 5e-4, 1e-3])
    assert [t for t, _ in frames] == pytest.approx(fluid, abs=1e-12)   # the fluid's instants
    assert "particlevtk: 3 frame(s) converted" in out
    misfits = steps["misfits"]
    if grid:
        assert min(misfits[1:]) > 0.2 * atoms[-1]
    assert "End" in log
