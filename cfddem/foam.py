"""OpenFOAM fields through foamlib (no hand-written OpenFOAM parser).

Cell centres come from the ``C`` field (written by ``postProcess -func writeCellCentres``; if it
is missing, foamlib runs that utility, which needs the OpenFOAM environment) and cell volumes
from ``V`` (``writeCellVolumes``) when present. :func:`bin_field` averages a fluid field on the
same eq. (3) grid as the particles (volume weighted when ``V`` exists), and
:func:`time_average` does so over a list of times, so fluid profiles (e.g. the voidfraction or
the fluid velocity of the slurry chute) can be put next to the particle profiles.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .grid import Grid


def _case(case: str | Path):
    from foamlib import FoamCase
    return FoamCase(case)


def times(case: str | Path, t_min: float | None = None, t_max: float | None = None) -> list[float]:
    """The case's time directories (reconstructed) within ``[t_min, t_max]``."""
    out = []
    for td in _case(case):
        t = float(td.time)
        if (t_min is None or t >= t_min) and (t_max is None or t <= t_max):
            out.append(t)
    return out


def _time_dir(case: str | Path, time: float | str | None):
    c = _case(case)
    if time is None:
        return c[-1]
    return c[time]


def read_field(case: str | Path, name: str, time: float | str | None = None) -> np.ndarray:
    """Internal field ``name`` at ``time`` (default: latest) as an array (n,) or (n, 3).

    A uniform field is broadcast to the number of cells (taken from ``C`` if needed).
    """
    td = _time_dir(case, time)
    if name not in td:
        raise FileNotFoundError(f"{Path(case) / td.name / name}: no such field")
    f = td[name]
    arr = np.asarray(f.internal_field, float)
    try:
        cls = str(f.class_)
    except Exception:  # noqa: BLE001 - a header without class: judge by shape only
        cls = ""
    vector_like = any(k in cls for k in ("Vector", "Tensor"))
    if arr.ndim == 0 or (vector_like and arr.ndim == 1):
        n = len(cell_centres(case, time))
        arr = np.broadcast_to(arr, (n,) + arr.shape).copy()
    return arr


def cell_centres(case: str | Path, time: float | str | None = None) -> np.ndarray:
    """Cell centres ``(n, 3)``: the ``C`` field of that time (or of ``0``/``constant``)."""
    td = _time_dir(case, time)
    if "C" in td:
        return np.asarray(td["C"].internal_field, float)
    for other in ("0", "constant"):
        p = Path(case) / other / "C"
        if p.exists():
            from foamlib import FoamFieldFile
            return np.asarray(FoamFieldFile(p).internal_field, float)
    return np.asarray(td.cell_centers().internal_field, float)


def cell_volumes(case: str | Path, time: float | str | None = None) -> np.ndarray | None:
    """Cell volumes from a ``V`` field if one was written, else None."""
    td = _time_dir(case, time)
    if "V" in td:
        return np.asarray(td["V"].internal_field, float)
    return None


def bin_field(grid: Grid, centres: np.ndarray, values: np.ndarray,
              volumes: np.ndarray | None = None) -> np.ndarray:
    """Average cell values on the grid (by cell centre; weights: volumes or 1).

    Returns an array of shape ``grid.shape`` (or ``grid.shape + (k,)`` for vectors); NaN in
    grid cells that contain no fluid cell centre.
    """
    flat, inside = grid.index(centres)
    w = np.ones(int(inside.sum())) if volumes is None else volumes[inside]
    den = np.bincount(flat, w, grid.ncells)
    vals = values[inside]
    vals2 = vals.reshape(len(vals), -1)
    num = np.stack([np.bincount(flat, w * vals2[:, k], grid.ncells)
                    for k in range(vals2.shape[1])], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.where(den[:, None] > 0, num / den[:, None], np.nan)
    shape = grid.shape + (() if values.ndim == 1 else (values.shape[1],))
    return out.reshape(shape)


def time_average(case: str | Path, name: str, grid: Grid, times_: Sequence[float]) -> np.ndarray:
    """Time average of a binned fluid field over the given times (cell centres from the first)."""
    if not times_:
        raise ValueError(f"{case}: no times to average {name} over")
    c = cell_centres(case, times_[0])
    v = cell_volumes(case, times_[0])
    acc = None
    for t in times_:
        b = bin_field(grid, c, read_field(case, name, t), v)
        acc = b if acc is None else acc + b
    return acc / len(times_)  # type: ignore[operator]
