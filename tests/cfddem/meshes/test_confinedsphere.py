"""cfddem.meshes.confinedsphere: the sphere-in-pipe meshes of cases/verification/confinedSphere."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from cfddem.meshes.confinedsphere import ConfinedSphere


def _make(case: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cfddem.meshes", *args, "--case", str(case)],
                          capture_output=True, text=True)


@pytest.mark.parametrize("n", [2, 4])
def test_represented_pipe_is_all_hex_with_d_over_n_core_cells(tmp_path, n):
    r = _make(tmp_path, "confined-sphere", f"cells_per_d={n}", "upstream=2", "downstream=2")
    assert r.returncode == 0, r.stderr
    g = json.loads((tmp_path / "constant" / "geometry.json").read_text())
    assert set(g["cells"]) == {"hexahedron"}
    # core square 2n x 2n, four O-grid blocks 2n x nrad, 4n layers
    nrad = max(1, round((0.02 - 0.01 * (1 + math.sqrt(2)) / 2) / (0.01 / n)))
    assert g["n_cells"] == (4 * n * n + 4 * 2 * n * nrad) * 4 * n
    assert g["checkMesh_ok"] and g["patches"] == {"inlet": "patch", "outlet": "patch",
                                                   "pipeWall": "wall"}


def test_resolved_pipe_has_a_sphere_wall(tmp_path):
    r = _make(tmp_path, "confined-sphere-resolved", "cells_per_d=2", "surface_cells_per_d=6",
              "wake_length=0", "upstream=2", "downstream=2", "wall_type=patch")
    assert r.returncode == 0, r.stderr
    g = json.loads((tmp_path / "constant" / "geometry.json").read_text())
    assert g["patches"] == {"inlet": "patch", "outlet": "patch", "pipeWall": "patch",
                            "sphere": "wall"}
    assert "sphere" in (tmp_path / "constant" / "polyMesh" / "boundary").read_text()


@pytest.mark.parametrize("kw, name", [({"blockage": 0.6}, "blockage"), ({"cells_per_d": 2.5}, "cells_per_d"),
                                      ({"upstream": 0.5}, "upstream"), ({"wall_type": "slip"}, "wall_type"),
                                      ({"upstream": 1.25, "cells_per_d": 2}, "upstream")])
def test_bad_parameters_are_named(kw, name):
    with pytest.raises(ValueError, match=name):
        ConfinedSphere(**kw)


def test_bad_parameter_on_the_command_line_exits_2(tmp_path):
    r = _make(tmp_path, "confined-sphere", "blockage=0.9")
    assert r.returncode == 2 and "blockage" in r.stderr
