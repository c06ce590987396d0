"""cfddem.chutecase: the geometry-derived DEM variables and the wall-particle options it
hands to cfddem meshes."""
from __future__ import annotations

import shutil

import pytest

from cfddem import caselayer, chutecase
from cfddem.foamcase import CASES


@pytest.fixture
def case(tmp_path):
    c = tmp_path / "chuteDry"
    shutil.copytree(CASES / "chuteDry/constant", c / "constant")
    return c


def test_no_wall_particles_by_default(case):
    assert chutecase.wall_particle_args(case, {"d_p": 1e-3}) == []


def test_wall_particles_are_half_a_bead_heavy_type_2_in_the_dem_box(case):
    caselayer.set_entry(case / chutecase.COUPLING, "dem/variables/wallParticles", 1)
    a = chutecase.wall_particle_args(case, {"d_p": 2e-3})
    opt = dict(zip(a[::2], a[1::2]))
    assert opt["--wall-particles"] == "contractionWalls"
    assert float(opt["--d-w"]) == pytest.approx(1e-3)                  # d_w = d_p/2 (Table 1)
    assert float(opt["--wall-density"]) == pytest.approx(2500 * chutecase.WALL_DENSITY_FACTOR)
    assert opt["--wall-type"] == "2" and opt["--atom-types"] == "2"
    assert float(opt["--box-pad"]) == chutecase.DEM_BOX_PAD


def test_bad_switch_names_the_file_and_key(case):
    caselayer.set_entry(case / chutecase.COUPLING, "dem/variables/wallParticles", 2)
    with pytest.raises(ValueError, match=r"couplingProperties: dem/variables/wallParticles "
                                         r"must be 0 or 1"):
        chutecase.wall_particle_args(case, {"d_p": 1e-3})


@pytest.mark.parametrize("start, exit, planar", [(None, None, 1), (0.05, None, 0),
                                                 (0.05, "straight", 0), (0.05, "wedges", 1)])
def test_side_walls_are_planes_unless_a_narrow_exit_follows(case, start, exit, planar):
    (case / "0").mkdir()
    geo = {"gravity": [0.0, -9.27, 3.19],
           "parameters": {"gate_height": 0.011, "height": 0.018, "d_p": 1e-3, "width": 0.06,
                          "length": 0.32, "contraction_length": 0.204, "exit_ratio": 0.417,
                          "contraction_start": start, "exit": exit}}
    chutecase.sync_geometry(case, geo)
    var = caselayer.read(case / chutecase.COUPLING)["dem"]["variables"]
    assert var["sidePlanar"] == planar and var["b0"] == pytest.approx(0.06)
    z0 = 0.32 - 0.204 if start is None else start
    assert var["contractionStart"] == pytest.approx(z0)
    assert var["contractionEnd"] == pytest.approx(z0 + 0.204)
    assert var["bc"] == pytest.approx(0.417 * 0.06)


def test_permeable_walls_need_wall_particles(case):
    caselayer.set_entry(case / chutecase.COUPLING, "dem/variables/permeableWalls", 1)
    with pytest.raises(ValueError, match=r"couplingProperties: dem/variables/permeableWalls 1 "
                                         r"needs wallParticles 1"):
        chutecase.make_mesh(case, {"d_p": 1e-3})


def test_permeable_walls_mesh_the_fluid_as_the_box(tmp_path):
    """permeableWalls 1: the fluid mesh's volume is the whole box's (b_0 h l, to the box
    exit ratio), while the DEM's geometry and wall particles are the contraction's."""
    import json

    from cfddem.meshes.foam import measure
    c = tmp_path / "chuteSlurry"
    for d in ("constant", "system"):
        shutil.copytree(CASES / "chuteSlurry" / d, c / d)
    caselayer.set_entries(c / chutecase.COUPLING, {"dem/variables/wallParticles": 1,
                                                   "dem/variables/permeableWalls": 1})
    mesh = {"length": 0.05, "width": 0.02, "height": 0.01, "contraction_length": 0.03,
            "exit_ratio": 0.5, "gate_height": 0.006, "d_p": 1e-3}
    geo = chutecase.make_mesh(c, mesh)
    assert geo["parameters"]["exit_ratio"] == 0.5
    assert (c / "dem/mesh/walls.data").stat().st_size > 0
    box = 0.05 * 0.02 * 0.01
    cut = box - 0.5 * 0.03 * (1 - 0.5) * 0.02 * 0.01        # the two wedges the walls cut out
    vol = measure(c).volume
    assert vol == pytest.approx(box, rel=2 * (1 - chutecase.BOX_EXIT_RATIO))
    assert json.loads((c / "dem/fluidBox/geometry.json").read_text())["exact"]["volume"] \
        == pytest.approx(vol, rel=1e-9)
    assert vol > cut * 1.05


def test_permeable_walls_with_wedges_mesh_the_box_and_wall_the_blunt_ends(tmp_path):
    """exit wedges with permeableWalls 1: the fluid is the box (its exit straight at the box
    ratio, no sliver of a back face), the DEM's geometry has the wedges, and wall particles sit
    behind their blunt back faces (z just upstream of the contraction's end)."""
    import json

    import numpy as np

    from cfddem.meshes.foam import measure
    c = tmp_path / "chuteSlurry"
    for d in ("constant", "system"):
        shutil.copytree(CASES / "chuteSlurry" / d, c / d)
    caselayer.set_entries(c / chutecase.COUPLING, {"dem/variables/wallParticles": 1,
                                                   "dem/variables/permeableWalls": 1})
    mesh = {"length": 0.05, "width": 0.02, "height": 0.01, "contraction_length": 0.03,
            "contraction_start": 0.01, "exit": "wedges", "exit_ratio": 0.5,
            "gate_height": 0.006, "d_p": 1e-3}
    geo = chutecase.make_mesh(c, mesh)
    assert geo["parameters"]["exit"] == "wedges"
    fluid = json.loads((c / "dem/fluidBox/geometry.json").read_text())["parameters"]
    assert fluid["exit"] == "straight" and fluid["contraction_start"] == 0.01
    assert measure(c).volume == pytest.approx(0.05 * 0.02 * 0.01,
                                              rel=2 * (1 - chutecase.BOX_EXIT_RATIO))
    lines = (c / "dem/mesh/walls.data").read_text().splitlines()
    atoms = np.array([[float(v) for v in r.split()[4:7]]
                      for r in lines[lines.index("Atoms") + 2:] if r.strip()])
    d_w = 0.5e-3
    blunt = atoms[np.isclose(atoms[:, 2], 0.04 - 0.5 * d_w)]
    assert len(blunt) > 0 and (np.abs(blunt[:, 0]) > 0.005).all()   # between b_c/2 and b_0/2
    assert np.abs(blunt[:, 0]).max() < 0.01


# the preset's split, ranks asked for, the split used: the cuts across the width the preset
# has where the ranks divide by them, the rest along the stream
RANKS = [
    ((2, 1, 8), 16, [2, 1, 8]),
    ((2, 1, 8), 2, [2, 1, 1]),
    ((2, 1, 8), 4, [2, 1, 2]),
    ((2, 1, 8), 3, [1, 1, 3]),
    ((1, 1, 8), 2, [1, 1, 2]),
    ((1, 1, 2), 1, [1, 1, 1]),
    ((4, 1, 1), 6, [2, 1, 3]),
]


@pytest.mark.parametrize("split, ranks, want", RANKS)
def test_ranks_keep_the_presets_split(split, ranks, want):
    n = chutecase.decomposition(split, ranks)
    assert n == want
    assert n[0] * n[1] * n[2] == ranks


def test_zero_ranks_is_refused():
    with pytest.raises(ValueError, match="at least 1"):
        chutecase.decomposition((1, 1, 2), 0)


def test_an_end_time_below_one_coupling_interval_is_refused(case):
    """mode dry couples every 0.01 s: endTime 0.005 ran no step and wrote nothing, and the
    Allrun failed later in reconstructPar ("No times selected")."""
    shutil.copytree(CASES / "chuteDry/system", case / "system")
    caselayer.set_entry(case / "system/controlDict", "endTime", 0.005)
    with pytest.raises(ValueError, match=r"controlDict: endTime 0.005 is shorter than one "
                                         r"coupling interval \(deltaT 0.01"):
        chutecase.check_run_length(case)
    caselayer.set_entry(case / "system/controlDict", "endTime", 0.01)
    chutecase.check_run_length(case)


def test_subdomains_are_the_presets_else_the_cases(case):
    """What a SLURM job runs on outside a job (slurm.sh): a one-line decomposeParDict block of
    the preset counts (an awk on lines missed it), a preset without one takes the case's."""
    shutil.copytree(CASES / "chuteDry/system", case / "system")
    (case / "presets").mkdir()
    (case / "presets/four").write_text(
        'FoamFile { version 2.0; format ascii; class dictionary; object four; }\n'
        '"system/decomposeParDict" { numberOfSubdomains 4; coeffs { n (1 1 4); } }\n')
    (case / "presets/none").write_text(
        'FoamFile { version 2.0; format ascii; class dictionary; object none; }\n'
        '"system/controlDict" { endTime 1; }\n')
    assert chutecase.subdomains(case, "four") == 4
    assert chutecase.subdomains(case, "none") == caselayer.read(
        CASES / "chuteDry/system/decomposeParDict")["numberOfSubdomains"]
    with pytest.raises(FileNotFoundError, match="preset 'fuor' not found"):
        chutecase.subdomains(case, "fuor")
