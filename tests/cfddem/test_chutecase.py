"""cfddem.chutecase: the geometry-derived DEM variables and the wall-particle options it
hands to meshes/make."""
from __future__ import annotations

import shutil

import pytest

from cfddem.foamcase import CASES

from cfddem import caselayer, chutecase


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


@pytest.mark.parametrize("start, planar", [(None, 1), (0.05, 0)])
def test_side_walls_are_planes_unless_a_narrow_exit_follows(case, start, planar):
    (case / "0").mkdir()
    geo = {"gravity": [0.0, -9.27, 3.19],
           "parameters": {"gate_height": 0.011, "height": 0.018, "d_p": 1e-3, "width": 0.06,
                          "length": 0.32, "contraction_length": 0.204, "exit_ratio": 0.417,
                          "contraction_start": start}}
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
    from meshes.foam import measure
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
