"""ASCII STL of the boundary patches, for LIGGGHTS ``fix mesh/surface``.

The triangles come from the same :class:`~cfddem.meshes.prism.Prism` faces as the fluid mesh, so the
STL walls lie exactly on the mesh boundary. Each planar quadrilateral is split into a grid of
sub-quadrilaterals with edges no longer than ``max_edge`` (LIGGGHTS bins triangles by their size;
very long triangles make its neighbour lists slow), each cut into two triangles with outward
normals.
"""
from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from .prism import Face


def triangulate(faces: Iterable[Face], max_edge: float | None = None) -> np.ndarray:
    """(n, 3, 3) outward-oriented triangles covering ``faces``."""
    tris = []
    for f in faces:
        q = f.corners
        nu = nv = 1
        if max_edge:
            nu = max(1, math.ceil(max(np.linalg.norm(q[1] - q[0]), np.linalg.norm(q[2] - q[3]))
                                   / max_edge))
            nv = max(1, math.ceil(max(np.linalg.norm(q[3] - q[0]), np.linalg.norm(q[2] - q[1]))
                                   / max_edge))
        s = np.linspace(0.0, 1.0, nu + 1)[:, None, None]
        t = np.linspace(0.0, 1.0, nv + 1)[None, :, None]
        # bilinear grid of the planar quad: exact, the sub-quads stay in its plane
        g = (1 - s) * (1 - t) * q[0] + s * (1 - t) * q[1] + s * t * q[2] + (1 - s) * t * q[3]
        a, b, c, d = g[:-1, :-1], g[1:, :-1], g[1:, 1:], g[:-1, 1:]
        tris.append(np.stack([a, b, c], axis=-2).reshape(-1, 3, 3))
        tris.append(np.stack([a, c, d], axis=-2).reshape(-1, 3, 3))
    return np.concatenate(tris) if tris else np.zeros((0, 3, 3))


def write(path: Path, solid: str, triangles: np.ndarray) -> Path:
    """Write an ASCII STL of one solid; coordinates with 17 significant digits."""
    n = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    lines = [f"solid {solid}"]
    for tri, nrm in zip(triangles, n):
        lines.append("  facet normal {:.9e} {:.9e} {:.9e}".format(*nrm))
        lines.append("    outer loop")
        lines.extend("      vertex {:.17g} {:.17g} {:.17g}".format(*v) for v in tri)
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append(f"endsolid {solid}")
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text("\n".join(lines) + "\n")
    return Path(path)


def read(path: Path) -> np.ndarray:
    """(n, 3, 3) triangles of an STL file (via meshio)."""
    import meshio

    with warnings.catch_warnings():  # meshio's binary-size probe overflows on ASCII files
        warnings.simplefilter("ignore", RuntimeWarning)
        m = meshio.read(path, file_format="stl")
    return np.asarray(m.points, dtype=float)[m.cells_dict["triangle"]]


def area(triangles: np.ndarray) -> float:
    return float(0.5 * np.linalg.norm(np.cross(triangles[:, 1] - triangles[:, 0],
                                               triangles[:, 2] - triangles[:, 0]), axis=1).sum())


def enclosed_volume(triangle_sets: Sequence[np.ndarray]) -> float:
    """Volume enclosed by outward-oriented triangles (divergence theorem)."""
    t = np.concatenate(triangle_sets)
    return float(np.einsum("ij,ij->", t[:, 0], np.cross(t[:, 1], t[:, 2])) / 6.0)
