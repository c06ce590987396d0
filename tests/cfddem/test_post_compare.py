"""compare: known norms on a synthetic reference; malformed references name the line."""

import json
from pathlib import Path

import numpy as np
import pytest

from cfddem import compare as C
from cfddem.tables import read_table, write_table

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
    """cfddem.theory writes a reference in the schema; compare of the theory with itself = 0."""
    from cfddem import theory
    ref = tmp_path / "theory.csv"
    assert theory.main(["--fr", "2.0", "--ratio", "0.9", "--h0", "0.008", "--angle", "19",
                        "--origin", "0.3", "--length", "0.2", "--csv", str(ref)]) == 0
    series = C.read_reference(ref)
    d = next(s for s in series if s.quantity == "depth" and s.coordinate == "z")
    prof = {"z": d.position, "depth": d.value}
    rows = C.compare(prof, [d])
    assert rows[0]["max"] == 0.0 and rows[0]["n"] == d.position.size


# ---- the chute scenes' reference folders: template, the paper's numbers, regime ----

CASES = Path(__file__).resolve().parents[2] / "cases"
PAPER = {"chuteDry": (2.5, 0.96), "chuteSlurry": (1.4, 0.35)}


@pytest.mark.parametrize("scene", sorted(PAPER))
def test_scene_reference_folders(scene):
    """Each chute scene ships a template (no rows: skipped) and the paper's Fr numbers at the
    contraction's entrance and end (x/L = 0, 1), source 'chute paper, section 3.2'."""
    ref = CASES / scene / "reference"
    assert C.read_reference(ref / "template.csv", allow_empty=True) == []
    with pytest.raises(C.ReferenceError, match="no data rows"):
        C.read_reference(ref / "template.csv")
    (s,) = C.read_reference(ref / "paper.csv")
    assert (s.quantity, s.coordinate, s.source) == ("Fr", "x/L", "chute paper, section 3.2")
    np.testing.assert_array_equal(s.position, [0.0, 1.0])
    np.testing.assert_array_equal(s.value, PAPER[scene])
    series, notes = C.load_references([], [ref])
    assert len(series) == 1 and len(notes) == 1 and "template" in notes[0]
    assert (ref / "convert").stat().st_mode & 0o111


def _xl_profile(tmp_path, fr0=2.0, fr1=1.0, angle=19.0):
    xl = np.linspace(-0.5, 1.0, 16)
    fr = np.interp(xl, [0.0, 1.0], [fr0, fr1])
    p = tmp_path / "profiles.csv"
    write_table(p, {"z": 0.05 + 0.1 * xl, "x/L": xl, "Fr": fr,
                    "Fr_gcos": fr / np.sqrt(np.cos(np.radians(angle))),
                    "depth": np.full(xl.size, 0.004)},
                {"stream_axis": "z", "angle_deg": str(angle), "contraction_start": "0.05",
                 "contraction_end": "0.15"})
    return p


@pytest.mark.parametrize("scene", sorted(PAPER))
def test_reference_dir_norms_overlays_and_regime(tmp_path, scene):
    """compare --reference-dir on a scene's folder: norms of the paper's series against a
    synthetic run, the overlay PNG, and the shallow-flow theory's regime for the run's and the
    paper's upstream Froude numbers (Fr -> Fr_gcos with the run's inclination)."""
    from cfddem import theory
    fr0, fr1 = PAPER[scene]
    prof = _xl_profile(tmp_path, fr0 + 0.1, fr1 - 0.2)
    out = tmp_path / "post"
    assert C.main([str(prof), "--reference-dir", str(CASES / scene / "reference"),
                   "--ratio", "0.417", "--out", str(out), "--label", scene]) == 0
    (row,) = json.loads((out / "norms.json").read_text())
    assert (row["source"], row["quantity"], row["coordinate"], row["n"]) == \
        ("chute paper, section 3.2", "Fr", "x/L", 2)
    assert row["L1"] == pytest.approx(0.15) and row["max"] == pytest.approx(0.2)
    assert (out / "overlay_Fr_x_over_L.png").stat().st_size > 5000
    reg = json.loads((out / "regime.json").read_text())
    assert reg["ratio"] == 0.417
    by = {r["source"]: r for r in reg["regimes"]}
    assert set(by) == {"run", "chute paper, section 3.2"}
    c19 = np.sqrt(np.cos(np.radians(19.0)))
    for src, fr in (("run", fr0 + 0.1), ("chute paper, section 3.2", fr0)):
        r = by[src]
        assert r["Fr_upstream"] == pytest.approx(fr)
        assert r["Fr_gcos_upstream"] == pytest.approx(fr / c19)
        p = theory.predict(fr / c19, 0.417)
        assert r["regime"] == p.regime and r["b_crit"] == pytest.approx(p.b_crit)
    # the theory chokes both of the paper's flows at b_c/b_0 = 0.417
    assert by["chute paper, section 3.2"]["regime"] == "reservoir"


def test_reference_dir_with_only_a_template_compares_nothing(tmp_path, capsys):
    d = tmp_path / "reference"
    d.mkdir()
    (d / "template.csv").write_text("# fill me\n" + HEADER)
    prof = _xl_profile(tmp_path)
    assert C.main([str(prof), "--reference-dir", str(d), "--out", str(tmp_path / "o")]) == 0
    err = capsys.readouterr().err
    assert "template" in err and "nothing compared" in err
    assert not (tmp_path / "o" / "norms.csv").exists()
    # a malformed file in the folder is still an error naming the line
    (d / "bad.csv").write_text(HEADER + "Fr,x/L,1,1,,a\nFr,x/L,0,1,,a\n")
    assert C.main([str(prof), "--reference-dir", str(d), "--out", str(tmp_path / "o")]) == 2
    assert f"{d / 'bad.csv'}:3:" in capsys.readouterr().err
