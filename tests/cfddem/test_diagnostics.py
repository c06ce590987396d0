"""cfddem.diagnostics reads libcoupling's table of coupling steps and its timing summary:
the folders of a restarted run joined in time order (a restart redoes the steps after its
start time, so an earlier folder's rows end there), and a file without the header naming
the columns is an error naming the file."""
from __future__ import annotations

import json

import numpy as np
import pytest

from cfddem import diagnostics

HEADER = "# " + " ".join(diagnostics.STEP_COLUMNS + diagnostics.STAGE_COLUMNS)


def write_table(case, start, times, atoms):
    d = case / "postProcessing" / "coupling" / start
    d.mkdir(parents=True)
    ncol = len(diagnostics.STEP_COLUMNS) + len(diagnostics.STAGE_COLUMNS)
    rows = []
    for t in times:
        row = [0.0] * ncol
        row[0], row[1] = t, atoms
        rows.append(" ".join(repr(x) for x in row))
    (d / "coupling.dat").write_text("# a title line\n" + HEADER + "\n" + "\n".join(rows) + "\n")
    return d


def test_restart_folders_joined_in_time_order(tmp_path):
    # the first run was killed after 0.5 s; the restart went on from its checkpoint at 0.3 s
    write_table(tmp_path, "0", [0.1, 0.2, 0.3, 0.4, 0.5], atoms=10)
    d = write_table(tmp_path, "0.3", [0.4, 0.5, 0.6], atoms=20)
    (d / "timing.json").write_text(json.dumps({"wallTime": 2.0, "coupling": {"seconds": 0.5},
                                               "stages": {"DEM": {"seconds": 1.5}}}))
    t = diagnostics.table(tmp_path)
    assert t["time"] == pytest.approx([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    assert list(t["demAtoms"]) == [10, 10, 10, 20, 20, 20]   # 0.4, 0.5 from the restart
    assert set(t) == set(diagnostics.STEP_COLUMNS + diagnostics.STAGE_COLUMNS)
    assert diagnostics.stage_shares(tmp_path) == {"DEM": 1.5, "coupling": 0.5, "wall": 2.0}


def test_folder_order_is_numeric(tmp_path):
    write_table(tmp_path, "5e-05", [6e-05, 7e-05], atoms=1)
    write_table(tmp_path, "0.0001", [0.00011], atoms=2)   # sorts before 5e-05 as text
    t = diagnostics.table(tmp_path)
    assert np.all(np.diff(t["time"]) > 0)
    assert list(t["demAtoms"]) == [1, 1, 2]


def test_missing_and_bad_input_name_the_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="postProcessing/coupling"):
        diagnostics.table(tmp_path)
    d = tmp_path / "postProcessing" / "coupling" / "0"
    d.mkdir(parents=True)
    (d / "coupling.dat").write_text("# time something else\n0 1\n")
    with pytest.raises(ValueError, match=r"coupling\.dat: no header line"):
        diagnostics.table(tmp_path)
    with pytest.raises(FileNotFoundError, match="timing.json"):
        diagnostics.timing(tmp_path)
