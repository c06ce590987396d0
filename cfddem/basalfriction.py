"""Basal friction of the shallow model fitted to uniform-chute DEM runs (cases/shallowCalibration).

``python -m cfddem.basalfriction post/runs/phi<deg>_H<m>.dat ... --dp DP --out post``

Each input is the ``fix ave/time`` file of one periodic uniform-chute run (columns: step, time,
mean streamwise velocity u, mean bead height <y>, bead count) at the inclination and layer depth
its name gives. A layer with no walls obeys ``du/dt = g sin(phi) - mu g cos(phi)``, so every
window of the run (after the layer has settled) is a sample of the effective basal friction

    mu = tan(phi) - (du/dt) / (g cos(phi))

at the layer's depth ``h = 2 <y>`` (less the floor particles' half-height) and
``Fr = u / sqrt(g cos(phi) h)``. The samples are fitted with the shallow model's ``pouliquen``
law (:class:`cfddem.shallow.Friction`)::

    mu(h, Fr) = tan d1 + (tan d2 - tan d1) / (1 + c h / (d_p Fr)),   c = beta / A

(linear least squares in ``tan d1``, ``tan d2`` for each ``c`` of a logarithmic grid, refined by
golden section). Only ``c`` is fixed by flowing samples; ``beta`` (which sets where the law's
static branch starts, Fr = beta) is kept from the constants dictionary and ``A = beta / c``.
Uncertainties: the standard deviation of the constants over a bootstrap of whole runs (the
samples of one run are correlated in time, so the residual scatter alone would understate it).

Writes ``samples.csv``, ``fit.json``, ``friction.png`` (mu against Fr, the fit at each depth) and
``shallowProperties``: the model's constants dictionary with the fitted ``pouliquen`` block
(``python -m cfddem.shallow --constants <out>/shallowProperties``).
"""
from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from cfddem.shallow import CONSTANTS, G, load_constants

NAME = re.compile(r"phi([0-9.]+)_H([0-9.eE+-]+)\.dat$")
COLUMNS = ["phi_deg", "H_m", "t_s", "u_m_s", "h_m", "Fr", "mu_eff", "alpha"]
C_GRID = (-4, 2, 61)     # log10 range and points of the coarse search for c = beta/A (ten a
                         # decade): c is the one nonlinear constant, tan d1 and tan d2 linear
GOLDEN_STEPS = 60        # golden-section steps on the bracket: 0.618^60 ~ 3e-13 of it
#: (h [m], Fr) where the fit's bootstrap spread is reported: the layers of
#: cases/shallowCalibration (DEPTHS) at the chute's Froude numbers
SPREAD_AT = [(h, fr) for h in (0.003, 0.005, 0.008) for fr in (1.0, 2.0, 3.0)]


def read_run(path: Path) -> tuple[float, float, np.ndarray]:
    """(phi [deg], H [m], (n, 4) array of t, u, <y>, count) of one run's file."""
    m = NAME.search(path.name)
    if not m:
        raise ValueError(f"{path}: name must be phi<deg>_H<m>.dat")
    rows = [line.split() for line in path.read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    try:
        a = np.array([[float(v) for v in r[1:5]] for r in rows])
    except (ValueError, IndexError) as exc:
        raise ValueError(f"{path}: not a fix ave/time file of t, u, <y>, count ({exc})") from exc
    if a.ndim != 2 or len(a) < 10:
        raise ValueError(f"{path}: fewer than 10 samples")
    return float(m.group(1)), float(m.group(2)), a


def samples(phi: float, series: np.ndarray, dp: float, floor: float, t_skip: float,
            window: float, min_speed: float, area: float, g: float = G) -> np.ndarray:
    """Rows of COLUMNS[2:] from one run: a straight-line fit of u(t) over each window
    (half-overlapping) after t_skip gives du/dt; h and u are the window's means; the layer's
    solid fraction is the beads' volume over area h (area: the periodic box's floor)."""
    t, u, y, n = series[:, 0], series[:, 1], series[:, 2], series[:, 3]
    vp = math.pi / 6.0 * dp ** 3
    cphi, tphi = math.cos(math.radians(phi)), math.tan(math.radians(phi))
    out = []
    t0 = t_skip
    while t0 + window <= t[-1] + 1e-12:
        k = (t >= t0 - 1e-12) & (t <= t0 + window + 1e-12)
        if k.sum() >= 4:
            a = float(np.polyfit(t[k], u[k], 1)[0])
            um = float(np.mean(u[k]))
            h = float(2.0 * np.mean(y[k]) - (0.5 * floor * dp if floor > 0 else 0.0))
            if um >= min_speed and h > 0:
                fr = um / math.sqrt(g * cphi * h)
                out.append([float(np.mean(t[k])), um, h, fr, tphi - a / (g * cphi),
                            float(np.mean(n[k])) * vp / (area * h)])
        t0 += 0.5 * window
    return np.array(out).reshape(-1, 6)


def _lsq(c: float, h: np.ndarray, fr: np.ndarray, mu: np.ndarray, dp: float
         ) -> tuple[float, float, float]:
    """(tan d1, tan d2, sum of squares) of the best fit at a given c."""
    s = 1.0 / (1.0 + c * h / (dp * fr))
    M = np.column_stack([1.0 - s, s])
    coef, *_ = np.linalg.lstsq(M, mu, rcond=None)
    r = M @ coef - mu
    return float(coef[0]), float(coef[1]), float(r @ r)


def fit(h: np.ndarray, fr: np.ndarray, mu: np.ndarray, dp: float) -> dict[str, float]:
    """The law's constants: c over a log grid, then golden section on the best bracket."""
    grid = np.logspace(*C_GRID)
    ss = [_lsq(c, h, fr, mu, dp)[2] for c in grid]
    i = int(np.argmin(ss))
    lo, hi = math.log(grid[max(i - 1, 0)]), math.log(grid[min(i + 1, len(grid) - 1)])
    phi_g = 0.5 * (math.sqrt(5.0) - 1.0)
    for _ in range(GOLDEN_STEPS):
        a, b = hi - phi_g * (hi - lo), lo + phi_g * (hi - lo)
        if _lsq(math.exp(a), h, fr, mu, dp)[2] < _lsq(math.exp(b), h, fr, mu, dp)[2]:
            hi = b
        else:
            lo = a
    c = math.exp(0.5 * (lo + hi))
    t1, t2, s2 = _lsq(c, h, fr, mu, dp)
    return {"tan_delta1": t1, "tan_delta2": t2, "c": c,
            "rms": math.sqrt(s2 / len(mu)), "at_grid_edge": i in (0, len(grid) - 1)}


def law(p: dict[str, float], h: np.ndarray | float, fr: np.ndarray | float, dp: float
        ) -> np.ndarray:
    return p["tan_delta1"] + (p["tan_delta2"] - p["tan_delta1"]) / (
        1.0 + p["c"] * np.asarray(h) / (dp * np.asarray(fr)))


def bootstrap(runs: list[np.ndarray], dp: float, n: int, seed: int,
              points: Sequence[tuple[float, float]]) -> tuple[dict[str, float], list[float]]:
    """Standard deviations over fits to runs drawn with replacement: of the constants (strongly
    correlated) and of the fitted mu at each (h, Fr) of ``points`` (what the model uses)."""
    rng = np.random.default_rng(seed)
    got, pred = [], []
    for _ in range(n):
        pick = [runs[i] for i in rng.integers(0, len(runs), len(runs))]
        s = np.vstack(pick)
        p = fit(s[:, 2], s[:, 3], s[:, 4], dp)
        got.append([p["tan_delta1"], p["tan_delta2"], math.log(p["c"])])
        pred.append([float(law(p, h, fr, dp)) for h, fr in points])
    g = np.array(got)
    return ({"tan_delta1": float(g[:, 0].std(ddof=1)), "tan_delta2": float(g[:, 1].std(ddof=1)),
             "log_c": float(g[:, 2].std(ddof=1))},
            [float(v) for v in np.array(pred).std(axis=0, ddof=1)])


def write_constants(template: Path, out: Path, p: dict, beta: float, dp: float, alpha: float,
                    status: str) -> None:
    """``out``: the constants dictionary of ``template`` with the fitted pouliquen block, the
    layers' solid fraction as alphaBulk, and the status (edited by cfddem.caselayer)."""
    from cfddem.caselayer import set_entries
    out.write_text(template.read_text())
    set_entries(out, {
        "status": f'"{status}"', "alphaBulk": round(alpha, 4),
        "pouliquen/delta1": math.degrees(math.atan(p["tan_delta1"])),
        "pouliquen/delta2": math.degrees(math.atan(p["tan_delta2"])),
        "pouliquen/A": beta / p["c"], "pouliquen/beta": beta, "pouliquen/gamma": 0,
        "pouliquen/d_p": dp})


def figure(path: Path, table: np.ndarray, p: dict, dp: float, floor: float) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    phis = sorted(set(table[:, 0]))
    depths = sorted(set(table[:, 1]))
    markers = "os^vDP*X"
    cmap = plt.get_cmap("viridis")
    for i, ph in enumerate(phis):
        for j, H in enumerate(depths):
            k = (table[:, 0] == ph) & (table[:, 1] == H)
            if k.any():
                ax.plot(table[k, 5], table[k, 6], markers[j % len(markers)], ms=4,
                        color=cmap(i / max(len(phis) - 1, 1)),
                        label=f"{ph:g}°" if j == 0 else None)
    fr = np.linspace(max(table[:, 5].min(), 1e-3), table[:, 5].max(), 200)
    for j, H in enumerate(depths):
        h = float(np.median(table[table[:, 1] == H, 4]))
        ax.plot(fr, law(p, h, fr, dp), "k-", lw=1, alpha=0.4 + 0.6 * j / max(len(depths) - 1, 1))
        ax.annotate(f"fit, h = {h * 1e3:.1f} mm ({markers[j % len(markers)]})",
                    (fr[-1], float(law(p, h, fr[-1], dp))), fontsize=7, ha="right",
                    va="bottom")
    ax.set_xlabel("Froude number Fr = u / sqrt(g cos(phi) h) [-]")
    ax.set_ylabel("effective basal friction tan(phi) - a/(g cos(phi)) [-]")
    where = "the smooth plane" if floor == 0 else f"particles of {floor:g} d_p"
    ax.set_title(f"basal friction on {where} (uniform chute DEM), colour: inclination",
                 fontsize=9)
    ax.legend(fontsize=7, ncol=2, title="phi", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.basalfriction", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+", type=Path)
    ap.add_argument("--dp", type=float, required=True, help="bead diameter [m]")
    ap.add_argument("--floor", type=float, default=0.0,
                    help="floor particles' diameter over d_p (0: the plane; default 0)")
    ap.add_argument("--t-skip", type=float, default=0.3,
                    help="the layer's settling after insertion, left out [s] (default 0.3)")
    ap.add_argument("--window", type=float, default=0.1,
                    help="length of the windows du/dt is fitted over [s] (default 0.1)")
    ap.add_argument("--min-speed", type=float, default=0.02,
                    help="slower windows (an arresting layer: static friction) are left out "
                         "[m/s] (default 0.02)")
    ap.add_argument("--area", type=float, required=True,
                    help="the periodic box's floor area Lx Lz [m2] (for the solid fraction)")
    ap.add_argument("--constants", type=Path, default=CONSTANTS,
                    help="the dictionary whose pouliquen block is replaced by the fit "
                         "(and whose beta is kept)")
    ap.add_argument("--bootstrap", type=int, default=200, help="bootstrap fits (default 200)")
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--out", type=Path, default=Path("post"))
    a = ap.parse_args(argv)
    try:
        runs = sorted(read_run(f) for f in a.files)
        beta = float(load_constants(a.constants)["pouliquen"]["beta"])
    except (OSError, ValueError, KeyError) as exc:
        print(f"basalfriction: error: {exc}", file=sys.stderr)
        return 2
    per_run, rows = [], []
    for phi, H, s in runs:
        smp = samples(phi, s, a.dp, a.floor, a.t_skip, a.window, a.min_speed, a.area)
        state = "arrested" if len(smp) == 0 else (
            f"Fr {smp[:, 3].min():.2f}-{smp[:, 3].max():.2f}, "
            f"mu {smp[:, 4].min():.3f}-{smp[:, 4].max():.3f}")
        print(f"phi {phi:g} deg, H {H * 1e3:g} mm: {len(smp)} samples, {state}")
        if len(smp):
            per_run.append(smp)
            rows.append(np.column_stack([np.full(len(smp), phi), np.full(len(smp), H), smp]))
    if len(per_run) < 2:
        print("basalfriction: error: fewer than two runs with flowing samples", file=sys.stderr)
        return 2
    table = np.vstack(rows)
    p = fit(table[:, 4], table[:, 5], table[:, 6], a.dp)
    points = SPREAD_AT
    err, mu_std = bootstrap(per_run, a.dp, a.bootstrap, a.seed, points)
    resid = table[:, 6] - law(p, table[:, 4], table[:, 5], a.dp)
    result = {
        "law": "mu = tan d1 + (tan d2 - tan d1) / (1 + c h/(d_p Fr)), c = beta/A",
        "floor_over_dp": a.floor, "d_p": a.dp, "runs": len(runs),
        "runs_flowing": len(per_run), "samples": int(len(table)),
        "t_skip": a.t_skip, "window": a.window,
        "Fr_range": [float(table[:, 5].min()), float(table[:, 5].max())],
        "h_range_m": [float(table[:, 4].min()), float(table[:, 4].max())],
        "tan_delta1": p["tan_delta1"], "tan_delta2": p["tan_delta2"], "c": p["c"],
        "delta1_deg": math.degrees(math.atan(p["tan_delta1"])),
        "delta2_deg": math.degrees(math.atan(p["tan_delta2"])),
        "beta_kept": beta, "A": beta / p["c"],
        "bootstrap_std": err, "bootstrap_fits": a.bootstrap,
        "mu_at": [{"h_m": h, "Fr": fr, "mu": float(law(p, h, fr, a.dp)), "bootstrap_std": sd}
                  for (h, fr), sd in zip(points, mu_std)],
        "rms_residual": float(np.sqrt(np.mean(resid ** 2))),
        "max_abs_residual": float(np.max(np.abs(resid))),
        "c_at_grid_edge": p["at_grid_edge"],
        "alpha_layer_median": float(np.median(table[:, 7])),
        "alpha_layer_range": [float(table[:, 7].min()), float(table[:, 7].max())],
    }
    a.out.mkdir(parents=True, exist_ok=True)
    np.savetxt(a.out / "samples.csv", table, delimiter=",", header=",".join(COLUMNS),
               comments="", fmt="%.6g")
    (a.out / "fit.json").write_text(json.dumps(result, indent=2) + "\n")
    status = (f"calibrated: cfddem.basalfriction, {len(per_run)} uniform-chute DEM runs, "
              f"floor {a.floor:g} d_p, Fr {result['Fr_range'][0]:.2g}-{result['Fr_range'][1]:.2g}")
    write_constants(a.constants, a.out / "shallowProperties", p, beta, a.dp,
                    result["alpha_layer_median"], status)
    figure(a.out / "friction.png", table, p, a.dp, a.floor)
    print(f"fit: tan d1 = {p['tan_delta1']:.4f} +- {err['tan_delta1']:.4f}, tan d2 = "
          f"{p['tan_delta2']:.4f} +- {err['tan_delta2']:.4f}, c = {p['c']:.4g} "
          f"(log c +- {err['log_c']:.3f}); rms residual {result['rms_residual']:.4f} over "
          f"{len(table)} samples")
    if p["at_grid_edge"]:
        print("basalfriction: warning: c at the edge of its grid: the depths sampled do not fix "
              "the law's depth scale (run more than one depth)", file=sys.stderr)
    for f in ("samples.csv", "fit.json", "shallowProperties", "friction.png"):
        print(a.out / f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
