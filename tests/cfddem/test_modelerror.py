"""cfddem.modelerror: a model level against the DEM of the same set-up.

A shallow-model run is compared with itself posing as the DEM (errors exactly zero), and with
a DEM profile 10 % faster everywhere (u error 1/1.1 - 1 relative, Fr likewise); the inviscid
theory's row carries the regime of the DEM's entrance Froude number.
"""
from __future__ import annotations

import csv
import dataclasses
import json

import numpy as np
import pytest

from cfddem import theory
from cfddem.meshes.chute import PRESETS, Chute
from cfddem.modelerror import main
from cfddem.shallow import main as shallow
from cfddem.tables import read_table, write_table


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    out = tmp_path_factory.mktemp("me") / "shallow"
    assert shallow(["--friction", "coulomb", "--mu", "0.3", "--no-plot", "--out", str(out)]) == 0
    return out


def rows(path):
    with path.open() as f:
        return {r["level"]: r for r in csv.DictReader(f)}


def test_model_against_itself_and_a_faster_dem(model, tmp_path):
    prof, _ = read_table(model / "profile_coulomb.csv")
    same = tmp_path / "same.csv"
    write_table(same, prof, {})
    faster = dict(prof)
    faster["u"] = 1.1 * prof["u"]
    faster["Fr"] = 1.1 * prof["Fr"]
    fast = tmp_path / "fast.csv"
    write_table(fast, faster, {})
    for dem, err in ((same, 0.0), (fast, 1 / 1.1 - 1)):
        out = tmp_path / f"{dem.stem}-table.csv"
        assert main(["--dem", str(dem), "--ratio", "0.417", "--model", f"m={model}",
                     "--out", str(out)]) == 0
        r = rows(out)["m (coulomb)"]
        assert float(r["L1_rel_u"]) == pytest.approx(abs(err), abs=1e-3)
        assert float(r["L1_rel_Fr"]) == pytest.approx(abs(err), abs=1e-3)
        assert float(r["L1_rel_depth"]) == pytest.approx(0.0, abs=1e-9)
        assert float(r["cost_s"]) > 0
    t = rows(tmp_path / "same-table.csv")
    fr_in = np.nanmean(prof["Fr"][(prof["x/L"] >= -0.05) & (prof["x/L"] <= 0.05)])
    fr_gcos = fr_in / np.sqrt(np.cos(np.radians(19.0)))
    assert t["inviscid theory"]["regime"] == theory.predict(fr_gcos, 0.417).regime
    assert t["DEM"]["regime"] == t["m (coulomb)"]["regime"] or \
        t["m (coulomb)"]["regime"] == "reservoir"


def test_bad_input(tmp_path, capsys):
    assert main(["--dem", str(tmp_path / "none.csv"), "--ratio", "0.4", "--out",
                 str(tmp_path / "t.csv")]) == 2
    assert "none.csv" in capsys.readouterr().err


def test_geometry_gives_ratio_and_angle(model, tmp_path):
    """--geometry: the case's b_c/b_0 and inclination, the same table as typing them."""
    chute = Chute(**PRESETS["chute-wet"])
    (tmp_path / "case/dem/mesh").mkdir(parents=True)
    (tmp_path / "case/dem/mesh/geometry.json").write_text(json.dumps(
        {"family": "Chute", "parameters": dataclasses.asdict(chute)}))
    dem = model / "profile_coulomb.csv"
    typed, read = tmp_path / "typed.csv", tmp_path / "read.csv"
    assert main(["--dem", str(dem), "--ratio", "0.417", "--angle", "19", "--model",
                 f"m={model}", "--out", str(typed)]) == 0
    assert main(["--dem", str(dem), "--geometry", str(tmp_path / "case"), "--model",
                 f"m={model}", "--out", str(read)]) == 0
    strip = [{k: v for k, v in r.items() if k != "cost_s"} for r in rows(typed).values()]
    assert strip == [{k: v for k, v in r.items() if k != "cost_s"} for r in rows(read).values()]


def test_ratio_or_geometry_is_needed(model, tmp_path, capsys):
    assert main(["--dem", str(model / "profile_coulomb.csv"), "--out",
                 str(tmp_path / "t.csv")]) == 2
    assert "--ratio or --geometry" in capsys.readouterr().err
    assert main(["--dem", str(model / "profile_coulomb.csv"), "--geometry", str(tmp_path),
                 "--out", str(tmp_path / "t.csv")]) == 2
    assert "dem/mesh/geometry.json" in capsys.readouterr().err
