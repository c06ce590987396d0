"""What follows the chute's contraction (``exit``): the outlet, a straight exit of width b_c, or
the full width b_0 again past two wedges whose blunt back faces end the contraction."""
from __future__ import annotations

import math

import numpy as np
import pytest

from cfddem.meshes import params, wallparticles

# the Fig. 4 box with the contraction upstream of the outlet (0.07-0.274 m of 0.32 m)
WEDGES = dict(exit="wedges", contraction_start=0.07)


def test_exit_defaults_follow_the_contraction_start():
    assert params("chute-wet").exit_kind == "outlet"
    assert params("chute-wet", contraction_start=0.05).exit_kind == "straight"
    assert params("chute-wet", exit="outlet", contraction_start=0.116).exit_kind == "outlet"
    assert params("chute-wet", **WEDGES).exit_kind == "wedges"
    assert params("chute-wet", **WEDGES).side_walls_planar
    assert not params("chute-wet", contraction_start=0.05).side_walls_planar


@pytest.mark.parametrize("kw, name, text", [
    (dict(exit="wedge"), "exit", "must be one of outlet, straight, wedges"),
    (dict(exit="wedges"), "contraction_start", "give contraction_start"),
    (dict(exit="straight"), "contraction_start", "give contraction_start"),
    (dict(exit="wedges", contraction_start=0.116), "contraction_start", "at least d_p"),
    (dict(exit="outlet", contraction_start=0.05), "contraction_start", "upstream of it"),
    (dict(exit="wedges", contraction_start=0.07, exit_ratio=0.99), "exit_ratio", "back face"),
])
def test_bad_exit_names_the_parameter(kw, name, text):
    with pytest.raises(ValueError, match=rf"^{name}: .*{text}"):
        params("chute-wet", **kw)


def test_wedges_plan_stations_and_width():
    p = params("chute-wet", **WEDGES)
    prism = p.prism()
    z0, z1, b0, bc = 0.07, 0.274, p.width, p.exit_width
    assert sorted(set(np.round(prism.points[:, 0], 12))) == [0.0, z0, z1, p.length]
    # the section's corners at the wedges' back faces and at the outlet
    at = {z: sorted(np.round(prism.points[np.isclose(prism.points[:, 0], z), 1], 12))
          for z in (z1, p.length)}
    assert at[z1] == pytest.approx([-b0 / 2, -bc / 2, bc / 2, b0 / 2])
    assert at[p.length] == pytest.approx([-b0 / 2, -bc / 2, bc / 2, b0 / 2])
    z = np.array([0.0, z0, 0.5 * (z0 + z1), z1, z1 + 1e-6, p.length])
    assert 2 * p.half_width(z) == pytest.approx([b0, b0, 0.5 * (b0 + bc), bc, b0, b0])
    # inside the channel: beside the back face only downstream of it (the wedge is solid)
    x = 0.5 * (b0 + bc) / 2
    probe = np.array([[x, 0.005, z1 - 1e-4], [x, 0.005, z1 + 1e-4], [-x, 0.005, z1 + 1e-4],
                      [0.0, 0.005, z1 - 1e-4]])
    assert prism.contains(probe).tolist() == [False, True, True, True]


def test_wedges_mesh_is_full_width_downstream(built):
    """The OpenFOAM mesh's own points: past the back faces they reach x = +-b_0/2 (upstream of
    them, in the contraction, only +-b(z)/2)."""
    from foamlib import FoamFile

    p, r, case = built("chute-wet", **WEDGES)
    pts = np.asarray(FoamFile(case / "constant/polyMesh/points")[None], dtype=float)
    z1 = p.z_contraction_end
    down = pts[pts[:, 2] > z1 + 1e-9]
    assert down[:, 0].min() == pytest.approx(-p.width / 2, abs=1e-12)
    assert down[:, 0].max() == pytest.approx(p.width / 2, abs=1e-12)
    inside = pts[(pts[:, 2] > p.z_contraction_start + 1e-9) & (pts[:, 2] < z1 - 1e-9)]
    assert (np.abs(inside[:, 0]) <= p.half_width(inside[:, 2]) + 1e-12).all()
    assert r.summary["exact"]["patch_area"]["outlet"] == pytest.approx(p.width * p.height)


def test_wall_particles_cover_the_wedge_faces_and_their_blunt_ends():
    p = params("chute-wet", **WEDGES)
    prism = p.prism()
    d_w, H = 0.5 * p.d_p, p.height
    z1, b0, bc = p.z_contraction_end, p.width / 2, p.exit_width / 2
    faces = [f for f in prism.faces() if f.patch == "contractionWalls"]
    c = wallparticles.place(faces, d_w, layers=1)
    assert not prism.contains(c).any()                     # all behind the walls
    back = np.isclose(c[:, 2], z1 - 0.5 * d_w)             # the blunt ends' layer
    blunt = c[back]
    # each back face (|x| from b_c/2 to b_0/2, over the height: the opening and the gate
    # layers) tiled with one particle per d_w x d_w or a little more room (place's count)
    ends = [f for f in faces if np.allclose(f.corners[:, 2], z1)]
    assert len(ends) == 2 * len(prism.layer_names)
    per_side = sum(math.floor(np.linalg.norm(f.corners[1] - f.corners[0]) / d_w)
                   * math.floor(np.linalg.norm(f.corners[3] - f.corners[0]) / d_w)
                   for f in ends) // 2
    for side in (-1, 1):
        mine = blunt[np.sign(blunt[:, 0]) == side]
        assert len(mine) == per_side
        ax = np.abs(mine[:, 0])
        assert ax.min() - bc < d_w and b0 - ax.max() < d_w   # from the exit edge to the wall
        assert mine[:, 1].min() < d_w and H - mine[:, 1].max() < d_w
    # the slanted faces: tangent to the wall plane, between the wedge's two ends
    slanted = c[~back]
    assert len(slanted) == len(c) - 2 * per_side > 0
    assert (slanted[:, 2] > p.z_contraction_start - d_w).all() and (slanted[:, 2] < z1).all()
    theta = math.radians(p.wall_angle)
    gap = (np.abs(slanted[:, 0]) - p.half_width(slanted[:, 2])) * math.cos(theta)
    assert gap == pytest.approx(np.full(len(gap), 0.5 * d_w), abs=1e-9)
    # nothing behind the full-width walls downstream (those are not contraction walls)
    assert (c[:, 2] < z1).all()
