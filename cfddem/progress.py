"""Show a running solver's progress on the terminal while its log fills.

``python -m cfddem.progress LOG [--offset BYTES] [--pid PID] [--every 10] [--poll 1]``

Started by ``etc/caseFunctions`` around every vansDemFoam run (``runApplication`` and
``runParallel``): it follows LOG from byte ``--offset`` (the size of a log appended to), reads
the ``Progress:`` lines the solver writes (simulated time, share done, particles, wall time and
the time left from the recent rate, h:mm:ss) and shows the latest with the log's path on stderr:
one line rewritten in place on a terminal, a line every ``--every`` seconds elsewhere. It ends,
showing the last state, on SIGTERM (the run is over) or when process ``--pid`` has gone.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from .statusline import StatusLine

PROGRESS = re.compile(
    r"^Progress: t = (?P<t>\S+) s, (?P<percent>\d+) % done, particles (?P<particles>\d+), "
    r"elapsed (?P<elapsed>[-\d:]+), ETA (?P<eta>[-\d:]+)\s*$")


def parse(line: str) -> dict[str, str] | None:
    """The fields of one solver ``Progress:`` line, None for any other line."""
    m = PROGRESS.match(line)
    return m.groupdict() if m else None


def status(p: dict[str, str] | None, app: str, log: Path) -> str:
    """The terminal line for the latest progress ``p`` (None: none written yet)."""
    if p is None:
        return f"{app}: starting | log {log}"
    return (f"{app}: t = {p['t']} s, {p['percent']} % done, particles {p['particles']}, "
            f"elapsed {p['elapsed']}, ETA {p['eta']} | log {log}")


def latest(text: str) -> dict[str, str] | None:
    """The last progress line of a piece of log text."""
    found = None
    for line in text.splitlines():
        found = parse(line) or found
    return found


def follow(log: Path, offset: int, line: StatusLine, running: Callable[[], bool],
           poll: float = 1.0) -> dict[str, str] | None:
    """Show the progress written to ``log`` after byte ``offset`` while ``running()``, then
    once more (what the run wrote last) and end the line; the last progress read."""
    app = log.name.split(".")[1] if log.name.count(".") else log.name
    where = log.resolve()
    pos, rest, p = offset, "", None
    line.show(status(p, app, where))
    while True:
        last_look = not running()
        try:
            if log.stat().st_size < pos:       # the log was started afresh
                pos, rest = 0, ""
            with open(log, "rb") as f:
                f.seek(pos)
                data = f.read()
            pos += len(data)
        except FileNotFoundError:
            data = b""
        # a line still being written waits for its end
        complete, _, rest = (rest + data.decode("utf-8", "replace")).rpartition("\n")
        new = latest(complete)
        if new is not None:
            p = new
            line.show(status(p, app, where))
        if last_look:
            break
        time.sleep(poll)
    line.close(status(p, app, where))
    return p


def _running(pid: int | None) -> Callable[[], bool]:
    """True until SIGTERM arrives or process ``pid`` has gone."""
    stopped = False

    def on_term(signum, frame):
        nonlocal stopped
        stopped = True

    signal.signal(signal.SIGTERM, on_term)

    def running() -> bool:
        if stopped:
            return False
        if pid is not None:
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                return False
            except PermissionError:
                pass
        return True

    return running


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.progress", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log", type=Path, help="the solver's log (it may not exist yet)")
    ap.add_argument("--offset", type=int, default=0, help="bytes of the log to skip")
    ap.add_argument("--pid", type=int, help="end when this process has gone")
    ap.add_argument("--every", type=float, default=10.0,
                    help="seconds between lines when stderr is not a terminal")
    ap.add_argument("--poll", type=float, default=1.0, help="seconds between looks at the log")
    a = ap.parse_args(argv)
    try:
        follow(a.log, a.offset, StatusLine(sys.stderr, a.every), _running(a.pid), a.poll)
    except KeyboardInterrupt:
        sys.stderr.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
