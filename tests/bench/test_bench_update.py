"""bench/run --update model_levels re-runs that one stage and rewrites RESULTS.md from the stored
results.json: the stage's table is there, its own date and commit recorded, the rest unchanged."""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[2]


def test_update_model_levels(tmp_path):
    (tmp_path / "results").mkdir()
    shutil.copy(PROJECT / "bench/results/results.json", tmp_path / "results")
    before = json.loads((tmp_path / "results/results.json").read_text())
    before.pop("model_levels", None)
    before.pop("updated", None)
    (tmp_path / "results/results.json").write_text(json.dumps(before))
    proc = subprocess.run([str(PROJECT / "bench/run"), "--update", "model_levels", "--out",
                           str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    R = json.loads((tmp_path / "results/results.json").read_text())
    levels = {r["level"] for r in R["model_levels"]}
    assert {"DEM", "inviscid theory"} <= levels and len(levels) >= 3
    assert R["updated"]["model_levels"]["commit"]
    text = (tmp_path / "RESULTS.md").read_text()
    assert "stage `model_levels` re-run alone" in text and "**The chute's model levels**" in text
    assert {k: v for k, v in R.items() if k not in ("model_levels", "updated")} == before


def test_update_needs_a_stored_invocation(tmp_path):
    proc = subprocess.run([str(PROJECT / "bench/run"), "--update", "model_levels", "--out",
                           str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "run bench/run first" in proc.stderr


def test_a_full_run_keeps_the_update_only_stages(tmp_path):
    """The chute stages run only by --update: a full run carries their stored rows and their
    own date into its results (and RESULTS.md shows both tables), a quick run's store aside."""
    from bench import bench, report
    stored = json.loads((PROJECT / "bench/results/results.json").read_text())
    for stage in bench.UPDATE_ONLY:
        assert stored[stage] and stage in stored["updated"], f"{stage} not in the store"
    (tmp_path / "results").mkdir()
    (tmp_path / "results/results.json").write_text(json.dumps(stored))
    R = {k: v for k, v in stored.items() if k not in (*bench.UPDATE_ONLY, "updated")}
    bench.keep_update_only(R, tmp_path / "results/results.json")
    for stage in bench.UPDATE_ONLY:
        assert R[stage] == stored[stage]
        assert R["updated"][stage] == stored["updated"][stage]
    report.write(R, tmp_path)
    text = (tmp_path / "RESULTS.md").read_text()
    assert "**The wet chute's pressure solve**" in text and "**The DEM's neighbour skin**" in text
    assert "| PCG DIC, tol 1e-10 |" in text and "| skin 0.3 d_p |" in text
