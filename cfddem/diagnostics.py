"""libcoupling's diagnostics of a vansDemFoam run: the table of its coupling steps and its timing.

The solver writes them under ``postProcessing/coupling/<startTime>/`` of the case, a folder per
start time as OpenFOAM's function objects do, so that a restarted run starts a new folder:

- ``coupling.dat``: one row per coupling step, whitespace-separated, the columns named in the
  last ``#`` line: ``time demAtoms particles misfits reused Fx Fy Fz epsMin epsMax volumeError
  momentumError flooredCells clippedFraction`` and the wall seconds of each stage (``DEM locate
  exchange voidFraction forces pairs checks fluid``, the slowest rank's). Counts and forces are
  global (summed over the ranks); ``F`` is the force of the fluid on the particles [N].
- ``timing.json``: where the time went, written at the end of the run (and at a clean stop).

:func:`table` joins the folders in time order: a restart redoes the steps after its start time,
so each folder's rows end at the next folder's start time.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

#: the columns every table starts with (the stage times follow)
STEP_COLUMNS = ("time", "demAtoms", "particles", "misfits", "reused", "Fx", "Fy", "Fz",
                "epsMin", "epsMax", "volumeError", "momentumError", "flooredCells",
                "clippedFraction")
#: the stage-time columns, in the solver's order
STAGE_COLUMNS = ("DEM", "locate", "exchange", "voidFraction", "forces", "pairs", "checks",
                 "fluid")

TABLE = "coupling.dat"
TIMING = "timing.json"


def root(case: Path) -> Path:
    return Path(case) / "postProcessing" / "coupling"


def folders(case: Path) -> list[Path]:
    """The start-time folders of a case, earliest first."""
    base = root(case)
    if not base.is_dir():
        raise FileNotFoundError(f"{base}: no coupling diagnostics (has vansDemFoam run here?)")
    out = []
    for d in base.iterdir():
        try:
            out.append((float(d.name), d))
        except ValueError:
            continue
    if not out:
        raise FileNotFoundError(f"{base}: no start-time folder")
    return [d for _, d in sorted(out)]


def read_table(path: Path) -> dict[str, np.ndarray]:
    """One coupling.dat: column name -> values (an empty table gives empty columns)."""
    path = Path(path)
    names: list[str] | None = None
    rows = []
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            names = line[1:].split()
        elif line.strip():
            rows.append([float(x) for x in line.split()])
    if names is None or names[:len(STEP_COLUMNS)] != list(STEP_COLUMNS):
        raise ValueError(f"{path}: no header line naming the columns {' '.join(STEP_COLUMNS)}")
    data = np.asarray(rows, float).reshape(-1, len(names))
    return {n: data[:, i] for i, n in enumerate(names)}


def table(case: Path) -> dict[str, np.ndarray]:
    """Every coupling step of the case's runs, in time order: the rows of each start-time
    folder up to the next folder's start time (a restart redoes the steps after it)."""
    dirs = folders(case)
    parts = []
    for i, d in enumerate(dirs):
        f = d / TABLE
        if not f.is_file():
            continue
        t = read_table(f)
        if i + 1 < len(dirs):
            nxt = float(dirs[i + 1].name)
            keep = t["time"] <= nxt + 1e-9 * max(abs(nxt), 1e-300)
            t = {k: v[keep] for k, v in t.items()}
        parts.append(t)
    if not parts:
        raise FileNotFoundError(f"{root(case)}: no {TABLE}")
    names = list(parts[-1])
    return {n: np.concatenate([p[n] for p in parts if n in p]) for n in names}


def timing(case: Path) -> dict:
    """The timing summary of the case's latest run (its start-time folder's timing.json)."""
    f = folders(case)[-1] / TIMING
    if not f.is_file():
        raise FileNotFoundError(f"{f}: no timing summary (the run did not end cleanly?)")
    return json.loads(f.read_text())


def stage_shares(case: Path) -> dict[str, float]:
    """Stage -> seconds of the latest run as bench reads them: each stage, 'coupling' and
    'wall' (rank 0's times, as the log's Timing summary)."""
    t = timing(case)
    out = {name: s["seconds"] for name, s in t["stages"].items()}
    out["coupling"] = t["coupling"]["seconds"]
    out["wall"] = t["wallTime"]
    return out
