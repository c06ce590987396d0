"""Soak test of 2-rank coupled runs: the same short fluidized bed (bench's fluidized-bed case)
run again and again, with a watchdog that dumps the stacks of every rank (gdb) when the solver's
log stops growing, then ends the run. Looks for the rare stall seen once in bench (a 2-rank bed
that stopped printing at 67 %); run it beside other load, which is when it showed.

    python -m bench.soak --runs 30 --out /tmp/soak [--stall 120] [--end 0.1]

It soaks the build of the project it is run from (every Allrun sources that project's
etc/bashrc again, so an environment set from outside does not reach the solver): to soak a
fixed build while the checkout is being rebuilt, run it from a snapshot of the project with
its own build/user.

Writes <out>/soak.csv (one row a run), <out>/soak.json (the counts) and, for a stalled run,
<out>/stacks-<run>-<pid>.txt and, 30 s later, stacks-<run>-<pid>.again.txt: the same frames on
every rank with the log still silent is counted a hang, else a slow run (starved of CPU).
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

from bench.bench import FB_BASE, fluidbed_case
from cfddem.foamcase import descendants, kill_tree, project_env

POLL = 2.0          # s between looks at the log
RESAMPLE = 30.0     # s between the two stack samples of a stalled run


def solver_pids(root: int) -> list[int]:
    """The vansDemFoam processes below root (the ranks)."""
    out = []
    for pid in descendants(root):
        try:
            if Path(f"/proc/{pid}/comm").read_text().strip() == "vansDemFoam":
                out.append(pid)
        except OSError:
            pass
    return out


def dump_stacks(pids: list[int], out: Path, run: int, tag: str = "") -> list[Path]:
    files = []
    for pid in pids:
        f = out / f"stacks-{run}-{pid}{tag}.txt"
        p = subprocess.run(["gdb", "-p", str(pid), "-batch", "-ex", "thread apply all bt"],
                           capture_output=True, text=True, timeout=120)
        f.write_text(p.stdout + p.stderr)
        files.append(f)
    return files


def main_thread_frames(stack: Path) -> list[str]:
    """The function names of thread 1's frames (addresses and arguments dropped)."""
    text = stack.read_text(errors="replace")
    main = text[text.find("\nThread 1 "):] if "\nThread 1 " in text else text
    return re.findall(r"^#\d+\s+(?:0x[0-9a-f]+ in )?([^\s(]+)", main, re.M)


def soak_one(case: Path, env: dict[str, str], stall: float, timeout: float, out: Path,
             run: int) -> dict:
    log = case / "log.vansDemFoam"
    t0 = time.monotonic()
    proc = subprocess.Popen(["./Allrun", "parallel"], cwd=case, env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    stalled, stacks = "", []
    try:
        stalled, stacks = _watch(proc, log, stall, timeout, out, run, t0)
    finally:
        # the soak itself stopped (SIGTERM, ^C): its run must not live on, spinning in MPI
        if proc.poll() is None:
            kill_tree(proc.pid)
    proc.wait()
    text = log.read_text(errors="replace") if log.is_file() else ""
    return dict(run=run, rc=proc.returncode, wall_s=round(time.monotonic() - t0, 1),
                stalled=stalled, finished="\nEnd\n" in text, steps=text.count("\nTime = "),
                stacks=" ".join(f.name for f in stacks))


def _watch(proc, log: Path, stall: float, timeout: float, out: Path, run: int,
           t0: float) -> tuple[str, list[Path]]:
    """("", []) for a run that ended; ("hang" or "slow", stack files) for a stalled one."""
    size, seen, stalled, stacks = -1, time.monotonic(), "", []
    while proc.poll() is None:
        time.sleep(POLL)
        now = time.monotonic()
        s = log.stat().st_size if log.is_file() else -1
        if s != size:
            size, seen = s, now
        elif solver_pids(proc.pid) and now - seen > stall:
            # a second look after RESAMPLE s: the same frames on every rank and the log
            # still silent is a hang, not a rank starved of CPU
            pids = solver_pids(proc.pid)
            stacks = dump_stacks(pids, out, run)
            time.sleep(RESAMPLE)
            again = dump_stacks(pids, out, run, ".again")
            grew = (log.stat().st_size if log.is_file() else -1) != size
            hung = not grew and all(main_thread_frames(a) == main_thread_frames(b)
                                    for a, b in zip(stacks, again))
            stalled = "hang" if hung else "slow"
            kill_tree(proc.pid)
            break
        if now - t0 > timeout:
            kill_tree(proc.pid)
            break
    return stalled, stacks


def _terminate(signum, frame):
    raise SystemExit(128 + signum)


def main(argv: list[str] | None = None) -> int:
    signal.signal(signal.SIGTERM, _terminate)
    ap = argparse.ArgumentParser(prog="python -m bench.soak", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--end", type=float, default=0.1, help="simulated time of a run [s]")
    ap.add_argument("--stall", type=float, default=120.0,
                    help="seconds without a new log line that count as a stall")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds a run may take")
    args = ap.parse_args(argv)
    if shutil.which("gdb") is None:
        print("soak: gdb is not installed (the watchdog dumps the ranks' stacks with it)",
              file=sys.stderr)
        return 2
    env = project_env()
    args.out.mkdir(parents=True, exist_ok=True)
    work = args.out / "work"
    rows = []
    base = {k: v for k, v in FB_BASE.items() if k != "ranks"}
    for i in range(args.runs):
        shutil.rmtree(work, ignore_errors=True)
        case = fluidbed_case(work, f"run{i}", t_end=args.end, **base)
        r = soak_one(case, env, args.stall, args.timeout, args.out, i)
        r["load1"] = round(os.getloadavg()[0], 2)
        rows.append(r)
        print(f"soak {i + 1}/{args.runs}: rc {r['rc']}, {r['steps']} steps, {r['wall_s']} s, "
              f"load {r['load1']}" + (f", STALLED: {r['stalled']} (stacks: {r['stacks']})"
                                      if r["stalled"] else ""), flush=True)
    shutil.rmtree(work, ignore_errors=True)
    with open(args.out / "soak.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    summary = dict(runs=len(rows), finished=sum(r["finished"] for r in rows),
                   stalled=sum(bool(r["stalled"]) for r in rows),
                   hung=sum(r["stalled"] == "hang" for r in rows),
                   failed=sum(not r["finished"] and not r["stalled"] for r in rows),
                   wall_s_mean=round(sum(r["wall_s"] for r in rows) / len(rows), 1),
                   load1_mean=round(sum(r["load1"] for r in rows) / len(rows), 2),
                   end_time=args.end, ranks=2, stall_s=args.stall,
                   project=str(project_env()["CFDDEM_PROJECT"]))
    (args.out / "soak.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary))
    return 0 if summary["stalled"] == 0 and summary["failed"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
