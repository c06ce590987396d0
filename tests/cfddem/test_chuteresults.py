"""cfddem.chuteresults: Fr at the contraction's entrance and end beside the paper's values,
the figures, and the provenance in each run's summary."""
from __future__ import annotations

import json

import numpy as np
import pytest

from cfddem import chuteresults
from cfddem.closures import G
from cfddem.tables import read_table, write_table


def _case(root, name, fr_in, fr_out, paper):
    case = root / name
    z = np.linspace(0.0, 0.32, 161)
    z0, L = 0.116, 0.204
    xl = (z - z0) / L
    fr = np.where(xl < 0, fr_in, fr_in + (fr_out - fr_in) * np.clip(xl, 0, 1))
    cols = {"z": z, "alpha": np.full_like(z, 0.4), "depth": np.full_like(z, 4e-3),
            "u": fr * np.sqrt(G * 4e-3), "Fr": fr, "x/L": xl}
    write_table(case / "post/profiles.csv", cols,
                {"contraction_start": z0, "contraction_end": z0 + L})
    (case / "post/summary.json").write_text(json.dumps({"t_steady": 1.0}))
    (case / "reference").mkdir()
    (case / "reference/paper.csv").write_text(
        "quantity,coordinate,position,value,uncertainty,source\n"
        f"Fr,x/L,0,{paper[0]},,paper\nFr,x/L,1,{paper[1]},,paper\n")
    (case / "provenance.txt").write_text("commit abc123 dirty 0\n")
    return case


def test_froude_table_and_figures(tmp_path):
    dry = _case(tmp_path, "dry", 2.0, 1.0, (2.5, 0.96))
    wet = _case(tmp_path, "wet", 1.2, 0.4, (1.4, 0.35))
    out = tmp_path / "res"
    assert chuteresults.main(["--run", f"dry={dry}", "--run", f"wet={wet}", "--out", str(out),
                              "--wall-time", "dry=60"]) == 0
    rows = [line.split(",") for line in (out / "froude.csv").read_text().splitlines()
            if not line.startswith(("#", "run"))]
    got = {(r[0], r[1]): (float(r[4]), float(r[5]), float(r[6])) for r in rows}
    assert got[("dry", "entrance")][:2] == pytest.approx((2.0, 2.5), abs=0.03)
    # the end window x/L 0.90-0.98: mean of the linear fall, 2 - 0.94
    assert got[("dry", "end")][0] == pytest.approx(1.06, abs=0.02)
    assert got[("wet", "end")][1] == 0.35
    assert got[("wet", "end")][2] == pytest.approx(got[("wet", "end")][0] - 0.35, abs=1e-3)
    for png in ("fig3.png", "fig5.png", "froude.png"):
        assert (out / png).stat().st_size > 1000
    s = json.loads((out / "dry-summary.json").read_text())
    assert s["provenance"]["commit"] == "abc123" and s["provenance"]["wall_time_s"] == 60
    prof, _ = read_table(out / "wet-profiles.csv")
    assert np.allclose(prof["Fr"][:5], 1.2)


def test_missing_profiles_is_a_clear_error(tmp_path, capsys):
    assert chuteresults.main(["--run", f"x={tmp_path}", "--out", str(tmp_path / "o")]) == 1
    assert "profiles.csv" in capsys.readouterr().err


def test_free_text_provenance_is_kept_line_by_line(tmp_path):
    """A launcher's provenance.txt is free text: its lines are kept as they are (not paired
    word by word into keys such as '(outlet': 'geometry),'), the commit picked out."""
    case = _case(tmp_path, "dry", 2.0, 1.0, (2.5, 0.96))
    lines = ["project and binaries: project f5c17c2 snapshot with its build (2026-12-18 00:05)",
             "commit c0a4aa9de988903570cc2340087446bdf1945d3f dirty 0",
             "4.0-6.0 s: solver run directly (mpirun -np 2 vansDemFoam -parallel)"]
    (case / "provenance.txt").write_text("\n".join(lines) + "\n\n")
    # the ranks from the solver's log header, also where the processor folders are gone
    (case / "log.vansDemFoam").write_text("Build  : v1912\nnProcs : 2\nHosts  :\n")
    out = tmp_path / "res"
    assert chuteresults.main(["--run", f"dry={case}", "--out", str(out)]) == 0
    p = json.loads((out / "dry-summary.json").read_text())["provenance"]
    assert p["notes"] == lines
    assert p["commit"] == "c0a4aa9de988903570cc2340087446bdf1945d3f" and p["dirty"] == 0
    assert p["ranks"] == 2
    assert not any(k.startswith("(") or k.endswith(":") for k in p)


def test_reference_none_and_a_given_file(tmp_path, capsys):
    """--reference LABEL=none: the paper states no Fr for that run (Table 1's chute), so the
    table holds none, not the Fig. 4 box's; --reference LABEL=CSV reads that file instead."""
    case = _case(tmp_path, "dry", 2.0, 1.0, (2.5, 0.96))
    other = tmp_path / "other.csv"
    other.write_text("quantity,coordinate,position,value,uncertainty,source\n"
                     "Fr,x/L,0,3.0,,x\nFr,x/L,1,1.5,,x\n")
    for ref, want in (("none", ("nan", "nan")), (str(other), ("3", "1.5"))):
        out = tmp_path / f"res-{len(want[0])}"
        assert chuteresults.main(["--run", f"dry={case}", "--out", str(out),
                                  "--reference", f"dry={ref}"]) == 0
        rows = [ln.split(",") for ln in (out / "froude.csv").read_text().splitlines()
                if ln.startswith("dry,")]
        assert (rows[0][5], rows[1][5]) == want
    assert chuteresults.main(["--run", f"dry={case}", "--out", str(tmp_path / "r"),
                              "--reference", f"dry={tmp_path}/missing.csv"]) == 1
    assert "missing.csv" in capsys.readouterr().err
