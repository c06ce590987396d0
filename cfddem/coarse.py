"""Gaussian coarse graining (MercuryDPM style), the smooth alternative to eq. (3)'s binning.

A particle of volume ``V_i`` at ``r_i`` contributes ``V_i W(r - r_i)`` to the solid fraction,
with the Gaussian ``W(r) = (2 pi w^2)^(-d/2) exp(-|r|^2 / (2 w^2))`` cut off at the radius
``cutoff * w`` (default 3 w) and renormalised so that the truncated kernel integrates to one.
Fields are evaluated at *points* (the bin centres, so the two methods can be compared cell by
cell); they do not depend on where bin edges are placed and, time averaged, converge to the
continuum field as ``w -> 0`` (given enough samples). Use ``w >= Delta/2`` when the evaluation
grid has spacing ``Delta`` so that integrals over the grid conserve the particle volume.

``[phi]_cg = sum V_i phi_i W / sum V_i W`` (the same weighting as eq. 3).

Two accumulators:

* :class:`CGProfile` smooths along the stream axis only, integrating over width and depth
  exactly; this is the coarse-grained counterpart of the cross-sectional profiles.
* :class:`CGField` smooths in 3-D on the grid's cell centres.
"""

from __future__ import annotations

from math import erf, exp, pi, sqrt

import numpy as np

from .dump import Frame
from .grid import Axes, Grid


def truncated_mass(cutoff: float, dim: int) -> float:
    """Fraction of a d-dimensional unit Gaussian inside the radius ``cutoff`` (d = 1 or 3)."""
    c = float(cutoff)
    if dim == 1:
        return erf(c / sqrt(2.0))
    if dim == 3:
        return erf(c / sqrt(2.0)) - sqrt(2.0 / pi) * c * exp(-0.5 * c * c)
    raise ValueError("dim must be 1 or 3")


def gaussian_stencil(x: np.ndarray, lo: float, h: float, n: int, w: float,
                     cutoff: float = 3.0, radial: bool = False
                     ) -> tuple[np.ndarray, np.ndarray] | tuple[np.ndarray, np.ndarray, np.ndarray]:
    """1-D Gaussian weights of points ``x`` at nodes ``lo + (j + 1/2) h``, ``j = 0..n-1``.

    Returns ``(idx, wt)`` of shape ``(len(x), K)``; nodes outside the range get weight 0 (index
    clipped). ``wt`` is the 1-D Gaussian density (units 1/length) cut at ``cutoff * w`` and
    renormalised so that the truncated kernel integrates to one (as MercuryDPM does). With
    ``radial=True`` no cut or renormalisation is applied and the squared distances are returned
    as a third array (the caller cuts in 3-D).

    Sampling the kernel on nodes of spacing ``h`` integrates to one within about
    ``2 exp(-2 pi^2 w^2 / h^2)`` (1.4 % at ``w = h/2``, 3e-5 at ``w = 0.75 h``).
    """
    half = int(np.floor(cutoff * w / h))          # nodes within cutoff*w on either side
    j0 = np.floor((x - lo) / h - 0.5).astype(np.int64)
    off = np.arange(-half, half + 2)
    idx = j0[:, None] + off[None, :]
    xn = lo + (idx + 0.5) * h
    d2 = (xn - x[:, None]) ** 2
    wt = np.exp(-0.5 * d2 / w ** 2) / (np.sqrt(2.0 * np.pi) * w)
    if radial:
        wt[(idx < 0) | (idx >= n)] = 0.0
        return np.clip(idx, 0, n - 1), wt, d2
    wt[(idx < 0) | (idx >= n) | (d2 > (cutoff * w) ** 2)] = 0.0
    return np.clip(idx, 0, n - 1), wt / truncated_mass(cutoff, 1)


class CGProfile:
    """Coarse-grained line densities along the stream axis (time averaged over frames).

    ``line_volume(s) = <sum_i V_i G_w(s - s_i)>_t`` (particle volume per unit length, m^2) and
    ``line_volume_phi`` likewise, at the stream cell centres of ``grid``. Particles count if their
    centres lie inside the grid's width and depth range.
    """

    def __init__(self, grid: Grid, w: float, axes: Axes = Axes(), fields: list[str] | None = None,
                 diameter: float | None = None, cutoff: float = 3.0):
        self.grid, self.w, self.axes, self.cutoff = grid, w, axes, cutoff
        self.fields = list(fields) if fields is not None else ["vx", "vy", "vz"]
        self.diameter = diameter
        n = grid.shape[axes.stream]
        self.vol = np.zeros(n)
        self.vol_phi = {f: np.zeros(n) for f in self.fields}
        self.nframes = 0

    def add(self, frame: Frame) -> None:
        self.nframes += 1
        if len(frame) == 0:
            return
        g, ax = self.grid, self.axes
        pos = frame.positions()
        keep = np.ones(len(frame), bool)
        for a in (ax.width, ax.depth):
            hi = g.lo[a] + g.shape[a] * g.spacing[a]
            keep &= (pos[:, a] >= g.lo[a]) & (pos[:, a] < hi)
        s = ax.stream
        idx, wt = gaussian_stencil(pos[keep, s], g.lo[s], g.spacing[s], g.shape[s], self.w,
                                   self.cutoff)
        vol = frame.volume(self.diameter)[keep]
        n = g.shape[s]
        self.vol += np.bincount(idx.ravel(), (wt * vol[:, None]).ravel(), n)
        for f in self.fields:
            v = vol * frame[f][keep]
            self.vol_phi[f] += np.bincount(idx.ravel(), (wt * v[:, None]).ravel(), n)

    def result(self) -> dict[str, np.ndarray]:
        """``{"line_volume": ..., "<field>": [phi]_cg, ...}`` over the stream cell centres."""
        if self.nframes == 0:
            raise ValueError("no frames were coarse grained")
        lv = self.vol / self.nframes
        out = {"line_volume": lv}
        with np.errstate(invalid="ignore", divide="ignore"):
            for f, v in self.vol_phi.items():
                out[f] = np.where(self.vol > 0, v / self.vol, np.nan)
        return out


class CGField:
    """3-D coarse-grained ``alpha`` and ``alpha phi`` at the cell centres of ``grid``."""

    def __init__(self, grid: Grid, w: float, fields: list[str] | None = None,
                 diameter: float | None = None, cutoff: float = 3.0, chunk: int = 20000):
        self.grid, self.w, self.cutoff, self.chunk = grid, w, cutoff, chunk
        self.fields = list(fields) if fields is not None else []
        self.diameter = diameter
        self.norm = truncated_mass(cutoff, 3)
        self.vol = np.zeros(grid.ncells)
        self.vol_phi = {f: np.zeros(grid.ncells) for f in self.fields}
        self.nframes = 0

    def add(self, frame: Frame) -> None:
        self.nframes += 1
        g = self.grid
        pos = frame.positions()
        vol = frame.volume(self.diameter)
        phis = [frame[f] for f in self.fields]
        for a in range(0, len(frame), self.chunk):
            sl = slice(a, a + self.chunk)
            st = [gaussian_stencil(pos[sl, k], g.lo[k], g.spacing[k], g.shape[k], self.w,
                                   self.cutoff, radial=True) for k in range(3)]
            (ix, wx, dx), (iy, wy, dy), (iz, wz, dz) = st
            flat = ((ix[:, :, None, None] * g.shape[1] + iy[:, None, :, None]) * g.shape[2]
                    + iz[:, None, None, :]).reshape(len(ix), -1)
            r2 = dx[:, :, None, None] + dy[:, None, :, None] + dz[:, None, None, :]
            wt = wx[:, :, None, None] * wy[:, None, :, None] * wz[:, None, None, :]
            wt = np.where(r2 <= (self.cutoff * self.w) ** 2, wt, 0.0).reshape(len(ix), -1)
            wt /= self.norm
            self.vol += np.bincount(flat.ravel(), (wt * vol[sl, None]).ravel(), g.ncells)
            for f, p in zip(self.fields, phis):
                self.vol_phi[f] += np.bincount(flat.ravel(),
                                               (wt * (vol[sl] * p[sl])[:, None]).ravel(), g.ncells)

    def result(self) -> dict[str, np.ndarray]:
        """``{"alpha": <alpha>_cg, "<field>": [phi]_cg}`` in grid shape."""
        if self.nframes == 0:
            raise ValueError("no frames were coarse grained")
        alpha = (self.vol / self.nframes).reshape(self.grid.shape)
        out = {"alpha": alpha}
        with np.errstate(invalid="ignore", divide="ignore"):
            for f, v in self.vol_phi.items():
                out[f] = np.where(self.vol > 0, v / self.vol, np.nan).reshape(self.grid.shape)
        return out
