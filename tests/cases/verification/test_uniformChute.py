"""Uniform chute flow at the chute scenes' 19 deg (cases/verification/uniformChute: periodic,
no walls, a 5 d_p layer, the chute's beads and contact law, LIGGGHTS serial). The paper chose
19 deg so that the flow without the contraction is "as uniform as possible"; which floor gives
that is a property of the DEM model, measured here: on the smooth plane (mu = 0.344 =
tan 19 deg) the layer is still accelerating after 1.5 s, on a floor of d_p/2 particles (the
chute presets' floorParticles) it reaches a steady uniform flow. Steady: |du/dt| over the last
third below 0.05 m/s2 (1.6 % of g sin phi); accelerating: above 0.1 m/s2 and faster by half
than the steady layer."""
from __future__ import annotations

import json
import shutil

import pytest

from cfddem.foamcase import CASES, run


@pytest.fixture(scope="module")
def uniform(tmp_path_factory):
    case = tmp_path_factory.mktemp("uniform") / "uniformChute"
    shutil.copytree(CASES / "verification/uniformChute", case)
    out = run("NX=12 NZ=24 ./Allrun 1.5 0 0.5", cwd=case, timeout=900).stdout
    print(out)
    return json.loads((case / "post/summary.json").read_text())


def test_smooth_floor_keeps_accelerating(uniform):
    s = uniform["0"]
    assert s["state"] == "accelerating" and s["accel_last_third"] > 0.1
    assert s["u_end"] > 1.5 * uniform["0.5"]["u_end"]


def test_half_diameter_particle_floor_is_steady(uniform):
    s = uniform["0.5"]
    assert s["state"] == "steady" and abs(s["accel_last_third"]) < 0.05
    assert 0.1 < s["u_end"] < 1.0
