"""PNG plots in the style of the chute paper's Figs. 3 and 5 (matplotlib, Agg backend).

Command: ``python -m scripts.plots run1/profiles.csv run2/profiles.csv --labels dry wet -o fig5.png``
draws the cross-sectional alpha, depth, streamwise velocity and Froude number of each run along
the stream coordinate (Fig. 5 style: several runs, one panel per quantity).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Mapping, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .tables import read_table  # noqa: E402

LABELS = {
    "alpha": r"$\langle\alpha\rangle$ (cross-section)",
    "alpha_cells": r"$\langle\alpha\rangle$ (flow cells)",
    "depth": "depth h [m]",
    "u": "streamwise velocity u [m/s]",
    "Fr": r"Fr = u/$\sqrt{gh}$",
    "Fr_gcos": r"Fr = u/$\sqrt{gh\cos\phi}$",
    "q": r"volume flux q [m$^3$/s]",
}
STYLES = ["-", "--", ":", "-."]


def plot_profiles(runs: Sequence[tuple[Mapping[str, np.ndarray], str]], path: str | Path,
                  quantities: Sequence[str] = ("alpha", "depth", "u", "Fr"),
                  coord: str = "z", title: str = "") -> Path:
    """One panel per quantity, one line per run (``runs = [(columns, label), ...]``)."""
    quantities = [q for q in quantities if any(q in r for r, _ in runs)]
    fig, axs = plt.subplots(len(quantities), 1, figsize=(6.4, 2.2 * len(quantities) + 0.6),
                            sharex=True, squeeze=False)
    for ax, q in zip(axs[:, 0], quantities):
        for k, (cols, label) in enumerate(runs):
            if q in cols and coord in cols:
                ax.plot(cols[coord], cols[q], STYLES[k % len(STYLES)], color=f"C{k}", label=label)
        if q.startswith("Fr"):
            ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set_ylabel(LABELS.get(q, q), fontsize=8)
        ax.grid(alpha=0.3)
    axs[0, 0].legend(fontsize=8)
    axs[-1, 0].set_xlabel(coord + (" [m]" if coord in "xyz" else ""))
    if title:
        axs[0, 0].set_title(title, fontsize=9)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return Path(path)


def plot_overlay(x_run: np.ndarray, y_run: np.ndarray, refs: Sequence[dict], path: str | Path,
                 quantity: str, coord: str, run_label: str = "run") -> Path:
    """A run's profile with reference points (error bars where an uncertainty is given)."""
    fig, ax = plt.subplots(figsize=(6.0, 3.6))
    ax.plot(x_run, y_run, "-", color="k", label=run_label)
    for k, r in enumerate(refs):
        err = r.get("uncertainty")
        if err is not None and np.any(np.isfinite(err)):
            ax.errorbar(r["position"], r["value"], yerr=np.nan_to_num(err), fmt="o", ms=3,
                        color=f"C{k}", label=r["source"], capsize=2)
        else:
            ax.plot(r["position"], r["value"], "o--", ms=3, color=f"C{k}", label=r["source"])
    ax.set_xlabel(coord)
    ax.set_ylabel(LABELS.get(quantity, quantity))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return Path(path)


def plot_series(t: np.ndarray, series: Mapping[str, np.ndarray], path: str | Path,
                t_steady: float | None = None, window: tuple[float, float] | None = None) -> Path:
    """Time series (count, fluxes) with the detected steady time and the averaging window."""
    fig, axs = plt.subplots(len(series), 1, figsize=(6.4, 1.8 * len(series) + 0.6), sharex=True,
                            squeeze=False)
    for ax, (name, y) in zip(axs[:, 0], series.items()):
        ax.plot(t, y, "-", lw=1)
        ax.set_ylabel(name, fontsize=8)
        if t_steady is not None:
            ax.axvline(t_steady, color="C3", ls="--", lw=1)
        if window is not None:
            ax.axvspan(*window, color="C2", alpha=0.15)
        ax.grid(alpha=0.3)
    axs[-1, 0].set_xlabel("t [s]")
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m scripts.plots", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("profiles", nargs="+", help="profile CSV files (from scripts.profiles)")
    p.add_argument("--labels", nargs="*", help="one label per file (default: file names)")
    p.add_argument("--quantities", default="alpha,depth,u,Fr",
                   help="comma-separated columns to plot (default: %(default)s)")
    p.add_argument("--coord", default=None, help="x-axis column (default: the file's stream "
                   "coordinate)")
    p.add_argument("-o", "--output", default="profiles.png")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    labels = a.labels or [Path(f).parent.name or Path(f).stem for f in a.profiles]
    if len(labels) != len(a.profiles):
        p.error("give one label per profile file")
    runs = []
    coord = a.coord
    for f, lab in zip(a.profiles, labels):
        cols, meta = read_table(f)
        coord = coord or meta.get("stream_axis", "z")
        runs.append((cols, lab))
    out = plot_profiles(runs, a.output, a.quantities.split(","), coord, a.title)
    print(out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
