"""bin/setup: a second run is a no-op (every step present, nothing rewritten); a step that fails
says what failed and how to retry, and leaves no stamp that a later run
would trust."""
from __future__ import annotations

import os
import shutil
import subprocess
import time

from cfddem.foamcase import PROJECT


def _build_state() -> dict[str, int]:
    """mtime of every stamp and set-up log: a step that runs rewrites its log and stamp."""
    build = PROJECT / "build"
    return {str(p.relative_to(build)): p.stat().st_mtime_ns
            for p in [*build.glob("stamps/*"), *build.glob("log.*")] if p.is_file()}


def test_second_run_is_a_noop():
    before = _build_state()
    t0 = time.monotonic()
    proc = subprocess.run([PROJECT / "bin/setup", "--no-build"], capture_output=True,
                          text=True, timeout=120)
    print(f"no-op set-up: {time.monotonic() - t0:.1f} s")
    assert proc.returncode == 0, proc.stderr
    for step in ["Debian packages", "OpenFOAM v1912 source", "wmake and lnInclude",
                 "scotchDecomp", "Python environment", "Python package"]:
        assert f"{step}: present" in proc.stdout
    assert before, "no stamps: the set-up never ran here"
    assert _build_state() == before, "a step of the no-op set-up rewrote its stamp or log"


def test_failed_step_is_reported_and_not_trusted(tmp_path):
    """A project copy whose Python step cannot reach a package index."""
    copy = tmp_path / "project"
    (copy / "build/stamps").mkdir(parents=True)
    shutil.copytree(PROJECT / "bin", copy / "bin")
    shutil.copytree(PROJECT / "etc", copy / "etc")
    (copy / "build/OpenFOAM-v1912").symlink_to(PROJECT / "build/OpenFOAM-v1912")
    for stamp in (PROJECT / "build/stamps").iterdir():
        if not stamp.name.startswith("python-"):
            shutil.copy(stamp, copy / "build/stamps")
    env = dict(os.environ, PIP_INDEX_URL="http://127.0.0.1:9/simple", PIP_RETRIES="0",
               PIP_TIMEOUT="2", PIP_CONFIG_FILE="/dev/null")
    for _attempt in range(2):
        proc = subprocess.run([copy / "bin/setup", "--no-build"], capture_output=True,
                              text=True, env=env, timeout=300)
        assert proc.returncode != 0
        assert "FAILED: Python environment" in proc.stderr
        assert "rerun" in proc.stderr
        assert not list((copy / "build/stamps").glob("python-*")), "failed step was stamped"
