"""Walls built of fixed particles (the chute paper's contraction walls, diameter d_w), written as
a LIGGGHTS data file for ``read_data`` with ``atom_style granular``.

Particles are placed on a square grid of pitch d_w on each selected wall face, their centres
``layers`` deep behind the wall at (k + 1/2) d_w, so the innermost layer is tangent to the wall
plane of the fluid mesh and the STL: the flow sees the same wall position either way.
"""
from __future__ import annotations

import math
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from .prism import Face


def place(faces: Iterable[Face], d_w: float, layers: int = 1) -> np.ndarray:
    """(n, 3) centres of wall particles behind ``faces`` (outward normals)."""
    if not d_w > 0.0:
        raise ValueError(f"d_w: must be > 0, got {d_w!r}")
    if layers < 1:
        raise ValueError(f"wall_layers: must be >= 1, got {layers!r}")
    out = []
    for f in faces:
        q = f.corners
        e1, e2 = q[1] - q[0], q[3] - q[0]
        n = np.cross(q[1] - q[0], q[2] - q[0])
        n /= np.linalg.norm(n)
        nu = max(1, math.floor(np.linalg.norm(e1) / d_w))
        nv = max(1, math.floor(np.linalg.norm(e2) / d_w))
        s = (np.arange(nu) + 0.5)[:, None] / nu
        t = (np.arange(nv) + 0.5)[None, :] / nv
        # bilinear position on the (planar) face, then pushed behind it along the normal
        on = ((1 - s) * (1 - t))[..., None] * q[0] + (s * (1 - t))[..., None] * q[1] \
            + (s * t)[..., None] * q[2] + ((1 - s) * t)[..., None] * q[3]
        for k in range(layers):
            out.append((on + (k + 0.5) * d_w * n).reshape(-1, 3))
    return np.concatenate(out) if out else np.zeros((0, 3))


def write_data(path: Path, centres: np.ndarray, d_w: float, density: float,
               atom_type: int = 1, n_types: int = 1, margin: float | None = None,
               box: np.ndarray | None = None) -> Path:
    """LIGGGHTS data file (atom_style granular: id type diameter density x y z).

    ``box`` ((2, 3) lo/hi): the simulation box the file defines, for an input that starts from
    ``read_data`` (the flowing particles then join the wall's box), grown where needed to hold
    every wall particle (those behind a wall's end reach past the domain); default: the
    centres' bounding box. Either is grown by ``margin`` (default d_w) around the centres."""
    margin = d_w if margin is None else margin
    lo, hi = centres.min(axis=0) - margin, centres.max(axis=0) + margin
    if box is not None:
        lo, hi = np.minimum(lo, box[0]), np.maximum(hi, box[1])
    head = [
        "LIGGGHTS data file: fixed wall particles (cfddem/meshes/wallparticles.py)", "",
        f"{len(centres)} atoms", f"{n_types} atom types", "",
        *(f"{lo[i]:.17g} {hi[i]:.17g} {a}lo {a}hi" for i, a in enumerate("xyz")), "",
        "Atoms", "",
    ]
    rows = [f"{i + 1} {atom_type} {d_w:.17g} {density:.17g} {c[0]:.17g} {c[1]:.17g} {c[2]:.17g}"
            for i, c in enumerate(centres)]
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text("\n".join(head + rows) + "\n")
    return Path(path)
