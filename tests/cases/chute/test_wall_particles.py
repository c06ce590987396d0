"""The chute paper's contraction walls as a layer of fixed particles (d_w = d_p/2, atom type 2,
``wallParticles 1``), dry and in water, on 2 ranks: every wall particle of meshes' walls.data is
in the DEM and never moves, no bead passes the contraction walls or any other wall, the beads
feel the walls (they are deflected: none in the strip the walls take from the full width),
and, coupled, the wall particles are left out of the fluid (dem.uncoupledTypes): the coupling
counts beads only."""
from __future__ import annotations

import json
import re

import numpy as np
import pytest

from cfddem import diagnostics
from cfddem.dump import iter_dump
from cfddem.foamcase import copy_case, run

DT = 2.5e-5
PRESET = """FoamFile { version 2.0; format ascii; class dictionary; object test; }
mesh { length 0.16; width 0.03; height 0.018; contraction_length 0.102; exit_ratio 0.417;
       gate_height 0.011; inclination 19; d_p 0.001; }
"system/controlDict" { endTime %(t)s; writeInterval %(t)s; }
"constant/couplingProperties" { dem { %(extra)s variables { alphaIn 0.12; dumpEvery 1000;
    wallParticles 1; } } }
"""
# case, simulated time [s], extra dem entries
TABLE = [
    ("chuteDry", 0.6, ""),
    ("chuteSlurry", 0.4, "uncoupledTypes (2);"),
]


@pytest.fixture(scope="module", params=TABLE, ids=[r[0] for r in TABLE])
def wall_run(request, tmp_path_factory):
    name, t_end, extra = request.param
    case = copy_case(name, tmp_path_factory.mktemp(name + "-walls"))
    (case / "presets/test").write_text(PRESET % {"t": t_end, "extra": extra})
    out = run(["./Allrun", "test", "parallel"], cwd=case, timeout=900).stdout
    assert "results in" in out
    geo = json.loads((case / "dem/mesh/geometry.json").read_text())
    frames = list(iter_dump(str(case / "dem/out/dump.*.liggghts"), dt=DT))
    walls = np.loadtxt(case / "dem/mesh/walls.data", skiprows=
                       (case / "dem/mesh/walls.data").read_text().splitlines().index("Atoms") + 2)
    return name, case, geo, frames, walls


def test_every_wall_particle_is_in_the_dem(wall_run):
    name, case, geo, frames, walls = wall_run
    log = (case / "log.liggghts").read_text(errors="replace")
    assert re.search(rf"^\s*{len(walls)} atoms in group wallp", log, re.M), \
        f"{name}: the DEM did not read the {len(walls)} wall particles"
    assert np.all(walls[:, 1] == 2) and np.allclose(walls[:, 2], geo["parameters"]["d_p"] / 2)
    # the last frame's atoms: the beads dumped plus the walls (LIGGGHTS' own count)
    thermo = re.findall(r"^\s+(\d+)\s+(\d+)\s+([-+0-9.eE]+)\s+(\d+)\s*$", log, re.M)
    step, atoms = int(thermo[-1][0]), int(thermo[-1][1])
    last = [f for f in frames if f.timestep == step]
    if last:
        assert atoms == len(last[0].data) + len(walls)


def test_no_bead_passes_a_wall_and_the_walls_deflect(wall_run):
    """Bead centres stay a radius inside the contraction walls' fronts, less the depth of the
    pit between four wall particles (square pitch d_w, fronts on the wall plane: a bead of
    radius R resting in it reaches R - sqrt((R + r_w)^2 - d_w^2/2) + r_w past the plane, 0.09 d_p
    here) and 10 % of a radius (the soft contact's overlap); beads do reach the walls."""
    name, case, geo, frames, walls = wall_run
    par = geo["parameters"]
    z1 = par["length"]
    z0 = z1 - par["contraction_length"]
    b0, bc = par["width"], par["exit_ratio"] * par["width"]
    R, rw = par["d_p"] / 2, par["d_p"] / 4
    pit = R - (np.sqrt((R + rw) ** 2 - (2 * rw) ** 2 / 2) - rw)
    near, n_in = 0, 0
    for f in frames:
        if not len(f.data):
            continue
        c = {k: f.data[:, i] for i, k in enumerate(f.columns)}
        assert np.all(c["type"] == 1), "dumps hold the flowing beads only"
        s = np.clip((c["z"] - z0) / (z1 - z0), 0, 1)
        half = 0.5 * (b0 + s * (bc - b0))
        gap = half - (np.abs(c["x"]) + c["radius"])
        inside = c["z"] > z0
        n_in += int(inside.sum())
        assert np.all(gap > -pit - 0.1 * c["radius"]), \
            f"{name}: a bead passed a wall at t = {f.time}: {gap.min() * 1e6:.0f} um"
        assert np.all(c["y"] - c["radius"] > -0.1 * c["radius"])
        near += int(np.count_nonzero(inside & (gap < 0.1 * par["d_p"])))
    assert n_in > 0, f"{name}: no bead reached the contraction"
    assert near > 0, f"{name}: no bead touched the particle walls"


def test_coupling_leaves_the_wall_particles_out(wall_run):
    name, case, geo, frames, walls = wall_run
    if name != "chuteSlurry":
        pytest.skip("dry: no coupling")
    steps = diagnostics.table(case)
    assert len(steps["time"])
    coupled, atoms = int(steps["particles"][-1]), int(steps["demAtoms"][-1])
    assert atoms - coupled == len(walls), f"{name}: {atoms - coupled} atoms uncoupled"
