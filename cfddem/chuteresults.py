"""Results a reader can open, for finished chute runs: beside the paper's numbers.

``python -m cfddem.chuteresults --run dry=CASE_DIR --run wet=CASE_DIR --out DIR
[--note TEXT] [--wall-time LABEL=SECONDS ...]``

For every ``--run LABEL=CASE`` (a chute case after its Allrun: ``post/profiles.csv``,
``post/summary.json``, ``dem/inflow.json``, ``dem/mesh/geometry.json``, ``reference/paper.csv``
and ``provenance.txt`` when present) it writes to ``DIR``:

* ``<label>-profiles.csv`` and ``<label>-summary.json`` (the run's summary plus its provenance:
  commit, preset, ranks, beads at the end of the averaging window, the window, wall time);
* ``froude.csv``: Fr at the contraction's entrance and end for each run, next to the paper's
  value from the case's ``reference/paper.csv`` (``--reference LABEL=CSV``, or ``none`` where
  the paper states no value for that run) and the difference. Entrance: the mean over
  x/L in [-0.05, 0.05]; end: the mean over x/L in [0.90, 0.98] (the beads are removed 2 d_p
  before the outlet, where the contraction ends in these presets);
* ``fig3.png`` (cross-sectional alpha and depth along z), ``fig5.png`` (the runs overlaid:
  alpha, depth, u), ``froude.png`` (Fr(z) of each run with the paper's two values per run),
  each with the contraction's start and end marked and units on every axis.
"""
from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .caselayer import read
from .compare import read_reference
from .tables import read_table

ENTRANCE = (-0.05, 0.05)
END = (0.90, 0.98)


def window_mean(xl: np.ndarray, y: np.ndarray, lo: float, hi: float) -> float:
    m = (xl >= lo) & (xl <= hi) & np.isfinite(y)
    return float(np.mean(y[m])) if m.any() else float("nan")


PROJECT = Path(__file__).resolve().parents[1]
DPI = 120            # the results folder's PNGs (several panels each: kept smaller than plots.DPI)


def paper_froude(case: Path, reference: str | None = None) -> dict[float, float]:
    """x/L -> Fr of ``reference`` (a CSV in the scripts.compare schema; ``none``: no paper
    value applies) or else of the case's reference/paper.csv (a run folder without one: the
    project's scene of the same mode, chuteDry or chuteSlurry; empty when absent)."""
    if reference == "none":
        return {}
    f = Path(reference) if reference is not None else case / "reference/paper.csv"
    if reference is None and not f.is_file() and (case / "constant/couplingProperties").is_file():
        dry = str(read(case / "constant/couplingProperties").get("mode")) == "dry"
        f = PROJECT / "cases" / ("chuteDry" if dry else "chuteSlurry") / "reference/paper.csv"
    if not f.is_file():
        if reference is not None:
            raise FileNotFoundError(f"--reference {reference}: no such file")
        return {}
    out: dict[float, float] = {}
    for series in read_reference(f):
        if series.quantity == "Fr" and series.coordinate == "x/L":
            out.update(zip(series.position.tolist(), series.value.tolist()))
    return out


def provenance(case: Path, wall_time: float | None) -> dict:
    out: dict = {}
    pt = case / "provenance.txt"
    if pt.is_file():
        # free text written by whoever launched the run: kept line by line, with the commit
        # picked out where a line names one
        text = pt.read_text()
        out["notes"] = [ln.strip() for ln in text.splitlines() if ln.strip()]
        m = re.search(r"\bcommit\s+([0-9a-f]{4,40})\b", text)
        if m:
            out["commit"] = m.group(1)
        m = re.search(r"\bdirty\s+(\d+)\b", text)
        if m:
            out["dirty"] = int(m.group(1))
    inflow = case / "dem/inflow.json"
    if inflow.is_file():
        out["preset"] = json.loads(inflow.read_text()).get("preset")
        out["inflow"] = json.loads(inflow.read_text())
    dec = case / "system/decomposeParDict"
    log = case / "log.vansDemFoam"
    nprocs = re.search(r"^nProcs\s*:\s*(\d+)", log.read_text(errors="replace")[:20000],
                       re.M) if log.is_file() else None
    if nprocs:                       # what the solver ran on (its log's header)
        out["ranks"] = int(nprocs.group(1))
    elif (case / "processor0").is_dir() and dec.is_file():
        for line in dec.read_text().splitlines():
            if line.strip().startswith("numberOfSubdomains"):
                out["ranks"] = int(line.split()[1].rstrip(";"))
    else:
        out.setdefault("ranks", 1)
    geo = case / "dem/mesh/geometry.json"
    if geo.is_file():
        out["geometry"] = json.loads(geo.read_text())["parameters"]
    steady = case / "dem/steady.json"
    if steady.is_file():
        out["stopped_at_steady_state"] = json.loads(steady.read_text())
    if wall_time is not None:
        out["wall_time_s"] = wall_time
    elif (case / "start.txt").is_file() and (case / "end.txt").is_file():
        out["wall_time_s"] = float((case / "end.txt").read_text()) - \
            float((case / "start.txt").read_text())
    return out


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cfddem.chuteresults", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run", action="append", required=True, metavar="LABEL=CASE")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--wall-time", action="append", default=[], metavar="LABEL=SECONDS")
    p.add_argument("--note", action="append", default=[], metavar="LABEL=TEXT",
                   help="a line recorded in the run's summary (what was special about it)")
    p.add_argument("--reference", action="append", default=[], metavar="LABEL=CSV|none",
                   help="the paper's Fr for that run from this CSV, or none where the paper "
                   "states none (default: the case's reference/paper.csv)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    runs = []
    walls = dict(w.split("=", 1) for w in a.wall_time)
    notes = dict(n.split("=", 1) for n in a.note)
    refs: dict[str, dict[float, float]] = {}
    references = dict(r.split("=", 1) for r in a.reference)
    try:
        for spec in a.run:
            label, case = spec.split("=", 1)
            case_p = Path(case)
            prof, meta = read_table(case_p / "post/profiles.csv")
            summary = json.loads((case_p / "post/summary.json").read_text())
            runs.append((label, case_p, prof, meta, summary))
            refs[label] = paper_froude(case_p, references.get(label))
    except (ValueError, OSError) as e:
        print(f"chuteresults: {e}", file=sys.stderr)
        return 1
    a.out.mkdir(parents=True, exist_ok=True)
    rows = []
    for label, case, prof, _meta, summary in runs:
        shutil.copyfile(case / "post/profiles.csv", a.out / f"{label}-profiles.csv")
        wt = float(walls[label]) if label in walls else None
        summary["provenance"] = provenance(case, wt)
        if label in notes:
            summary["note"] = notes[label]
        (a.out / f"{label}-summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        ref = refs[label]
        xl = prof["x/L"]
        for where, (lo, hi), pos in (("entrance", ENTRANCE, 0.0), ("end", END, 1.0)):
            fr = window_mean(xl, prof["Fr"], lo, hi)
            paper = ref.get(pos, float("nan"))
            rows.append((label, where, lo, hi, fr, paper, fr - paper))
    with open(a.out / "froude.csv", "w") as f:
        f.write("# Fr = u/sqrt(g h) (the paper's definition), mean over the x/L window; paper: "
                "the chute paper, section 3.2\n")
        f.write("run,where,x/L_lo,x/L_hi,Fr,Fr_paper,difference\n")
        for r in rows:
            f.write(f"{r[0]},{r[1]},{r[2]:g},{r[3]:g},{r[4]:.4g},{r[5]:.4g},{r[6]:+.4g}\n")
    plots(runs, refs, a.out)
    for r in rows:
        print(f"{r[0]:>12s} {r[1]:>8s}: Fr {r[4]:.3g}  (paper {r[5]:.3g}, {r[6]:+.3g})")
    print(f"wrote {a.out}")
    return 0


def plots(runs, refs: dict[str, dict[float, float]], out: Path) -> None:
    from matplotlib.figure import Figure

    from .plots import _marks, _save, contraction_marks, label

    def panel_figure(quantities, name, title):
        fig = Figure(figsize=(6.5, 2.4 * len(quantities)))
        axes = [fig.add_subplot(len(quantities), 1, i + 1) for i in range(len(quantities))]
        for ax, q in zip(axes, quantities):
            for lab, _case, prof, _meta, _summary in runs:
                scale = 1e3 if q == "depth" else 1.0
                ax.plot(prof["z"], prof[q] * scale, label=lab)
            ylab = label(q).replace("[m]", "[mm]") if q == "depth" else label(q)
            ax.set_ylabel(ylab)
            _marks(ax, contraction_marks(runs[0][3], "z"), legend=(q == quantities[0]))
            if q == "Fr":
                for k, (lab, _case, _prof, meta, _summary) in enumerate(runs):
                    ref = refs[lab]
                    z0 = float(meta["contraction_start"])
                    z1 = float(meta["contraction_end"])
                    if ref:
                        ax.plot([z0 + p * (z1 - z0) for p in ref], list(ref.values()), "o",
                                color=f"C{k}", label=f"{lab}: paper")
                ax.axhline(1.0, color="0.6", lw=0.8)
            ax.legend(fontsize=7)
        axes[-1].set_xlabel(label("z"))
        axes[0].set_title(title)
        fig.tight_layout()
        _save(fig, out / name, DPI)

    panel_figure(["alpha", "depth"], "fig3.png",
                 "cross-sectional solid fraction and depth (Fig. 3 style)")
    panel_figure(["alpha", "depth", "u"], "fig5.png", "runs overlaid (Fig. 5 style)")
    panel_figure(["Fr"], "froude.png", "local Froude number, with the paper's values")


if __name__ == "__main__":
    sys.exit(main())
