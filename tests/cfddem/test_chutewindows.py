"""cfddem.chutewindows: the chute's answer (Fr and depth at the contraction's entrance and end)
by time window of a case's own dumps, and the change from one window to the next."""
from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from cfddem import chutewindows
from cfddem.closures import G
from cfddem.dump import write_dump
from cfddem.foamcase import CASES
from cfddem.tables import read_table
from pp_synth import steady_stream

EVERY = 400                # a dump every 0.01 s
N, H, W, LEN = 3000, 4e-3, 0.02, 0.2     # beads, layer height, width, length [m]
Z0, L = 0.05, 0.1          # the contraction: x/L = (z - 0.05) / 0.1


def _case(tmp_path, speeds):
    """A chuteDry case folder with dumps of a uniform stream, 50 frames (0.5 s) per speed."""
    case = tmp_path / "chute"
    shutil.copytree(CASES / "chuteDry/constant", case / "constant")
    (case / "dem/mesh").mkdir(parents=True)
    (case / "dem/mesh/geometry.json").write_text(json.dumps({"parameters": {
        "inclination": 19.0, "length": LEN, "contraction_length": L, "contraction_start": Z0}}))
    (case / "dem/out").mkdir()
    step = 0
    for i, u in enumerate(speeds):
        for fr in steady_stream(50, N, u, [-W / 2, 0, 0], [W / 2, H, LEN], seed=i):
            fr.timestep = step
            write_dump(case / f"dem/out/dump.{step}.liggghts", [fr], precision=8)
            step += EVERY
    return case


def test_a_steady_stream_does_not_move_and_a_slower_one_is_seen(tmp_path):
    """0.5 s at 0.5 m/s, then 0.5 s at 0.25 m/s (dumps to 0.99 s): three whole 0.25 s windows;
    the first two agree, Fr is u / sqrt(g h) with the depth the window reports, and the third
    (the slow stream) has half the Fr at the same depth, its change shown as such."""
    case = _case(tmp_path, [0.5, 0.25])
    assert chutewindows.main(["--case", str(case), "--window", "0.25"]) == 0
    rows, _ = read_table(case / "post/windows.csv")
    assert list(rows["t_start_s"]) == pytest.approx([0.0, 0.25, 0.5])   # 0.75-1.0 not whole
    assert set(rows["frames"]) == {26}            # both ends included
    for where in ("entrance", "end"):
        h = 1e-3 * rows[f"depth_{where}_mm"]
        u = np.array([0.5, 0.5, 0.25])
        assert rows[f"Fr_{where}"] == pytest.approx(u / np.sqrt(G * h), rel=0.05)
    assert abs(rows["dFr_end"][1]) < 0.03 * rows["Fr_end"][0]
    assert rows["Fr_end"][2] == pytest.approx(rows["Fr_end"][1] / 2, rel=0.05)
    assert rows["dFr_end"][2] == pytest.approx(-rows["Fr_end"][1] / 2, rel=0.1)
    assert np.isnan(rows["dFr_end"][0])
    assert rows["beads"] == pytest.approx([N] * 3, rel=0.01)


@pytest.mark.parametrize("edit, words", [
    ("no-dumps", ["dem/out", "no dump"]),
    ("no-geometry", ["geometry.json", "not found", "Allrun"]),
    ("no-rhop", ["couplingProperties", "dem/variables/rhop"]),
    ("bad-window", ["--window", "must be positive"]),
], ids=lambda v: v if isinstance(v, str) else None)
def test_bad_input_names_what_is_missing(tmp_path, capsys, edit, words):
    case = _case(tmp_path, [0.5])
    args = ["--case", str(case)]
    if edit == "no-dumps":
        shutil.rmtree(case / "dem/out")
        (case / "dem/out").mkdir()
    elif edit == "no-geometry":
        (case / "dem/mesh/geometry.json").unlink()
    elif edit == "no-rhop":
        cp = case / "constant/couplingProperties"
        cp.write_text(cp.read_text().replace("rhop", "rhoq"))
    else:
        args += ["--window", "0"]
    assert chutewindows.main(args) == 1
    err = capsys.readouterr().err
    for w in words:
        assert w in err, err
