"""Synthetic particle sets with known answers for the post-processing tests."""

from __future__ import annotations

import numpy as np

from cfddem.dump import Frame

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


def steady_stream(nframes: int, n: int, u: float, box_lo, box_hi, dp: float = 1e-3,
                  every: int = 100, mass: float | None = None, density: float = 2500.0,
                  walls: np.ndarray | None = None, seed: int = 0, box=None):
    """A steady stream along z: ``n`` beads of diameter ``dp`` at velocity ``u``, evenly spaced
    in z (the pattern moves with the beads, periodic over the z range), random in x and y.

    ``mass``: the value of the dump's mass column (e.g. an apparent mass; default the solid
    mass); ``walls``: centres of fixed type-2 particles of diameter ``dp/2`` added to every
    frame; ``box``: the dump box (default the bead range). Yields Frames (timestep k*every).
    """
    rng = np.random.default_rng(seed)
    lo, hi = np.asarray(box_lo, float), np.asarray(box_hi, float)
    r = dp / 2
    vp = np.pi * dp ** 3 / 6
    m = density * vp if mass is None else mass
    nw = 0 if walls is None else len(walls)
    dt = 1e-4
    for k in range(nframes):
        t = k * every * dt
        z = lo[2] + ((np.arange(n) + 0.5) * (hi[2] - lo[2]) / n + u * t) % (hi[2] - lo[2])
        x = lo[0] + r + rng.random(n) * (hi[0] - lo[0] - dp)
        y = lo[1] + r + rng.random(n) * (hi[1] - lo[1] - dp)
        beads = np.column_stack([np.arange(1, n + 1), np.ones(n), x, y, z, np.zeros(n),
                                 np.zeros(n), np.full(n, u), np.full(n, r), np.full(n, m)])
        rows = [beads]
        if nw:
            rows.append(np.column_stack([n + 1 + np.arange(nw), np.full(nw, 2), walls,
                                         np.zeros((nw, 3)), np.full(nw, r / 2),
                                         np.full(nw, density * vp / 8)]))
        data = np.vstack(rows)
        bx = np.array(box if box is not None else np.column_stack([lo, hi]), float)
        yield Frame(k * every, list(COLS), data, bx, t, "synthetic")
