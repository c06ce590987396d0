"""The chute's answer by time window: has it stopped moving?

``python -m cfddem.chutewindows --case DIR [--window 0.5] [--from T] [--to T] [--out CSV]``

A steady state judged by counts and fluxes (:mod:`cfddem.steadywatch`) is not the same as a
converged answer: a holdup can creep for seconds after the profiles stopped moving, and the
profiles can still move while the counts look steady. This averages the case's dumps
(``dem/out/dump.<step>.liggghts``) over successive windows of ``--window`` seconds with the
chute's own post-processing (:func:`cfddem.profiles.compute_profiles`: the flowing beads,
flux from rho_p V_p v, depth from the floor) and writes, per window, the Froude number and the
depth at the contraction's entrance and end (the windows of :mod:`cfddem.chuteresults`:
x/L in [-0.05, 0.05] and [0.90, 0.98]) and how far each moved since the window before.

Everything else comes from the case: ``dem/timeStep`` and ``dem/variables/rhop`` of
``constant/couplingProperties``, the inclination and the contraction's place from
``dem/mesh/geometry.json``. Output (default ``post/windows.csv``) and a table on the terminal.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .caselayer import get
from .chuteresults import END, ENTRANCE, window_mean
from .dump import step_dumps
from .profiles import ProfileConfig, compute_profiles

COUPLING = "constant/couplingProperties"
GEOMETRY = "dem/mesh/geometry.json"
COLUMNS = ("t_start_s", "t_end_s", "frames", "beads", "Fr_entrance", "Fr_end",
           "depth_entrance_mm", "depth_end_mm", "dFr_entrance", "dFr_end")


def case_settings(case: Path) -> dict:
    """dt, rho_p, inclination and the contraction's start and length of a chute case."""
    dt = float(get(case / COUPLING, "dem/timeStep"))
    rhop = float(get(case / COUPLING, "dem/variables/rhop"))
    geo = case / GEOMETRY
    if not geo.is_file():
        raise FileNotFoundError(f"{geo}: not found (the case is not meshed: run its Allrun)")
    p = json.loads(geo.read_text())["parameters"]
    start = p.get("contraction_start")
    length = float(p["contraction_length"])
    z0 = float(p["length"]) - length if start is None else float(start)
    return {"dt": dt, "density": rhop, "angle": float(p["inclination"]), "ref_origin": z0,
            "ref_length": length}


def dumps(case: Path, dt: float) -> list[tuple[float, Path]]:
    """(time, path) of the case's dumps, in time order."""
    found = [(n * dt, f) for n, f in step_dumps(case / "dem/out")]
    if not found:
        raise FileNotFoundError(f"{case / 'dem/out'}: no dump.<step>.liggghts")
    return found


def windows(case: Path, width: float = 0.5, t_from: float | None = None,
            t_to: float | None = None) -> list[dict]:
    """One row per complete window [a, a + width] of the case's dumps, both ends included, as
    in chuteresults (a dump on a boundary counts in both windows)."""
    if not width > 0:
        raise ValueError(f"--window {width}: must be positive")
    s = case_settings(case)
    frames = dumps(case, s["dt"])
    t0 = frames[0][0] if t_from is None else t_from
    t1 = frames[-1][0] if t_to is None else min(t_to, frames[-1][0])
    eps = 1e-6 * width                 # round-off in step * dt against the window's ends
    rows: list[dict] = []
    for k in range(int(math.floor((t1 - t0) / width + 1e-6))):
        a = t0 + k * width
        b = a + width
        paths = [str(p) for t, p in frames if a - eps <= t <= b + eps]
        if len(paths) < 2:
            continue
        cfg = ProfileConfig(dt=s["dt"], angle=s["angle"], density=s["density"], bed=0.0,
                            types=(1,), t_start=a, ref_origin=s["ref_origin"],
                            ref_length=s["ref_length"], progress=False)
        res = compute_profiles(paths, cfg)
        p = res.profile
        row = {"t_start_s": a, "t_end_s": b, "frames": len(paths),
               "beads": float(np.mean(res.series["count"]))}
        for name, (lo, hi) in (("entrance", ENTRANCE), ("end", END)):
            row[f"Fr_{name}"] = window_mean(p["x/L"], p["Fr"], lo, hi)
            row[f"depth_{name}_mm"] = 1e3 * window_mean(p["x/L"], p["depth"], lo, hi)
        prev = rows[-1] if rows else None
        for name in ("entrance", "end"):
            row[f"dFr_{name}"] = row[f"Fr_{name}"] - prev[f"Fr_{name}"] if prev else math.nan
        rows.append(row)
    if not rows:
        raise ValueError(f"{case}: no window of {width:g} s with two dumps or more between "
                         f"{t0:g} and {t1:g} s")
    return rows


def write_csv(rows: Sequence[dict], out: Path, case: Path, width: float) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    fmt = {"t_start_s": "{:.4g}", "t_end_s": "{:.4g}", "frames": "{:d}", "beads": "{:.0f}"}
    lines = [f"# {case}: the answer by {width:g} s window (cfddem.chutewindows); Fr = u/sqrt(g h),",
             f"# entrance x/L {ENTRANCE[0]:g}..{ENTRANCE[1]:g}, end {END[0]:g}..{END[1]:g}; "
             "dFr_*: the change since the window before; beads: the mean count of flowing beads",
             ",".join(COLUMNS)]
    for r in rows:
        lines.append(",".join(fmt.get(c, "{:.4f}").format(r[c]) for c in COLUMNS))
    out.write_text("\n".join(lines) + "\n")


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.chutewindows", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", type=Path, default=Path("."))
    ap.add_argument("--window", type=float, default=0.5, help="window length [s]")
    ap.add_argument("--from", dest="t_from", type=float, help="start of the first window [s] "
                    "(default: the first dump)")
    ap.add_argument("--to", dest="t_to", type=float, help="end of the last window [s]")
    ap.add_argument("--out", type=Path, help="CSV (default: <case>/post/windows.csv)")
    args = ap.parse_args(argv)
    case = args.case.resolve()
    try:
        rows = windows(case, args.window, args.t_from, args.t_to)
    except (FileNotFoundError, KeyError, ValueError) as e:
        print(f"chutewindows: {e.args[0] if isinstance(e, KeyError) else e}", file=sys.stderr)
        return 1
    out = args.out or case / "post/windows.csv"
    write_csv(rows, out, case, args.window)
    print(f"{'window [s]':>14s} {'Fr entrance':>12s} {'Fr end':>8s} {'change':>8s} "
          f"{'depth end [mm]':>15s}")
    for r in rows:
        change = "" if math.isnan(r["dFr_end"]) else f"{r['dFr_end']:+.3f}"
        print(f"{r['t_start_s']:6.3g} - {r['t_end_s']:<5.3g} {r['Fr_entrance']:12.3f} "
              f"{r['Fr_end']:8.3f} {change:>8s} {r['depth_end_mm']:15.2f}")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
