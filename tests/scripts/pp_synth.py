"""Synthetic particle sets with known answers for the post-processing tests."""

from __future__ import annotations

import numpy as np

from scripts.dump import Frame

COLS = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "radius", "mass"]


def make_frame(pos: np.ndarray, vel: np.ndarray, radius: float | np.ndarray, timestep: int = 0,
               box=None, density: float = 2500.0, dt: float | None = None,
               ids: np.ndarray | None = None) -> Frame:
    """A Frame with the usual LIGGGHTS columns."""
    n = len(pos)
    r = np.broadcast_to(np.asarray(radius, float), (n,))
    ids = np.arange(1, n + 1) if ids is None else ids
    m = density * 4.0 / 3.0 * np.pi * r ** 3
    data = np.column_stack([ids, np.ones(n), pos, vel, r, m]) if n else np.empty((0, 10))
    box = np.array(box if box is not None else [[0, 1], [0, 1], [0, 1]], float)
    return Frame(timestep, list(COLS), data, box, None if dt is None else timestep * dt, "synthetic")


def uniform_box(rng: np.random.Generator, n: int, lo, hi) -> np.ndarray:
    """``n`` centres uniformly in the box ``[lo, hi]`` (overlaps allowed: only centres matter)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    return lo + rng.random((n, 3)) * (hi - lo)


def lattice(lo, hi, spacing) -> np.ndarray:
    """Simple cubic lattice of points ``lo + (i + 1/2) * spacing`` inside ``[lo, hi]``."""
    axes = [np.arange(a + s / 2, b, s) for a, b, s in zip(lo, hi, spacing)]
    g = np.meshgrid(*axes, indexing="ij")
    return np.column_stack([a.ravel() for a in g])
