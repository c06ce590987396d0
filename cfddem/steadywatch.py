"""Stop a running chute case once its flow is steady and has been averaged over ``tau``.

``python -m cfddem.steadywatch --case DIR --dt DT [--tau 1] [--poll 20]``

Runs beside the solver. Every ``poll`` seconds it reads the DEM dumps written since its last
look (``dem/out/dump.<step>.liggghts``, flowing beads only: atom type 1), adds their particle
count, solid mass flux through planes across the stream (``--planes``, fractions of the
chute length) and the number of beads held between each plane and the next (the last: to the
outlet) to the time series, and applies the project's steady-state detection
(:mod:`cfddem.steady`, the same as the post-processing). The holdups catch a jump that grows
slowly from the contraction's end: it fills the last segments by tens of percent while the
total count moves by a few. When every series is steady from
``t_s`` and the last dump is at ``t_s + tau`` or later, it writes ``dem/steady.json`` (t_s,
the stop time, the series' levels) and creates the stop file that the case's ``abort``
function object watches (``system/controlDict``: ``action writeNow``): the solver writes the
time and its DEM checkpoint and ends cleanly, so ``endTime`` is only a cap.
After each look that found new dumps it prints one line (the case's ``log.steady``): the
series not yet steady, or the steady start and the time the averaging reaches.

It also ends when the solver process ``--pid`` ends. Exit status 0 (stopped the run or the run
ended), 1 on bad input.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .dump import STEP_DUMP, iter_frames, step_dumps
from .steady import detect_many, slab_flux


class SeriesReader:
    """Particle count, slab mass flux and segment holdups per dump, read incrementally."""

    def __init__(self, out: Path, dt: float, planes: np.ndarray, half_width: float,
                 density: float, types: tuple[int, ...] = (1,), axis: int = 2):
        self.out, self.dt, self.planes = out, dt, np.asarray(planes, float)
        self.half, self.density, self.types, self.axis = half_width, density, types, axis
        self.seen: set[int] = set()
        self.rows: list[list[float]] = []

    def new_dumps(self) -> list[Path]:
        steps = [(n, f) for n, f in step_dumps(self.out) if n not in self.seen]
        # the newest dump may still be being written: leave it for the next look
        return [f for _, f in steps[:-1]]

    def update(self) -> int:
        files = self.new_dumps()
        for f in files:
            for fr in iter_frames(str(f), self.dt):
                fr = fr.of_types(self.types)
                n = len(self.planes)
                if len(fr) == 0:
                    q, held = np.zeros(n), np.zeros(n)
                else:
                    pos = fr.positions()
                    w = self.density * fr.volume()
                    q = slab_flux(pos[:, self.axis], fr["v" + "xyz"[self.axis]], w,
                                  self.planes, self.half)
                    seg = np.searchsorted(self.planes, pos[:, self.axis], side="right") - 1
                    held = np.bincount(seg[seg >= 0], minlength=n)[:n].astype(float)
                self.rows.append([fr.time, float(len(fr)), *q, *held])
            self.seen.add(int(STEP_DUMP.match(f.name).group(1)))  # type: ignore[union-attr]
        self.rows.sort()
        return len(files)

    def series(self) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        a = np.array(self.rows, float)
        out = {"count": a[:, 1]}
        n = len(self.planes)
        for k, z in enumerate(self.planes):
            out[f"flux_z{z:.4g}"] = a[:, 2 + k]
        for k, z in enumerate(self.planes):
            out[f"holdup_z{z:.4g}+"] = a[:, 2 + n + k]
        return a[:, 0], out


def steady_stop_time(t: np.ndarray, series: dict[str, np.ndarray], tau: float,
                     rel_tol: float, min_samples: int = 12) -> tuple[float | None, list]:
    """(t_s, results): t_s the steady start once the series are steady over at least ``tau``
    after it, else None."""
    if t.size < min_samples:
        return None, []
    t_s, res = detect_many(t, series, rel_tol=rel_tol)
    if t_s is None or t[-1] - t_s < tau * (1 - 1e-9):
        return None, res
    return t_s, res


def progress(t: np.ndarray, res: list, tau: float) -> str:
    """One line on where the watch stands after a look: the series not yet steady, or the
    steady start and the time the averaging reaches."""
    head = f"t = {t[-1]:.4g} s ({t.size} dumps): "
    if not res:
        return head + "too few dumps to judge yet"
    moving = [r.name for r in res if not r.steady]
    if moving:
        shown = ", ".join(moving[:4]) + (f" and {len(moving) - 4} more" if len(moving) > 4 else "")
        return head + f"not steady yet ({shown})"
    t_s = max(r.t_steady for r in res)
    return head + f"steady from {t_s:.4g} s, averaging until {t_s + tau:.4g} s"


def alive(pid: int | None) -> bool:
    if pid is None:
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cfddem.steadywatch", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--case", type=Path, default=Path("."))
    p.add_argument("--dt", type=float, required=True, help="DEM time step [s]")
    p.add_argument("--tau", type=float, default=1.0, help="averaging window after the steady "
                   "start [s] (default 1)")
    p.add_argument("--rel-tol", type=float, default=0.05, help="steady band (default 0.05)")
    p.add_argument("--planes", type=float, nargs="+", default=[0.1, 0.3, 0.5, 0.7, 0.9],
                   help="flux planes as fractions of the chute length")
    p.add_argument("--density", type=float, required=True, help="bead density rho_p [kg/m3]")
    p.add_argument("--poll", type=float, default=20.0, help="seconds between looks")
    p.add_argument("--stop-file", default="stop", help="file the abort function object "
                   "watches, relative to the case (default: stop)")
    p.add_argument("--pid", type=int, help="end when this process (the solver) ends")
    p.add_argument("--once", action="store_true", help="look once and exit (for tests)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    case = a.case.resolve()
    try:
        geo = json.loads((case / "dem/mesh/geometry.json").read_text())
        length = float(geo["parameters"]["length"])
        dp = float(geo["parameters"]["d_p"])
    except (OSError, KeyError, ValueError) as e:
        print(f"steadywatch: {case}/dem/mesh/geometry.json: {e}", file=sys.stderr)
        return 1
    if not (a.tau > 0 and a.dt > 0 and a.density > 0):
        print("steadywatch: --tau, --dt and --density must be positive", file=sys.stderr)
        return 1
    reader = SeriesReader(case / "dem/out", a.dt, np.asarray(a.planes) * length, dp, a.density)
    while True:
        if reader.update() and reader.rows:
            t, series = reader.series()
            t_s, res = steady_stop_time(t, series, a.tau, a.rel_tol)
            if t_s is not None:
                info = {"t_steady": t_s, "t_stop_request": float(t[-1]), "tau": a.tau,
                        "rel_tol": a.rel_tol,
                        "levels": {r.name: r.reference for r in res}}
                (case / "dem/steady.json").write_text(json.dumps(info, indent=2) + "\n")
                (case / a.stop_file).touch()
                print(f"steadywatch: steady from t = {t_s:.3g} s, averaged to {t[-1]:.3g} s: "
                      f"asked the solver to write and stop", flush=True)
                return 0
            print(f"steadywatch: {progress(t, res, a.tau)}", flush=True)
        if a.once or not alive(a.pid):
            return 0
        time.sleep(a.poll)


if __name__ == "__main__":
    sys.exit(main())
