"""The binning grid of eq. (3) and the chute-aligned axis convention.

Convention (the chute paper's Fig. 1/Table 1): coordinates are chute-aligned, i.e. the bed is
the plane ``depth = bed`` and gravity is tilted by the inclination angle phi in the
(stream, depth) plane. Default axes: ``width = x`` (0..13 cm), ``depth = y`` (normal to the bed),
``stream = z`` (flow direction). Any permutation can be given.

Cells are ``Delta x = Delta z = 2 d_p`` and ``Delta y = 1 mm`` by default (eq. 3), i.e. in
terms of the roles: width and stream spacing ``2 d_p``, depth spacing 1 mm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

AXES = "xyz"


@dataclass(frozen=True)
class Axes:
    """Which physical axis (0=x, 1=y, 2=z) plays which role."""

    stream: int = 2
    depth: int = 1
    width: int = 0

    def __post_init__(self) -> None:
        if sorted((self.stream, self.depth, self.width)) != [0, 1, 2]:
            raise ValueError(f"axes must be a permutation of x, y, z, got {self}")

    @classmethod
    def from_names(cls, stream: str = "z", depth: str = "y", width: str | None = None) -> Axes:
        s, d = AXES.index(stream), AXES.index(depth)
        w = AXES.index(width) if width else 3 - s - d
        return cls(s, d, w)

    def name(self, role: str) -> str:
        return AXES[getattr(self, role)]


@dataclass(frozen=True)
class Grid:
    """A regular grid of cells ``[lo + i*h, lo + (i+1)*h)`` per physical axis.

    Attributes:
        lo: lower corner, shape (3,).
        spacing: cell size per axis, shape (3,).
        shape: number of cells per axis.
    """

    lo: tuple[float, float, float]
    spacing: tuple[float, float, float]
    shape: tuple[int, int, int]

    @classmethod
    def from_bounds(cls, lo, hi, spacing) -> Grid:
        """Cover ``[lo, hi]`` with cells of the given spacing (the last cell may stick out)."""
        lo = np.asarray(lo, float)
        hi = np.asarray(hi, float)
        h = np.asarray(spacing, float)
        if np.any(h <= 0) or np.any(hi <= lo):
            raise ValueError(f"bad grid: lo={lo}, hi={hi}, spacing={h}")
        n = np.maximum(1, np.ceil((hi - lo) / h - 1e-9)).astype(int)
        return cls(tuple(lo), tuple(h), tuple(int(v) for v in n))

    @classmethod
    def paper(cls, lo, hi, dp: float, axes: Axes = Axes(), depth_spacing: float = 1e-3,
              factor: float = 2.0) -> Grid:
        """The eq. (3) grid: ``factor*dp`` along stream and width, ``depth_spacing`` across depth."""
        h = [factor * dp] * 3
        h[axes.depth] = depth_spacing
        return cls.from_bounds(lo, hi, h)

    @property
    def ncells(self) -> int:
        return int(np.prod(self.shape))

    @property
    def cell_volume(self) -> float:
        return float(np.prod(self.spacing))

    def centres(self, axis: int) -> np.ndarray:
        """Cell-centre coordinates along one physical axis."""
        return self.lo[axis] + (np.arange(self.shape[axis]) + 0.5) * self.spacing[axis]

    def edges(self, axis: int) -> np.ndarray:
        return self.lo[axis] + np.arange(self.shape[axis] + 1) * self.spacing[axis]

    def index(self, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Flat cell index of each point and a mask of points inside the grid.

        A particle belongs to the cell containing its centre (eq. 3). Returns ``(flat, inside)``
        where ``flat`` has the indices of the inside points only (C order over x, y, z).
        """
        ijk = np.floor((pos - np.asarray(self.lo)) / np.asarray(self.spacing)).astype(np.int64)
        inside = np.all((ijk >= 0) & (ijk < np.asarray(self.shape)), axis=1)
        ijk = ijk[inside]
        flat = np.ravel_multi_index((ijk[:, 0], ijk[:, 1], ijk[:, 2]), self.shape)
        return flat, inside
