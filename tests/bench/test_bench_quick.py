"""bench/run --quick runs end to end: every section produced finite numbers and
RESULTS.md with its PNGs. Never asserts a speed (the machine is shared). A sweep row may
fail only as a result: the solver stopped it with its own fatal error (a stability limit a
knob setting crossed), never a crash, a timeout or a missing file."""
from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[2]


def _finite(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)


def _stopped_by_solver(row) -> bool:
    """A failed row whose run the solver itself ended with a FOAM FATAL ERROR."""
    if not row.get("failed"):
        return False
    assert row.get("stopped_by_solver"), f"run failed, not stopped by the solver: {row['failed']}"
    return True


def test_bench_quick(tmp_path):
    proc = subprocess.run([str(PROJECT / "bench/run"), "--quick", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    text = (tmp_path / "RESULTS.md").read_text()
    for heading in ("Speed against error", "Where the time goes", "Scaling", "Peers", "Memory"):
        assert heading in text
    assert "bench/run --quick" in text and "nan" not in text.lower().replace("nano", "")
    for png in ("pareto.png", "stages.png", "scaling.png"):
        assert (tmp_path / "results" / png).stat().st_size > 1000
    R = json.loads((tmp_path / "results/results.json").read_text())
    assert not R.get("failures"), f"sections that did not run: {R['failures']}"
    base = R["settling"][0]
    assert base["knob"] == "baseline" and _finite(base["error"]) and base["error"] < 0.02
    assert _finite(R["ergun"][0]["error"]) and R["ergun"][0]["error"] < 0.02
    for r in R["settling"] + R["ergun"]:
        assert _stopped_by_solver(r) or (_finite(r["error"]) and _finite(r["loop"]) and r["loop"] > 0)
    for p in R["peers"]:
        assert _finite(p["error"]) and _finite(p["wall"])
    ranks = [r for pair in R["ranks"] for r in pair]
    assert R["ranks"] and all(len(pair) == 2 for pair in R["ranks"])
    assert [r["ranks"] for r in R["ranks"][0]] == [1, 2]
    for r in R["stages"] + R["scale_particles"] + R["scale_cells"] + ranks:
        t = r["timing"]
        assert all(_finite(t[k]) and t[k] >= 0 for k in ("loop", "DEM", "coupling", "throughput"))
        assert r["particles"] > 0 and r["rss"] > 0
    assert len(R["scale_particles"]) >= 2
    for a in R["alone"].values():
        assert _finite(a["throughput"]) and a["throughput"] > 0
    fb = R["fluidbed"]
    assert fb[0]["knob"] == "baseline" and _finite(fb[0]["error"]) and fb[0]["error"] < 0.1
    for r in fb:
        assert _stopped_by_solver(r) or (_finite(r["eps_bed"]) and 0.4 < r["eps_bed"] < 0.8)
    for r in R["fb_stages"]:
        assert _finite(r["timing"]["coupling"]) and 0 <= r["reused"] <= 1 and r["particles"] > 0
    assert R["throughput_pairs"] and all(_finite(q["coupled"] / q["alone"])
                                         for q in R["throughput_pairs"])
    assert R["ranks_alone"] and all(_finite(a["loop"] / b["loop"]) and b["atoms"] == a["atoms"]
                                    for a, b in R["ranks_alone"])
    ch = R["chute_stages"]
    assert ch and ch["particles"] > 0 and _finite(ch["timing"]["coupling"])
    cw = R["chute_walls"]
    assert cw and all(_finite(r["dem_s"]) and r["dem_s"] > 0 and r["beads"] > 0 for r in cw)
    assert cw[-1]["atoms"] > cw[-1]["beads"]          # the particle floor and walls are there

