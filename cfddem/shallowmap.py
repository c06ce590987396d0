"""Regime map over (F0, b_c/b_0): theory's curves, the shallow model's regimes, DEM runs on it.

F0 is the upstream Froude number at the gate, b_c/b_0 the contraction ratio.

* Curves (:mod:`cfddem.theory`): ``B_crit(F0)`` (smooth flow passes above it) and
  ``B_jump(F0)`` (no steady jump above it); between them theory allows smooth supercritical
  flow or a steady jump in the contraction (multiple states).
* Model points (:mod:`cfddem.shallow`), for each friction setting (``none`` on a horizontal
  channel; ``coulomb`` with ``mu = tan(phi)`` on its natural slope phi, gravity balanced by
  friction as theory assumes) and each history: ``dry`` (the empty chute fills, as in the DEM)
  and ``filled`` (the chute starts blocked, at rest at the energy depth of critical flow at the
  throat). The channel has the Fig. 4 chute's proportions (straight part 0.57 L, then the
  contraction to the outlet), lengths in units of the inflow depth h0 (inviscid and balanced
  flows are scale free), F0 = u0/sqrt(g cos(phi) h0) at the gate.
* DEM runs: ``(F0, b_c/b_0, observed regime, label)`` (:func:`place_runs`), compared with theory
  and with the model at that point (both histories); the chute paper's Froude number is
  ``u/sqrt(g h)``: give ``--fr-convention g`` (and ``--phi``) to convert to ``u/sqrt(g cos(phi)
  h)``.

What the model finds for the inviscid case: a dry start stays smooth down to B_crit and chokes
(a bore runs to the gate: reservoir) below it; a filled start keeps the reservoir below B_jump
and is washed out (smooth supercritical flow) above it. So the model reproduces both of
theory's curves, as the boundaries of two histories. Between them, theory's steady jump in
the contraction is a fixed point of the model (it stands where theory puts it) but an unstable
one: displaced downstream it is washed out, upstream it runs to the gate; so the model's
states there are supercritical or reservoir, never a lasting jump.

Command::

    python -m cfddem.shallowmap --out post/regime-map
    python -m cfddem.shallowmap --out map --dem 2.5 0.38 reservoir "chuteDry paper" \\
        --fr-convention g --phi 19
    python -m cfddem.shallowmap --out map --runs dem_runs.csv   # columns F0,ratio,regime,label
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import theory
from .shallow import REGIMES, Channel, Friction, Model, classify

#: the Fig. 4 chute's straight part over the contraction length (0.116 m / 0.204 m)
UPSTREAM_OVER_L = 0.116 / 0.204
#: contraction length in inflow depths (any: the inviscid/balanced problem is scale free)
L_OVER_H0 = 10.0
HISTORIES = ("dry", "filled")
STEADY_TOL = 1e-5    # run_steady's residual (its own default): a regime needs no finer profile
SETTINGS = ("none", "coulomb")
MARKERS = {"supercritical": ("o", "C2"), "jump-contraction": ("^", "C1"),
           "jump-upstream": ("s", "C4"), "jump-downstream": ("v", "C5"),
           "reservoir": ("x", "C3"), "subcritical": ("D", "C0")}
#: DEM labels accepted for the observed regime, mapped onto the model's names
ALIASES = {"smooth": "supercritical", "super": "supercritical", "jump": "jump-contraction",
           "choked": "reservoir", "bore": "reservoir"}


@dataclass
class Point:
    friction: str
    phi: float
    F0: float
    ratio: float
    history: str
    regime: str
    jump_x_over_L: float | None
    steady: bool
    theory: str


def model_point(F0: float, ratio: float, setting: str = "none", phi: float = 19.0,
                history: str = "dry", n: int = 120, t_transits: float = 150.0) -> Point:
    """The model's regime at one (F0, b_c/b_0) for a friction setting and a history."""
    if setting not in SETTINGS:
        raise ValueError(f"setting must be one of {', '.join(SETTINGS)}, got {setting!r}")
    angle = phi if setting == "coulomb" else 0.0
    # g_n = 1: lengths in h0, speeds in sqrt(g_n h0)
    g = 1.0 / math.cos(math.radians(angle))
    L = L_OVER_H0
    ch = Channel(L * (1 + UPSTREAM_OVER_L), 1.0, ratio, L * UPSTREAM_OVER_L, L, angle)
    fr = Friction("coulomb", mu=math.tan(math.radians(angle))) if setting == "coulomb" \
        else Friction()
    m = Model(ch, n, fr, "gate", "free", (1.0, F0), g=g)
    m.initial(history)

    def stop(mm: Model) -> str | None:
        return "reservoir" if classify(mm)[0] == "reservoir" else None

    # from an empty chute a choked inlet is final (the bore has drowned the gate and nothing
    # can wash it out below B_crit); a filled start begins choked, so it marches on
    st = m.run_steady(STEADY_TOL, t_max=t_transits * ch.length / (F0 + 1.0),
                      stop=stop if history == "dry" else None)
    regime, zj = classify(m)
    return Point(setting, angle, F0, ratio, history, regime,
                 None if zj is None else (zj - ch.z_start) / ch.contraction_length,
                 st.converged or st.stopped_by == "reservoir", theory.predict(F0, ratio).regime)


def compute_map(frs: Sequence[float], ratios: Sequence[float],
                settings: Sequence[str] = SETTINGS, histories: Sequence[str] = HISTORIES,
                phi: float = 19.0, n: int = 120, progress: bool = False) -> list[Point]:
    out = []
    for s in settings:
        for h in histories:
            for f in frs:
                for r in ratios:
                    out.append(model_point(f, r, s, phi, h, n))
                    if progress:
                        p = out[-1]
                        print(f"{s:>8s} {h:>6s} F0={f:<5.3g} B={r:<5.3g} -> {p.regime}"
                              f" (theory {p.theory})", flush=True)
    return out


def write_map(points: Sequence[Point], path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        f.write("# shallow-model regimes on the (F0, b_c/b_0) grid; F0 = u0/sqrt(g cos(phi) h0)"
                "; theory = cfddem.theory.predict\n")
        w = csv.writer(f)
        w.writerow(["friction", "phi", "F0", "ratio", "history", "regime", "jump_x_over_L",
                    "steady", "theory"])
        for p in points:
            w.writerow([p.friction, f"{p.phi:g}", f"{p.F0:.6g}", f"{p.ratio:.6g}", p.history,
                        p.regime, "" if p.jump_x_over_L is None else f"{p.jump_x_over_L:.4f}",
                        int(p.steady), p.theory])
    return path


def read_map(path: str | Path) -> list[Point]:
    out = []
    with open(path, newline="") as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        for r in rows:
            out.append(Point(r["friction"], float(r["phi"]), float(r["F0"]), float(r["ratio"]),
                             r["history"], r["regime"],
                             float(r["jump_x_over_L"]) if r["jump_x_over_L"] else None,
                             bool(int(r["steady"])), r["theory"]))
    return out


@dataclass
class Run:
    F0: float
    ratio: float
    regime: str
    label: str = ""


def normalise_regime(name: str) -> str:
    k = name.strip().lower()
    k = ALIASES.get(k, k)
    if k not in REGIMES:
        raise ValueError(f"unknown regime {name!r} (use one of {', '.join(REGIMES)} or "
                         f"{', '.join(ALIASES)})")
    return k


def to_gcos(fr: float, convention: str, phi: float) -> float:
    """A Froude number as u/sqrt(g cos(phi) h) from ``convention`` 'gcos' or 'g' (u/sqrt(g h))."""
    if convention == "gcos":
        return fr
    if convention == "g":
        return fr / math.sqrt(math.cos(math.radians(phi)))
    raise ValueError(f"Froude convention must be 'gcos' or 'g', got {convention!r}")


def read_runs(path: str | Path) -> list[Run]:
    """DEM runs from a CSV with columns F0, ratio, regime[, label] (``#`` comments)."""
    runs = []
    with open(path, newline="") as f:
        rows = csv.DictReader(line for line in f if line.strip() and not line.startswith("#"))
        missing = {"F0", "ratio", "regime"} - set(rows.fieldnames or [])
        if missing:
            raise ValueError(f"{path}: missing column(s) {', '.join(sorted(missing))}")
        for i, r in enumerate(rows, 2):
            try:
                runs.append(Run(float(r["F0"]), float(r["ratio"]), normalise_regime(r["regime"]),
                                r.get("label") or f"run {i - 1}"))
            except ValueError as exc:
                raise ValueError(f"{path}:{i}: {exc}") from None
    return runs


def place_runs(runs: Iterable[Run], settings: Sequence[str] = ("none",), phi: float = 19.0,
               n: int = 120) -> list[dict]:
    """Each DEM run against theory and the model at its (F0, ratio), both histories."""
    out = []
    for r in runs:
        row = {"label": r.label, "F0": r.F0, "ratio": r.ratio, "observed": r.regime,
               "theory": theory.predict(r.F0, r.ratio).regime}
        pr = theory.predict(r.F0, r.ratio)
        allowed = {pr.regime} | ({"supercritical", "jump-contraction"} if pr.multiple_states
                                 else set())
        allowed = {"jump-contraction" if a == "jump" else a for a in allowed}
        row["theory_agrees"] = r.regime in allowed
        for s in settings:
            states = {h: model_point(r.F0, r.ratio, s, phi, h, n).regime for h in HISTORIES}
            for h, reg in states.items():
                row[f"model_{s}_{h}"] = reg
            row[f"model_{s}_agrees"] = r.regime in states.values()
        out.append(row)
    return out


def map_figure(points: Sequence[Point], runs: Sequence[Run] = (), fr_max: float | None = None):
    """One panel per friction setting: theory's curves, the model's regimes (filled markers:
    dry start; large open markers: filled start) and the DEM runs (stars, labelled)."""
    from matplotlib.figure import Figure
    settings = [s for s in SETTINGS if any(p.friction == s for p in points)] or ["none"]
    fig = Figure(figsize=(5.6 * len(settings), 4.6))
    axs = fig.subplots(1, len(settings), squeeze=False)[0]
    fmax = fr_max or max([p.F0 for p in points] + [r.F0 for r in runs] + [2.0]) * 1.05
    f = np.linspace(0.05, fmax, 400)
    fs = f[f > 1]
    for ax, s in zip(axs, settings):
        ax.plot(f, theory.critical_ratio(f), "k-", lw=1.2, label=r"theory $B_{crit}$")
        ax.plot(fs, theory.jump_ratio_boundary(fs), "k--", lw=1.2, label=r"theory $B_{jump}$")
        seen = set()
        for p in points:
            if p.friction != s:
                continue
            mk, col = MARKERS.get(p.regime, ("+", "k"))
            lab = f"{p.regime} ({p.history} start)"
            if p.history == "dry":
                ax.plot(p.F0, p.ratio, mk, color=col, ms=5,
                        label=lab if lab not in seen else None)
            else:
                ax.plot(p.F0, p.ratio, mk, mfc="none", mec=col, ms=10, mew=1.0,
                        label=lab if lab not in seen else None)
            seen.add(lab)
        for r in runs:
            mk, col = MARKERS.get(r.regime, ("+", "k"))
            ax.plot(r.F0, r.ratio, "*", color=col, ms=13, mec="k", mew=0.6)
            ax.annotate(f"{r.label}: {r.regime}", (r.F0, r.ratio), fontsize=6,
                        xytext=(4, 4), textcoords="offset points")
        slope = next((p.phi for p in points if p.friction == s), 19.0)
        title = ("frictionless, horizontal" if s == "none" else
                 rf"Coulomb $\mu=\tan\phi$, $\phi$={slope:g} deg")
        ax.set_title(f"shallow model: {title}", fontsize=8)
        ax.set_xlabel(r"upstream Froude number $F_0 = u_0/\sqrt{g h_0 \cos\phi}$ [-]")
        ax.set_ylabel(r"contraction ratio $b_c/b_0$ [-]")
        ax.set_xlim(0, fmax)
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    return fig


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.shallowmap", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="regime-map", help="output folder (default: %(default)s)")
    p.add_argument("--fr", type=float, nargs="+", default=[1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5],
                   help="F0 values of the grid")
    p.add_argument("--ratios", type=float, nargs="+",
                   default=[0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9],
                   help="b_c/b_0 values of the grid")
    p.add_argument("--settings", nargs="+", choices=SETTINGS, default=list(SETTINGS))
    p.add_argument("--phi", type=float, default=19.0, help="slope of the coulomb setting, and "
                   "of the DEM runs for --fr-convention g [deg]")
    p.add_argument("--cells", type=int, default=120)
    p.add_argument("--from-csv", help="plot a map CSV written before instead of computing")
    p.add_argument("--runs", help="CSV of DEM runs: F0, ratio, regime[, label]")
    p.add_argument("--dem", nargs=4, action="append", metavar=("F0", "RATIO", "REGIME", "LABEL"),
                   default=[], help="one DEM run (repeatable)")
    p.add_argument("--fr-convention", choices=["gcos", "g"], default="gcos",
                   help="the DEM runs' F0: u/sqrt(g cos(phi) h) (gcos) or u/sqrt(g h) (g)")
    a = p.parse_args(argv)
    try:
        runs = read_runs(a.runs) if a.runs else []
        runs += [Run(float(f), float(r), normalise_regime(g), lab) for f, r, g, lab in a.dem]
        runs = [Run(to_gcos(r.F0, a.fr_convention, a.phi), r.ratio, r.regime, r.label)
                for r in runs]
        for r in runs:
            if not (r.F0 > 0 and 0 < r.ratio <= 1):
                raise ValueError(f"run {r.label!r}: need F0 > 0 and 0 < ratio <= 1")
        out = Path(a.out)
        if a.from_csv:
            points = read_map(a.from_csv)
        else:
            points = compute_map(a.fr, a.ratios, a.settings, HISTORIES, a.phi, a.cells, True)
            print(write_map(points, out / "regime_map.csv"))
    except (ValueError, FileNotFoundError, KeyError) as exc:
        print(f"shallowmap: error: {exc}", file=sys.stderr)
        return 2
    if runs:
        rows = place_runs(runs, a.settings, a.phi, a.cells)
        path = out / "dem_runs.csv"
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        for r in rows:
            print(", ".join(f"{k}={v}" for k, v in r.items()))
        print(path)
    fig = map_figure(points, runs)
    png = out / "regime_map.png"
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=130)
    print(png)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
