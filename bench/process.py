"""Running one command for the benchmarks: wall time and peak RSS of its process tree
(wait4's ru_maxrss), optionally the wall time after a marker appeared in its log; on a
timeout the whole tree is killed (mpirun's ranks leave the process group)."""
from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

from cfddem.foamcase import kill_tree


class RunError(RuntimeError):
    """A benchmark command failed (its exit code and log tail in the message)."""


def timed(cmd: list[str], cwd: Path, log: str, env: dict[str, str], timeout: float = 900,
          marker: str | None = None) -> dict:
    """Run cmd with env, output to cwd/log. Returns wall [s], cpu [s], rss [bytes] and, with a
    marker, "after": the wall time from the moment the marker appeared in the log to the
    end (OpenFOAM flushes at each endl). Raises RunError on failure or timeout."""
    t_mark = None
    with open(cwd / log, "w") as out:
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT,
                                start_new_session=True)
        while True:
            pid, status, ru = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if marker and t_mark is None and marker in (cwd / log).read_text(errors="replace"):
                t_mark = time.perf_counter()
            if time.perf_counter() - t0 > timeout:
                kill_tree(proc.pid)
                pid, status, ru = os.wait4(proc.pid, 0)
                break
            time.sleep(0.02)
        wall = time.perf_counter() - t0
    rc = os.waitstatus_to_exitcode(status)
    proc.returncode = rc
    if rc != 0:
        tail = (cwd / log).read_text(errors="replace")[-2500:]
        raise RunError(f"{' '.join(cmd)} failed in {cwd} (exit {rc}"
                       + (f", killed after the {timeout:.0f} s limit" if wall > timeout else "")
                       + f"):\n{tail}")
    after = t0 + wall - t_mark if t_mark is not None else float("nan")
    # cpu: the process's own user + system time (its waited-for children's too), which a
    # loaded machine changes far less than the wall time
    return {"wall": wall, "rss": ru.ru_maxrss * 1024, "after": after,
            "cpu": ru.ru_utime + ru.ru_stime}
