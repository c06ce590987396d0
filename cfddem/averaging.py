"""Eq. (3) of the chute paper: time-averaged volume fraction and alpha-weighted averages.

For a cell of volume ``V_cell`` and frames ``k = 1..K`` sampled evenly over the window tau,

    <alpha phi> = 1/(K V_cell) sum_k sum_{i in cell} V_i phi_i          (eq. 3, discrete in time)
    <alpha>     = 1/(K V_cell) sum_k sum_{i in cell} V_i
    [phi]       = <alpha phi> / <alpha>

A particle belongs to the cell that contains its *centre* (all of its volume goes there, as in
the paper); ``V_i`` is the particle's own volume (``4/3 pi r_i^3`` from the radius column), which
reduces to the paper's ``pi d_p^3 / 6`` for a mono-disperse bed.

The *local depth* is taken from the highest particle of each (width, stream) column, per frame:
``h = max_i (y_i + r_i) - bed`` (top of the particle; ``depth_from="centre"`` drops ``r_i``),
then time averaged (0 for a frame in which the column is empty).

Cross-sectional averages over the flow width (see :func:`cross_section`):

* flow columns: those occupied in at least ``occupancy_min`` (default 50 %) of the frames;
* ``depth``: mean local depth over the flow columns;
* ``alpha``: particle volume per unit stream length divided by the flow area
  ``sum_x h(x) dx`` (the depth-averaged solid fraction);
* ``[phi]``: ``sum <alpha phi> / sum <alpha>`` over the cross-section (volume weighted, so the
  streamwise velocity times ``alpha * area`` is the volume flux);
* ``Fr = u / sqrt(g_eff h)``, with ``g_eff = g`` (column ``Fr``, the chute paper's definition,
  default so that its numbers 2.5 -> 0.96 are comparable) and ``g_eff = g cos(phi)`` (column
  ``Fr_gcos``, the normal gravity that sets the hydrostatic pressure in shallow granular flow
  theory, Vreman et al. 2007; use it with :mod:`cfddem.theory`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .closures import G
from .dump import Frame
from .grid import Axes, Grid


@dataclass
class BinFields:
    """Time-averaged binned fields (arrays in physical (x, y, z) cell order)."""

    grid: Grid
    axes: Axes
    nframes: int
    alpha: np.ndarray                       # <alpha>, shape grid.shape
    alpha_phi: dict[str, np.ndarray]        # <alpha phi>
    depth: np.ndarray                       # local depth, shape (n_width, n_stream)
    occupancy: np.ndarray                   # fraction of frames a column was occupied
    t_start: float | None = None
    t_end: float | None = None
    mean: dict[str, np.ndarray] = field(default_factory=dict)   # [phi]

    def __post_init__(self) -> None:
        with np.errstate(invalid="ignore", divide="ignore"):
            for k, v in self.alpha_phi.items():
                self.mean[k] = np.where(self.alpha > 0, v / self.alpha, np.nan)


class BinAverager:
    """Accumulates eq. (3) over frames; memory is a few arrays of the grid's size.

    Args:
        grid: the cells.
        axes: role of each physical axis.
        fields: particle columns phi to average (e.g. ``["vx", "vy", "vz"]``).
        bed: position of the bed along the depth axis (depth is measured from it).
        depth_from: ``"top"`` (centre + radius, default) or ``"centre"``.
        diameter: particle diameter when the dump has no radius column.
    """

    def __init__(self, grid: Grid, axes: Axes = Axes(), fields: list[str] | None = None,
                 bed: float = 0.0, depth_from: str = "top", diameter: float | None = None):
        if depth_from not in ("top", "centre"):
            raise ValueError("depth_from must be 'top' or 'centre'")
        self.grid, self.axes, self.bed = grid, axes, bed
        self.fields = list(fields) if fields is not None else ["vx", "vy", "vz"]
        self.depth_from, self.diameter = depth_from, diameter
        self.nframes = 0
        self.vol = np.zeros(grid.ncells)
        self.vol_phi = {f: np.zeros(grid.ncells) for f in self.fields}
        ncol = grid.shape[axes.width] * grid.shape[axes.stream]
        self.depth_sum = np.zeros(ncol)
        self.occupied = np.zeros(ncol)
        self.t_first: float | None = None
        self.t_last: float | None = None

    def add(self, frame: Frame) -> None:
        """Add one frame (weight 1: frames are assumed evenly spaced in time)."""
        self.nframes += 1
        if frame.time is not None:
            self.t_first = frame.time if self.t_first is None else self.t_first
            self.t_last = frame.time
        if len(frame) == 0:
            return
        pos = frame.positions()
        flat, inside = self.grid.index(pos)
        r = frame.radius(self.diameter)[inside]
        vol = (4.0 / 3.0) * np.pi * r ** 3
        n = self.grid.ncells
        self.vol += np.bincount(flat, weights=vol, minlength=n)
        for f in self.fields:
            self.vol_phi[f] += np.bincount(flat, weights=vol * frame[f][inside], minlength=n)
        # local depth from the highest particle of each (width, stream) column
        ijk = np.unravel_index(flat, self.grid.shape)
        col = ijk[self.axes.width] * self.grid.shape[self.axes.stream] + ijk[self.axes.stream]
        top = pos[inside, self.axes.depth] - self.bed + (r if self.depth_from == "top" else 0.0)
        colmax = np.full(self.depth_sum.size, -np.inf)
        np.maximum.at(colmax, col, top)
        occ = np.isfinite(colmax)
        self.depth_sum[occ] += colmax[occ]
        self.occupied += occ

    def result(self) -> BinFields:
        """The time averages so far (``<alpha>``, ``<alpha phi>``, ``[phi]``, depth)."""
        if self.nframes == 0:
            raise ValueError("no frames were averaged (is the averaging window empty?)")
        norm = 1.0 / (self.nframes * self.grid.cell_volume)
        shape2 = (self.grid.shape[self.axes.width], self.grid.shape[self.axes.stream])
        return BinFields(
            self.grid, self.axes, self.nframes,
            (self.vol * norm).reshape(self.grid.shape),
            {f: (v * norm).reshape(self.grid.shape) for f, v in self.vol_phi.items()},
            (self.depth_sum / self.nframes).reshape(shape2),
            (self.occupied / self.nframes).reshape(shape2),
            self.t_first, self.t_last)


def _to_roles(a: np.ndarray, axes: Axes) -> np.ndarray:
    """Transpose a cell array from (x, y, z) order to (width, depth, stream) order."""
    return np.transpose(a, (axes.width, axes.depth, axes.stream))


def local_depth_alpha(fields: BinFields, threshold: float = 0.05, bed: float = 0.0) -> np.ndarray:
    """Alternative local depth: top of the highest cell with ``<alpha> >= threshold``.

    Less sensitive to saltating particles than the highest-particle depth; shape
    ``(n_width, n_stream)``, 0 where no cell qualifies.
    """
    g, ax = fields.grid, fields.axes
    a = _to_roles(fields.alpha, ax)                       # (w, d, s)
    ok = a >= threshold
    any_ok = ok.any(axis=1)
    top_idx = a.shape[1] - np.argmax(ok[:, ::-1, :], axis=1)
    return np.where(any_ok, g.lo[ax.depth] + top_idx * g.spacing[ax.depth] - bed, 0.0)


def froude(u: np.ndarray, h: np.ndarray, g: float = G, angle_deg: float = 0.0,
           use_cos: bool = False) -> np.ndarray:
    """Local Froude number ``u / sqrt(g_eff h)``; ``g_eff = g cos(angle)`` if ``use_cos``."""
    geff = g * (np.cos(np.radians(angle_deg)) if use_cos else 1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(h > 0, np.asarray(u) / np.sqrt(geff * np.asarray(h)), np.nan)


def cross_section(fields: BinFields, g: float = G, angle_deg: float = 0.0,
                  occupancy_min: float = 0.5, depth_method: str = "max",
                  alpha_threshold: float = 0.05, bed: float = 0.0) -> dict[str, np.ndarray]:
    """Cross-sectional (width and depth) averages along the stream axis.

    Returns a dict of 1-D arrays over the stream cells: ``<stream axis name>`` (cell centres),
    ``alpha``, ``area`` (flow area, m^2), ``alpha_cells`` (mean ``<alpha>`` of the cells below the
    local depth in flow columns), ``depth``, ``width`` (flow width), ``u`` (streamwise ``[v]``), one entry per
    averaged field, ``q`` (volume flux, m^3/s), ``Fr`` (with g) and ``Fr_gcos`` (with g cos phi).
    Stream positions without flow columns get NaN.
    """
    gr, ax = fields.grid, fields.axes
    dw, dd = gr.spacing[ax.width], gr.spacing[ax.depth]
    if depth_method == "max":
        h_loc = fields.depth
    elif depth_method == "alpha":
        h_loc = local_depth_alpha(fields, alpha_threshold, bed)
    else:
        raise ValueError("depth_method must be 'max' or 'alpha'")
    flow = fields.occupancy >= occupancy_min                         # (w, s)
    nflow = flow.sum(axis=0)
    a = _to_roles(fields.alpha, ax)                                  # (w, d, s)
    vol_line = a.sum(axis=(0, 1)) * dw * dd                          # particle volume / length
    area = np.where(flow, h_loc, 0.0).sum(axis=0) * dw
    with np.errstate(invalid="ignore", divide="ignore"):
        depth = np.where(nflow > 0, np.where(flow, h_loc, 0).sum(axis=0) / nflow, np.nan)
        alpha = np.where(area > 0, vol_line / area, np.nan)
        dc = gr.centres(ax.depth)[None, :, None] - bed
        below = (dc < h_loc[:, None, :]) & flow[:, None, :]
        ncell = below.sum(axis=(0, 1))
        alpha_cells = np.where(ncell > 0, np.where(below, a, 0).sum(axis=(0, 1)) / ncell, np.nan)
        out: dict[str, np.ndarray] = {"xyz"[ax.stream]: gr.centres(ax.stream)}
        out.update(alpha=alpha, alpha_cells=alpha_cells, depth=depth,
                   width=nflow * dw, area=area)
        asum = a.sum(axis=(0, 1))
        for f, ap in fields.alpha_phi.items():
            out[f] = np.where(asum > 0, _to_roles(ap, ax).sum(axis=(0, 1)) / asum, np.nan)
    vs = "v" + "xyz"[ax.stream]
    if vs in out:
        out["u"] = out[vs]
        out["q"] = np.where(asum > 0, out["u"] * vol_line, 0.0)
        out["Fr"] = froude(out["u"], depth, g, angle_deg, use_cos=False)
        out["Fr_gcos"] = froude(out["u"], depth, g, angle_deg, use_cos=True)
        for k in ("alpha", "depth", "u", "Fr", "Fr_gcos", "q"):
            out[k] = np.where(nflow > 0, out[k], np.nan)
    return out
