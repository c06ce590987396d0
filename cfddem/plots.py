"""PNG plots in the style of the chute paper's Figs. 3 and 5 (matplotlib, Agg backend).

Command: ``python -m cfddem.plots run1/profiles.csv run2/profiles.csv --labels dry wet -o fig5.png``
draws the cross-sectional alpha, depth, streamwise velocity and Froude number of each run along
the stream coordinate (Fig. 5 style: several runs, one panel per quantity), with the
contraction's start and end as vertical lines when the CSVs' metadata give them.

Every axis label carries its unit in brackets (``-``: dimensionless; :func:`label`). The
``*_figure`` functions return the matplotlib figure (tests read the labels back with
:func:`axis_labels`); the ``plot_*`` functions write it as a PNG.
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from .tables import read_table  # noqa: E402

# (description, unit) of the profile, reference and time-series columns; every axis label of
# every PNG carries its unit in brackets ("-" = dimensionless)
QUANTITIES: dict[str, tuple[str, str]] = {
    "alpha": (r"$\langle\alpha\rangle$ (cross-section)", "-"),
    "alpha_cells": (r"$\langle\alpha\rangle$ (flow cells)", "-"),
    "depth": ("depth h", "m"),
    "width": ("flow width", "m"),
    "area": ("flow area", "m$^2$"),
    "u": ("streamwise velocity u", "m/s"),
    "vx": ("velocity $v_x$", "m/s"),
    "vy": ("velocity $v_y$", "m/s"),
    "vz": ("velocity $v_z$", "m/s"),
    "Fr": (r"Fr = u/$\sqrt{gh}$", "-"),
    "Fr_gcos": (r"Fr = u/$\sqrt{gh\cos\phi}$", "-"),
    "q": ("volume flux q", "m$^3$/s"),
    "mass_flux": (r"solid mass flux $\rho_p q$", "kg/s"),
    "line_volume": ("particle volume per length", "m$^2$"),
    "h/h0": ("depth $h/h_0$", "-"),
    "u/u0": ("velocity $u/u_0$", "-"),
    "b/b0": ("width $b/b_0$", "-"),
    "x": ("width position x", "m"),
    "y": ("depth position y", "m"),
    "z": ("stream position z", "m"),
    "x/L": ("x/L (contraction from 0 to 1)", "-"),
    "t": ("t", "s"),
    "count": ("particles", "-"),
}
# units of dump columns by prefix, for the extra averaged fields (--fields)
_PREFIX_UNITS = (("omega", "1/s"), ("v", "m/s"), ("f", "N"), ("t", "N m"))
STYLES = ["-", "--", ":", "-."]
DPI = 130            # the profile and overlay PNGs: screen resolution, some room to zoom
SERIES_DPI = 110     # the time-series PNG: coarser, read for its trends
MARK_STYLE = {"contraction start": ("0.35", "--"), "contraction end": ("0.35", ":")}


def unit(name: str) -> str:
    """Unit of a column (``"-"`` for dimensionless ones, ``"?"`` if it is not known)."""
    if name in QUANTITIES:
        return QUANTITIES[name][1]
    for prefix, u in _PREFIX_UNITS:
        if name.startswith(prefix) and name[len(prefix):] in ("x", "y", "z"):
            return u
    return "?"


def label(name: str) -> str:
    """Axis label of a column with its unit, e.g. ``depth h [m]``."""
    desc = QUANTITIES.get(name, (name, ""))[0]
    return f"{desc} [{unit(name)}]"


# kept for callers of the former table of labels
LABELS = {k: label(k) for k in QUANTITIES}


def contraction_marks(meta: Mapping[str, object], coord: str) -> list[tuple[float, str]]:
    """Positions of the contraction's start and end on the axis ``coord``, when known.

    ``x/L`` has them at 0 and 1 by definition; a dimensional stream coordinate takes them from
    the profile CSV's ``contraction_start`` / ``contraction_end`` metadata (cfddem.profiles
    writes them with ``--ref-origin``/``--ref-length``).
    """
    if coord == "x/L":
        return [(0.0, "contraction start"), (1.0, "contraction end")]
    if meta.get("stream_axis", coord) != coord:
        return []
    out = []
    for key, lab in (("contraction_start", "contraction start"),
                     ("contraction_end", "contraction end")):
        try:
            v = float(meta[key])  # type: ignore[arg-type]
        except (KeyError, TypeError, ValueError):
            continue
        if np.isfinite(v):
            out.append((v, lab))
    return out


def _marks(ax, marks: Sequence[tuple[float, str]], legend: bool) -> None:
    seen = set()
    for x, lab in marks:
        color, ls = MARK_STYLE.get(lab, ("0.35", "-."))
        ax.axvline(x, color=color, ls=ls, lw=1.0, gid=lab,
                   label=lab if legend and lab not in seen else None)
        seen.add(lab)


def _save(fig: Figure, path: str | Path, dpi: int) -> Path:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    return Path(path)


def axis_labels(fig: Figure) -> list[tuple[str, str]]:
    """``(xlabel, ylabel)`` of every panel; a panel sharing its x axis with a labelled one (the
    panels stacked above the bottom one) reports that label."""
    out = []
    for ax in fig.axes:
        xl = ax.get_xlabel() or next((a.get_xlabel() for a in ax.get_shared_x_axes()
                                      .get_siblings(ax) if a.get_xlabel()), "")
        out.append((xl, ax.get_ylabel()))
    return out


def profiles_figure(runs: Sequence[tuple[Mapping[str, np.ndarray], str]],
                    quantities: Sequence[str] = ("alpha", "depth", "u", "Fr"),
                    coord: str = "z", title: str = "",
                    marks: Sequence[tuple[float, str]] = ()) -> Figure:
    """One panel per quantity, one line per run (``runs = [(columns, label), ...]``), the
    contraction's start and end (``marks``: ``(position, label)``) as vertical lines."""
    quantities = [q for q in quantities if any(q in r for r, _ in runs)]
    fig = Figure(figsize=(6.4, 2.2 * len(quantities) + 0.6))
    axs = fig.subplots(len(quantities), 1, sharex=True, squeeze=False)
    for i, (ax, q) in enumerate(zip(axs[:, 0], quantities)):
        for k, (cols, lab) in enumerate(runs):
            if q in cols and coord in cols:
                ax.plot(cols[coord], cols[q], STYLES[k % len(STYLES)], color=f"C{k}", label=lab)
        if q.startswith("Fr"):
            ax.axhline(1.0, color="0.6", lw=0.8)
        _marks(ax, marks, legend=i == 0)
        ax.set_ylabel(label(q), fontsize=8)
        ax.grid(alpha=0.3)
    axs[0, 0].legend(fontsize=7)
    axs[-1, 0].set_xlabel(label(coord))
    if title:
        axs[0, 0].set_title(title, fontsize=9)
    fig.tight_layout()
    return fig


def plot_profiles(runs: Sequence[tuple[Mapping[str, np.ndarray], str]], path: str | Path,
                  quantities: Sequence[str] = ("alpha", "depth", "u", "Fr"),
                  coord: str = "z", title: str = "",
                  marks: Sequence[tuple[float, str]] = ()) -> Path:
    """:func:`profiles_figure` written to ``path`` (PNG)."""
    return _save(profiles_figure(runs, quantities, coord, title, marks), path, DPI)


def overlay_figure(x_run: np.ndarray, y_run: np.ndarray, refs: Sequence[dict], quantity: str,
                   coord: str, run_label: str = "run",
                   marks: Sequence[tuple[float, str]] = ()) -> Figure:
    """A run's profile with reference points (error bars where an uncertainty is given)."""
    fig = Figure(figsize=(6.0, 3.6))
    ax = fig.subplots()
    ax.plot(x_run, y_run, "-", color="k", label=run_label)
    for k, r in enumerate(refs):
        err = r.get("uncertainty")
        if err is not None and np.any(np.isfinite(err)):
            ax.errorbar(r["position"], r["value"], yerr=np.nan_to_num(err), fmt="o", ms=3,
                        color=f"C{k}", label=r["source"], capsize=2)
        else:
            # points only for a few numbers (a line would claim a profile between them)
            ax.plot(r["position"], r["value"], "o--" if len(r["position"]) > 2 else "o",
                    ms=3 if len(r["position"]) > 2 else 5, color=f"C{k}", label=r["source"])
    if quantity.startswith("Fr"):
        ax.axhline(1.0, color="0.6", lw=0.8)
    _marks(ax, marks, legend=True)
    ax.set_xlabel(label(coord))
    ax.set_ylabel(label(quantity))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def plot_overlay(x_run: np.ndarray, y_run: np.ndarray, refs: Sequence[dict], path: str | Path,
                 quantity: str, coord: str, run_label: str = "run",
                 marks: Sequence[tuple[float, str]] = ()) -> Path:
    """:func:`overlay_figure` written to ``path`` (PNG)."""
    return _save(overlay_figure(x_run, y_run, refs, quantity, coord, run_label, marks), path, DPI)


def series_figure(t: np.ndarray, series: Mapping[str, np.ndarray],
                  t_steady: float | None = None, window: tuple[float, float] | None = None,
                  labels: Mapping[str, str] | None = None) -> Figure:
    """Time series (count, fluxes) with the detected steady time and the averaging window;
    ``labels`` maps a series name to its axis label (with unit; default :func:`label`)."""
    fig = Figure(figsize=(6.4, 1.8 * len(series) + 0.6))
    axs = fig.subplots(len(series), 1, sharex=True, squeeze=False)
    for ax, (name, y) in zip(axs[:, 0], series.items()):
        ax.plot(t, y, "-", lw=1)
        ax.set_ylabel((labels or {}).get(name) or label(name), fontsize=7)
        if t_steady is not None:
            ax.axvline(t_steady, color="C3", ls="--", lw=1)
        if window is not None:
            ax.axvspan(*window, color="C2", alpha=0.15)
        ax.grid(alpha=0.3)
    axs[-1, 0].set_xlabel(label("t"))
    fig.tight_layout()
    return fig


def plot_series(t: np.ndarray, series: Mapping[str, np.ndarray], path: str | Path,
                t_steady: float | None = None, window: tuple[float, float] | None = None,
                labels: Mapping[str, str] | None = None) -> Path:
    """:func:`series_figure` written to ``path`` (PNG)."""
    return _save(series_figure(t, series, t_steady, window, labels), path, SERIES_DPI)


def runs_figure(profiles: Sequence[str | Path], labels: Sequence[str] | None = None,
                quantities: Sequence[str] = ("alpha", "depth", "u", "Fr"),
                coord: str | None = None, title: str = "") -> Figure:
    """The figure of the command: several profile CSVs, contraction marks from their metadata."""
    labels = list(labels) if labels else [Path(f).parent.name or Path(f).stem for f in profiles]
    runs, marks = [], []
    metas = []
    for f, lab in zip(profiles, labels):
        cols, meta = read_table(f)
        coord = coord or meta.get("stream_axis", "z")
        runs.append((cols, lab))
        metas.append(meta)
    for meta in metas:
        for m in contraction_marks(meta, coord):  # type: ignore[arg-type]
            if not any(abs(m[0] - x) < 1e-9 and m[1] == name for x, name in marks):
                marks.append(m)
    return profiles_figure(runs, quantities, coord, title, marks)  # type: ignore[arg-type]


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.plots", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("profiles", nargs="+", help="profile CSV files (from cfddem.profiles)")
    p.add_argument("--labels", nargs="*", help="one label per file (default: file names)")
    p.add_argument("--quantities", default="alpha,depth,u,Fr",
                   help="comma-separated columns to plot (default: %(default)s)")
    p.add_argument("--coord", default=None, help="x-axis column (default: the file's stream "
                   "coordinate)")
    p.add_argument("-o", "--output", default="profiles.png")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    if a.labels and len(a.labels) != len(a.profiles):
        p.error("give one label per profile file")
    fig = runs_figure(a.profiles, a.labels, a.quantities.split(","), a.coord, a.title)
    print(_save(fig, a.output, DPI))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
