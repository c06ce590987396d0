"""compare: known norms on a synthetic reference; malformed references name the line."""

import json

import numpy as np
import pytest

from scripts import compare as C
from scripts.tables import read_table, write_table

HEADER = "quantity,coordinate,position,value,uncertainty,source\n"


@pytest.fixture
def run_profile(tmp_path):
    z = np.linspace(0.0, 1.0, 11)
    p = tmp_path / "profiles.csv"
    write_table(p, {"z": z, "depth": 2 * z + 1, "u": np.full(z.size, 0.5)}, {"stream_axis": "z"})
    return p


# reference positions, errors added to the run's (linear) depth, expected norms
NORM_CASES = [
    ([0.05, 0.5, 0.95], [0.1, -0.1, 0.1], {"n": 3, "L1": 0.1, "L2": 0.1, "max": 0.1}),
    ([0.1, 0.2, 0.3, 0.4], [0.0, 0.3, 0.0, -0.4],
     {"n": 4, "L1": 0.175, "L2": np.sqrt(0.25 / 4), "max": 0.4}),
    ([-0.5, 0.25, 0.75, 1.5], [9.0, 0.2, 0.2, 9.0], {"n": 2, "n_outside": 2, "L1": 0.2,
                                                     "max": 0.2}),
]


@pytest.mark.parametrize("pos,err,expected", NORM_CASES)
def test_norms_on_synthetic_reference(tmp_path, run_profile, pos, err, expected):
    ref = tmp_path / "ref.csv"
    lines = [f"depth,z,{x},{(2 * x + 1) - e},0.1,synthetic\n" for x, e in zip(pos, err)]
    ref.write_text("# a synthetic reference\n" + HEADER + "".join(lines))
    prof, _ = read_table(run_profile)
    rows = C.compare(prof, C.read_reference(ref))
    assert len(rows) == 1
    for k, v in expected.items():
        assert rows[0][k] == pytest.approx(v, rel=1e-9, abs=1e-12), k


def test_command_writes_norms_and_overlays(tmp_path, run_profile):
    ref = tmp_path / "ref.csv"
    ref.write_text(HEADER + "depth,z,0.1,1.3,,A\ndepth,z,0.2,1.4,,A\nu,z,0.5,0.4,0.05,B\n")
    out = tmp_path / "cmp"
    assert C.main([str(run_profile), str(ref), "--out", str(out)]) == 0
    rows = json.loads((out / "norms.json").read_text())
    assert {(r["source"], r["quantity"]) for r in rows} == {("A", "depth"), ("B", "u")}
    b = next(r for r in rows if r["source"] == "B")
    assert b["L1"] == pytest.approx(0.1) and b["chi2"] == pytest.approx(4.0)
    assert (out / "norms.csv").read_text().startswith("source,quantity,coordinate,n")
    assert (out / "overlay_depth_z.png").stat().st_size > 1000


# (file body, line number in the message, fragment of the message)
MALFORMED = [
    ("quantity,coordinate,value\ndepth,z,1\n", 1, "lacks required column(s) position"),
    ("# comment\nquantity,position,value\n", 2, "coordinate"),
    (HEADER + "depth,z,0.1,1.0,,s\ndepth,z,abc,1.0,,s\n", 3, "'position' is not a number"),
    (HEADER + "depth,z,0.1,1.0,,s\ndepth,z,0.2,nan,,s\n", 3, "not finite"),
    (HEADER + "depth,z,0.1,1.0,,s\ndepth,z,0.3,1.0,,s\ndepth,z,0.2,1.0,,s\n", 4, "sorted"),
    (HEADER + "depth,z,0.1,1.0,,s\ndepth,z,0.1,1.0,,s\n", 3, "sorted"),
    (HEADER + "depth,z,0.1,1.0\n", 2, "4 cells but the header has 6"),
    (HEADER + "depth,z,0.1,1.0,-1,s\n", 2, "negative uncertainty"),
    (HEADER + ",z,0.1,1.0,,s\n", 2, "empty 'quantity'"),
    ("", 1, "empty reference file"),
]


@pytest.mark.parametrize("body,line,fragment", MALFORMED)
def test_malformed_reference_names_the_line(tmp_path, body, line, fragment):
    ref = tmp_path / "bad.csv"
    ref.write_text(body)
    with pytest.raises(C.ReferenceError) as exc:
        C.read_reference(ref)
    msg = str(exc.value)
    assert msg.startswith(f"{ref}:{line}:"), msg
    assert fragment in msg


def test_unsorted_series_are_checked_per_series(tmp_path):
    ref = tmp_path / "ok.csv"
    ref.write_text(HEADER + "depth,z,0.5,1,,a\nu,z,0.1,1,,a\ndepth,z,0.6,1,,a\ndepth,z,0.1,1,,b\n")
    assert len(C.read_reference(ref)) == 3


def test_command_reports_errors(tmp_path, run_profile, capsys):
    ref = tmp_path / "bad.csv"
    ref.write_text(HEADER + "depth,z,0.2,1,,a\ndepth,z,0.1,1,,a\n")
    assert C.main([str(run_profile), str(ref), "--out", str(tmp_path / "o")]) == 2
    assert f"{ref}:3:" in capsys.readouterr().err
    ref.write_text(HEADER + "height,z,0.2,1,,a\n")
    assert C.main([str(run_profile), str(ref), "--out", str(tmp_path / "o")]) == 2
    assert "no column 'height'" in capsys.readouterr().err


def test_series_in_absent_coordinates_are_skipped(tmp_path, run_profile):
    ref = tmp_path / "two.csv"
    ref.write_text(HEADER + "depth,z,0.1,1.2,,a\ndepth,x/L,0.1,1.2,,a\n")
    prof, _ = read_table(run_profile)
    with pytest.warns(UserWarning, match=r"two.csv:3: .*no column 'x/L'"):
        rows = C.compare(prof, C.read_reference(ref))
    assert len(rows) == 1 and rows[0]["coordinate"] == "z"


def test_theory_reference_round_trip(tmp_path):
    """scripts.theory writes a reference in the schema; compare of the theory with itself = 0."""
    from scripts import theory
    ref = tmp_path / "theory.csv"
    assert theory.main(["--fr", "2.0", "--ratio", "0.9", "--h0", "0.008", "--angle", "19",
                        "--origin", "0.3", "--length", "0.2", "--csv", str(ref)]) == 0
    series = C.read_reference(ref)
    d = next(s for s in series if s.quantity == "depth" and s.coordinate == "z")
    prof = {"z": d.position, "depth": d.value}
    rows = C.compare(prof, [d])
    assert rows[0]["max"] == 0.0 and rows[0]["n"] == d.position.size
