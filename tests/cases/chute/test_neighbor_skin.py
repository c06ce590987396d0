"""The chute's DEM neighbour skin (dem.variables ``neighborSkin``, in d_p, cases/chuteShared/in.liggghts):
the value reaches LIGGGHTS's ``neighbor`` command as a length, the default is the input's own
when a case sets none, and a skin that is not positive stops the run at its start naming the
file and the key. DEM alone (chuteDry, mode dry) in a short chute, one coupling interval (400 steps)."""
from __future__ import annotations

import re

import pytest

from cfddem.caselayer import remove_entry
from cfddem.foamcase import copy_case, run

PRESET = """FoamFile { version 2.0; format ascii; class dictionary; object test; }
mesh { length 0.05; width 0.015; height 0.018; contraction_length 0.01; exit_ratio 0.99;
       gate_height 0.011; inclination 19; d_p 0.001; }
"system/controlDict" { endTime 0.01; writeInterval 0.01; }
"constant/couplingProperties" { dem { variables { dumpEvery 200; %s } } }
"""


def chute(tmp_path, variables: str):
    case = copy_case("chuteDry", tmp_path)
    (case / "presets/test").write_text(PRESET % variables)
    return case


def neighbor_command(case) -> str:
    """The neighbor command LIGGGHTS ran (its echo with the variables expanded)."""
    found = re.findall(r"(?m)^neighbor\s+([-+0-9.eE]+)\s+bin\s*$",
                       (case / "log.liggghts.full").read_text())
    assert found, "no expanded neighbor command in log.liggghts.full"
    return found[-1]


@pytest.mark.parametrize("skin", [0.8, None], ids=["set", "default"])
def test_the_skin_reaches_liggghts_in_metres(tmp_path, skin):
    case = chute(tmp_path, f"neighborSkin {skin};" if skin is not None else "")
    if skin is None:    # a case without the entry gets the input's default, 0.3 d_p
        remove_entry(case / "constant/couplingProperties", "dem/variables/neighborSkin")
    proc = run(["./Allrun", "test"], cwd=case, timeout=300, check=False)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-2000:]
    assert float(neighbor_command(case)) == pytest.approx((skin or 0.3) * 1e-3, rel=1e-12)


@pytest.mark.parametrize("skin", [0, -0.2])
def test_a_skin_that_is_not_positive_is_an_error(tmp_path, skin):
    case = chute(tmp_path, f"neighborSkin {skin};")
    proc = run(["./Allrun", "test"], cwd=case, timeout=300, check=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert re.search(r"constant/couplingProperties: dem/variables/neighborSkin \S+ must be "
                     r"positive", text), text[-2000:]
