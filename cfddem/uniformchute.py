"""Uniform chute flow on a floor: steady or accelerating (cases/verification/uniformChute).

``python -m cfddem.uniformchute results/floor_*.dat --dp DP --out results``

Each input is the ``fix ave/time`` file of one run (columns: time, mean streamwise velocity u,
mean height <y> of the beads, bead count); its name ``floor_<dFloor/d_p>.dat`` says the floor.
For each floor: the acceleration du/dt from a straight-line fit over the last third of the
run, the final u, the depth h = 2 <y> (a uniform layer on the floor), the Froude number
u/sqrt(g h cos phi) is left to the reader (h includes the floor roughness), and a verdict:
``accelerating`` (du/dt > ``--steady-accel``), ``arrested`` (u below ``--arrest-speed``) or
``steady``. Writes ``uniform.csv`` (t, u per floor), ``summary.json`` and ``uniform.png``.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np


def read_series(path: Path) -> np.ndarray:
    """(n, 4) time, u, <y>, count of a fix ave/time file."""
    rows = [line.split() for line in path.read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    a = np.array([[float(v) for v in r[1:5]] for r in rows])
    if a.ndim != 2 or len(a) < 6:
        raise ValueError(f"{path}: fewer than 6 samples")
    return a


def floor_of(path: Path) -> float:
    m = re.search(r"floor_([0-9.eE+-]+)\.dat$", path.name)
    if not m:
        raise ValueError(f"{path}: name must be floor_<dFloor/d_p>.dat")
    return float(m.group(1))


def verdict(t: np.ndarray, u: np.ndarray, steady_accel: float, arrest_speed: float) -> dict:
    k = t >= t[0] + 2.0 / 3.0 * (t[-1] - t[0])
    slope = float(np.polyfit(t[k], u[k], 1)[0])
    u_end = float(np.mean(u[k][-max(1, k.sum() // 4):]))
    if abs(u_end) < arrest_speed:
        state = "arrested"
    elif slope > steady_accel:
        state = "accelerating"
    else:
        state = "steady"
    return {"accel_last_third": slope, "u_end": u_end, "state": state}


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.uniformchute", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+", type=Path)
    ap.add_argument("--dp", type=float, required=True, help="bead diameter [m]")
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--steady-accel", type=float, default=0.05,
                    help="largest |du/dt| of a steady flow [m/s2] (default 0.05)")
    ap.add_argument("--arrest-speed", type=float, default=1e-3,
                    help="below this mean speed the layer has stopped [m/s] (default 1e-3)")
    a = ap.parse_args(argv)
    try:
        runs = sorted((floor_of(f), read_series(f)) for f in a.files)
    except (OSError, ValueError) as e:
        print(f"uniformchute: {e}", file=sys.stderr)
        return 1
    a.out.mkdir(parents=True, exist_ok=True)
    summary = {}
    for fl, s in runs:
        v = verdict(s[:, 0], s[:, 1], a.steady_accel, a.arrest_speed)
        v["depth_end_m"] = float(2 * np.mean(s[-5:, 2]) - (fl * a.dp / 2 if fl > 0 else 0.0))
        v["beads"] = int(s[-1, 3])
        summary[f"{fl:g}"] = v
        print(f"floor dFloor/d_p = {fl:g}: u_end {v['u_end']:.4f} m/s, du/dt over the last "
              f"third {v['accel_last_third']:+.3f} m/s2, depth {v['depth_end_m'] * 1e3:.2f} mm: "
              f"{v['state']}")
    (a.out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    n = min(len(s) for _, s in runs)
    cols = ["t_s"] + [f"u_floor{fl:g}_m_s" for fl, _ in runs]
    data = np.column_stack([runs[0][1][:n, 0]] + [s[:n, 1] for _, s in runs])
    np.savetxt(a.out / "uniform.csv", data, delimiter=",", header=",".join(cols), comments="")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for fl, s in runs:
        lab = "smooth plane" if fl == 0 else f"particles d = {fl:g} d_p"
        ax.plot(s[:, 0], s[:, 1], label=f"{lab}: {summary[f'{fl:g}']['state']}")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("mean streamwise velocity u [m/s]")
    ax.set_title("uniform chute flow on a floor (periodic, no walls)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out / "uniform.png", dpi=120)
    print(f"wrote {a.out / 'summary.json'}, {a.out / 'uniform.csv'}, {a.out / 'uniform.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
