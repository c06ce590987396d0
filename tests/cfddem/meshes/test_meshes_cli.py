"""The command a case's Allrun calls: ``python -m cfddem.meshes <name> [key=value ...] --case DIR``
(``cfddem meshes``, ``cfddem-meshes``)."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from cfddem.closures import G


def make(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cfddem.meshes", *args], capture_output=True,
                          text=True, timeout=120)


def test_make_writes_the_case(openfoam, tmp_path):
    case = tmp_path / "case"
    r = make("constriction-small", "d_p=3e-3", "opening_to_particle=5", "--case", str(case),
             "--wall-particles", "constrictionWalls")
    assert r.returncode == 0, r.stderr
    dem = case / "dem" / "mesh"
    for name in ("points", "faces", "owner", "neighbour", "boundary"):
        assert (case / "constant" / "polyMesh" / name).is_file()
    for name in ("inlet", "outlet", "walls", "constrictionWalls", "frontAndBack", "allWalls"):
        assert (dem / f"{name}.stl").is_file()
        assert str(dem / f"{name}.stl") in r.stdout
    assert "checkMesh OK" in r.stdout and str(case / "constant" / "polyMesh") in r.stdout
    info = json.loads((dem / "geometry.json").read_text())
    assert info["parameters"]["opening"] == pytest.approx(0.015)
    assert info["gravity"] == [0.0, -G, 0.0]
    assert info["mesh"]["volume"] == pytest.approx(info["exact"]["volume"], rel=1e-9)
    data = (dem / "walls.data").read_text().splitlines()
    n = int(data[2].split()[0])
    assert data[2].endswith("atoms") and len(data) == data.index("Atoms") + 2 + n


@pytest.mark.parametrize("args, message", [
    (["chute-small", "exit_ratio=1.2"], "exit_ratio: b_c/b_0 must be < 1"),
    (["chute-small", "exit=wedges"], "contraction_start: exit wedges needs a section downstream"),
    (["chute-small", "exit=nozzle", "contraction_start=0.02"], "exit: must be one of"),
    (["constriction", "opening=0.002"], "opening: w = 0.002 m is not larger than a particle"),
    (["chute", "lenght=1"], "lenght: unknown parameter"),
    (["hopper"], "unknown geometry 'hopper'"),
    (["chute", "length"], "expected key=value"),
])
def test_make_rejects_bad_input(tmp_path, args, message):
    r = make(*args, "--case", str(tmp_path))
    assert r.returncode == 2 and message in r.stderr
    assert r.stderr.startswith("cfddem meshes: "), r.stderr
    assert not (tmp_path / "constant").exists()


@pytest.mark.parametrize("how", ["python -m", "cfddem"])
def test_make_lists_presets(how):
    """As the module and through the package's dispatcher (a subpackage's __main__)."""
    if how == "cfddem":
        exe = Path(sys.executable).with_name("cfddem")
        r = subprocess.run([exe, "meshes", "--list"], capture_output=True, text=True, timeout=120)
    else:
        r = make("--list")
    assert r.returncode == 0, r.stderr
    assert all(n in r.stdout for n in ("chute-dry", "chute-wet", "constriction-3d"))
