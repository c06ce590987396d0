"""bench.soak's watchdog catches a stall: one rank of a 2-rank fluidized bed is stopped
(SIGSTOP) mid-run, the log stops growing, the watchdog writes both ranks' stacks (gdb) and
ends the run instead of waiting for its timeout; a second sample 30 s later shows the same
frames: a hang."""
from __future__ import annotations

import os
import shutil
import signal
import threading
import time

import pytest

from bench.bench import FB_BASE, fluidbed_case
from bench.soak import soak_one, solver_pids
from cfddem.foamcase import project_env

pytestmark = pytest.mark.skipif(shutil.which("gdb") is None, reason="gdb is not installed")


def test_a_stopped_rank_is_caught_with_its_stacks(tmp_path, monkeypatch):
    base = {k: v for k, v in FB_BASE.items() if k != "ranks"}
    case = fluidbed_case(tmp_path / "work", "stall", t_end=1.0, **base)
    stopped = []

    def stop_a_rank():
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            log = case / "log.vansDemFoam"
            if log.is_file() and log.read_text(errors="replace").count("\nTime = ") >= 20:
                ranks = [p for p in os.listdir("/proc") if p.isdigit()
                         and _comm(int(p)) == "vansDemFoam" and _in(case, int(p))]
                if len(ranks) == 2:
                    os.kill(int(ranks[1]), signal.SIGSTOP)
                    stopped.append(int(ranks[1]))
                    return
            time.sleep(0.5)

    t = threading.Thread(target=stop_a_rank, daemon=True)
    t.start()
    r = soak_one(case, project_env(), stall=15, timeout=600, out=tmp_path, run=0)
    t.join(timeout=5)
    print(r)
    assert stopped, "the run never reached 20 steps on 2 ranks"
    assert r["stalled"] == "hang" and not r["finished"]
    assert r["wall_s"] < 300, "the watchdog waited for the timeout"
    stacks = sorted(tmp_path.glob("stacks-0-*[0-9].txt"))
    assert len(stacks) == 2 and len(list(tmp_path.glob("stacks-0-*.again.txt"))) == 2
    assert all("#0" in f.read_text() for f in stacks), "a stack without frames"
    assert not solver_pids(os.getpid())


def _comm(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/comm") as f:
            return f.read().strip()
    except OSError:
        return ""


def _in(case, pid: int) -> bool:
    try:
        return os.readlink(f"/proc/{pid}/cwd").startswith(str(case))
    except OSError:
        return False
