"""digitized: two-column digitizer files -> the compare schema (scaled, sorted), then compared."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cfddem import compare as C
from cfddem import digitized as D
from cfddem.tables import read_table, write_table

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("body", [
    "x,y\n3,8.0\n1,6.5\n2,7.0\n",                    # header, comma, unsorted
    "# WebPlotDigitizer\n3;8,0\n1;6,5\n2;7\n",       # semicolon, decimal comma
    "3\t8\n\n1\t6.5\n2\t7.0\n",                       # tab, blank line
    "3 8.0\n1   6.5\n2 7.0\n",                        # blanks
    "3 8,0\n1 6,5\n2 7\n",                            # blanks, decimal comma
])
def test_formats_scaled_and_sorted(tmp_path, body):
    src = tmp_path / "points.txt"
    src.write_text(body)
    out = tmp_path / "ref.csv"
    assert D.main([str(src), "--quantity", "depth", "--coordinate", "z", "--x-scale", "0.01",
                   "--y-scale", "0.001", "--x-offset", "0.1", "--source", "Fig. 3b, digitized",
                   "-o", str(out)]) == 0
    (s,) = C.read_reference(out)
    assert (s.quantity, s.coordinate, s.source) == ("depth", "z", "Fig. 3b, digitized")
    np.testing.assert_allclose(s.position, [0.11, 0.12, 0.13])
    np.testing.assert_allclose(s.value, [0.0065, 0.007, 0.008])
    assert s.uncertainty is None
    assert out.read_text().splitlines()[0] == ",".join(C.REQUIRED + C.OPTIONAL)


def test_duplicates_uncertainty_append(tmp_path, capsys):
    src = tmp_path / "a.csv"
    src.write_text("0.5, 1.0\n0.0, 2.0\n0.5, 3.0\n")
    out = tmp_path / "ref.csv"
    out.write_text("# my references\n" + "quantity,coordinate,position,value,uncertainty,source\n"
                   "Fr,x/L,0,2.5,,paper\n")
    args = [str(src), "--quantity", "alpha", "--coordinate", "x/L", "--source", "B",
            "--uncertainty", "0.05", "-o", str(out), "--append"]
    assert D.main(args) == 0
    assert "averaged" in capsys.readouterr().err
    assert out.read_text().startswith("# my references\n")
    a, b = C.read_reference(out)
    assert (a.source, a.quantity) == ("paper", "Fr")
    np.testing.assert_allclose(b.position, [0.0, 0.5])
    np.testing.assert_allclose(b.value, [2.0, 2.0])
    np.testing.assert_allclose(b.uncertainty, [0.05, 0.05])
    # the same series again: refused
    assert D.main(args) == 2
    assert "already has the series" in capsys.readouterr().err


@pytest.mark.parametrize("body,line,fragment", [
    ("x,y\n1,2\n3,oops\n", 3, "not two numbers"),
    ("1 2 3\n", 1, "3 values, expected 2"),
    ("1,inf\n", 1, "not finite"),
    ("x,y\n", 1, "no points"),
])
def test_malformed_digitizer_files_name_the_line(tmp_path, capsys, body, line, fragment):
    src = tmp_path / "p.txt"
    src.write_text(body)
    assert D.main([str(src), "--quantity", "u", "--coordinate", "z", "--source", "s", "-o",
                   str(tmp_path / "r.csv")]) == 2
    err = capsys.readouterr().err
    assert f"{src}:{line}:" in err and fragment in err


def test_converted_reference_compares_with_a_run(tmp_path):
    """A run profile, digitized at a few points of its own curve (plus a known offset):
    compare gives back that offset."""
    z = np.linspace(0, 0.2, 21)
    depth = 0.004 + 0.02 * z
    prof = tmp_path / "profiles.csv"
    write_table(prof, {"z": z, "depth": depth}, {"stream_axis": "z"})
    pts = tmp_path / "pts.txt"
    zc = np.array([15.0, 5.0, 10.0])                        # cm, unsorted
    pts.write_text("".join(f"{a},{(0.004 + 0.02 * a / 100) * 1e3 + 0.5}\n" for a in zc))
    ref = tmp_path / "ref.csv"
    assert D.main([str(pts), "--quantity", "depth", "--coordinate", "z", "--x-scale", "0.01",
                   "--y-scale", "1e-3", "--source", "digitized", "-o", str(ref)]) == 0
    p, _ = read_table(prof)
    (row,) = C.compare(p, C.read_reference(ref))
    assert row["n"] == 3 and row["L1"] == pytest.approx(5e-4) and row["max"] == pytest.approx(5e-4)


@pytest.mark.parametrize("scene", ["chuteDry", "chuteSlurry"])
def test_scene_convert_command(tmp_path, scene):
    """cases/<scene>/reference/convert is the converter, runnable as it is."""
    pts = tmp_path / "p.txt"
    pts.write_text("2,1\n1,2\n")
    out = tmp_path / "r.csv"
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path)}
    exe = ROOT / "cases" / scene / "reference" / "convert"
    py = ROOT / ".venv" / "bin" / "python"
    if not py.exists():
        env["PATH"] = str(Path(sys.executable).parent) + ":" + env["PATH"]
    r = subprocess.run([str(exe), str(pts), "--quantity", "Fr", "--coordinate", "x/L",
                        "--source", "s", "-o", str(out)], capture_output=True, text=True,
                       env=env, timeout=60)
    assert r.returncode == 0, r.stderr
    (s,) = C.read_reference(out)
    np.testing.assert_array_equal(s.position, [1.0, 2.0])


def test_only_one_header_line(tmp_path):
    src = tmp_path / "p.txt"
    src.write_text("x,y\nposition,depth\n1,2\n")
    with pytest.raises(D.DigitizerError, match=r"p.txt:2: not two numbers"):
        D.read_points(src)
