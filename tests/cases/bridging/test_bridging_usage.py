"""cases/bridging/Allrun -h prints its usage from any folder (the script cds to its own first)."""
import subprocess
from pathlib import Path

ALLRUN = Path(__file__).resolve().parents[3] / "cases/bridging/Allrun"


def test_usage_from_another_folder(tmp_path):
    for cwd, script in ((tmp_path, str(ALLRUN)), (ALLRUN.parents[2], "cases/bridging/Allrun")):
        r = subprocess.run([script, "-h"], cwd=cwd, capture_output=True, text=True, timeout=60)
        assert r.returncode == 2, r.stderr
        assert "./Allrun [dry|prescribed|coupled] [2d|3d]" in r.stderr, r.stderr
        assert "can't read" not in r.stderr
