"""The one geometry definition behind every mesh and STL: a block-structured planar section
extruded in layers.

Both geometry families are prisms: the chute is its floor plan (z streamwise, x across) extruded
along the bed normal y; the constriction is its (x, y) outline extruded through the thickness z.
A :class:`Prism` holds

* the section: points in section coordinates (u, v) and quadrilateral blocks (counter-clockwise
  corner indices), each either *structured* (transfinite, opposite edges get equal divisions) or
  *free* (unstructured quadrilaterals, for shapes a transfinite block cannot fill well);
* the layers: levels ``w_0 = 0 < w_1 < ... < w_n`` along the extrusion axis, each layer named;
* the patch rule: which patch each boundary face belongs to.

``(u, v, w)`` is mapped to ``(x, y, z)`` by a cyclic permutation (``axes``), so it stays
right-handed and the outward orientation of every face is known. From this one object come the
gmsh model (:mod:`cfddem.meshes.gmsh_model`), the STL walls (:mod:`cfddem.meshes.stl`), the wall particles
(:mod:`cfddem.meshes.wallparticles`) and the exact volume and patch areas that the tests check.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

#: cyclic permutations of (x, y, z): entry i is the xyz index that section axis i (u, v, w) maps to
AXES = {"xyz": (0, 1, 2), "zxy": (2, 0, 1), "yzx": (1, 2, 0)}


@dataclass(frozen=True)
class Block:
    """A quadrilateral block of the section: corner indices counter-clockwise in (u, v)."""

    corners: tuple[int, int, int, int]
    structured: bool = True


@dataclass(frozen=True)
class Patch:
    """An OpenFOAM patch: name and type (``wall``, ``patch``, ``empty``, ``symmetry``, ...)."""

    name: str
    type: str


@dataclass(frozen=True)
class Face:
    """A planar boundary quadrilateral in xyz, corners ordered so the normal points outward."""

    corners: np.ndarray  # (4, 3)
    patch: str


@dataclass
class Prism:
    """Block-structured section (u, v) extruded along w in named layers.

    ``edge_groups`` names every boundary edge of the section (key: frozenset of its two point
    indices). A lateral face takes the patch ``lateral.get((group, layer), group)``; the faces at
    ``w = 0`` and ``w = w_n`` take ``bottom`` and ``top``. ``patch_types`` gives each patch's
    OpenFOAM type.
    """

    points: np.ndarray                      # (n, 2) section points (u, v) [m]
    blocks: Sequence[Block]
    edge_groups: Mapping[frozenset, str]
    levels: np.ndarray                      # (n_layers + 1,) increasing, levels[0] == 0 [m]
    layer_names: Sequence[str]
    bottom: str
    top: str
    patch_types: Mapping[str, str]
    cell_size: float                        # target cell edge h [m]
    axes: str = "xyz"                       # key of AXES: how (u, v, w) maps to (x, y, z)
    lateral: Mapping[tuple[str, str], str] = field(default_factory=dict)
    layer_cells: Sequence[int] | None = None  # cells per layer; default floor(thickness / h)

    def __post_init__(self) -> None:
        self.points = np.asarray(self.points, dtype=float)
        self.levels = np.asarray(self.levels, dtype=float)
        if len(self.layer_names) != len(self.levels) - 1:
            raise ValueError("layer_names: one name per layer expected")
        if not np.all(np.diff(self.levels) > 0) or self.levels[0] != 0.0:
            raise ValueError("levels: must start at 0 and increase strictly")
        for b in self.blocks:
            if _quad_area(self.points[list(b.corners)]) <= 0.0:
                raise ValueError(f"block {b.corners}: corners must be counter-clockwise")
        missing = set(self.boundary_edges()) - set(self.edge_groups)
        if missing:
            raise ValueError(f"edge_groups: boundary edges {sorted(map(sorted, missing))} unnamed")
        unknown = {f.patch for f in self.faces()} - set(self.patch_types)
        if unknown:
            raise ValueError(f"patch_types: no type for {sorted(unknown)}")

    # ------------------------------------------------------------------ section topology
    def block_edges(self, block: Block) -> list[tuple[int, int]]:
        """The four directed edges of a block, counter-clockwise."""
        c = block.corners
        return [(c[i], c[(i + 1) % 4]) for i in range(4)]

    def boundary_edges(self) -> dict[frozenset, tuple[int, int]]:
        """Edges used by exactly one block, directed counter-clockwise (domain on the left)."""
        count: dict[frozenset, list[tuple[int, int]]] = {}
        for b in self.blocks:
            for e in self.block_edges(b):
                count.setdefault(frozenset(e), []).append(e)
        return {k: v[0] for k, v in count.items() if len(v) == 1}

    def edge_divisions(self) -> dict[frozenset, int]:
        """Divisions of every section edge from the target cell size.

        Opposite edges of structured blocks are chained (union-find) and share one count,
        ``floor(shortest / h)`` (at least 1), so no cell is smaller than h along the chain. A free
        block needs an even number of boundary divisions to be filled with quadrilaterals only:
        if the sum is odd, its coarsest-allowed chain is adjusted by one division.
        """
        parent: dict[frozenset, frozenset] = {}

        def find(k: frozenset) -> frozenset:
            while parent.setdefault(k, k) != k:
                k = parent[k]
            return k

        for b in self.blocks:
            es = [frozenset(e) for e in self.block_edges(b)]
            for e in es:
                find(e)
            if b.structured:
                for i in (0, 1):
                    parent[find(es[i])] = find(es[i + 2])
        length = {k: float(np.linalg.norm(np.subtract(*self.points[list(k)]))) for k in parent}
        root_len: dict[frozenset, float] = {}
        for k in parent:
            r = find(k)
            root_len[r] = min(root_len.get(r, math.inf), length[k])
        root_n = {r: max(1, math.floor(L / self.cell_size + 1e-9)) for r, L in root_len.items()}
        for b in self.blocks:
            if b.structured:
                continue
            roots = [find(frozenset(e)) for e in self.block_edges(b)]
            if sum(root_n[r] for r in roots) % 2:
                # a chain that appears an odd number of times around the block changes the parity
                # (prefer coarsening the finest such chain; refine only if all have one cell)
                odd = sorted((r for r in set(roots) if roots.count(r) % 2),
                             key=lambda r: root_len[r] / root_n[r])
                coarsen = [r for r in odd if root_n[r] > 1]
                if coarsen:
                    root_n[coarsen[0]] -= 1
                else:
                    root_n[odd[0]] += 1
        return {k: root_n[find(k)] for k in parent}

    def layer_divisions(self) -> list[int]:
        if self.layer_cells is not None:
            return list(self.layer_cells)
        return [max(1, math.floor(t / self.cell_size + 1e-9)) for t in np.diff(self.levels)]

    # ------------------------------------------------------------------ coordinates
    def to_xyz(self, uvw: np.ndarray) -> np.ndarray:
        """Map (..., 3) section coordinates (u, v, w) to (x, y, z)."""
        uvw = np.asarray(uvw, dtype=float)
        xyz = np.empty_like(uvw)
        xyz[..., list(AXES[self.axes])] = uvw
        return xyz

    # ------------------------------------------------------------------ boundary faces
    def lateral_patch(self, group: str, layer: str) -> str:
        return self.lateral.get((group, layer), group)

    def faces(self) -> list[Face]:
        """Every boundary face as a planar quadrilateral in xyz with outward orientation."""
        out: list[Face] = []
        P = self.points
        for key, (a, b) in self.boundary_edges().items():
            group = self.edge_groups[key]
            for k, layer in enumerate(self.layer_names):
                w0, w1 = self.levels[k], self.levels[k + 1]
                uvw = np.array([[*P[a], w0], [*P[b], w0], [*P[b], w1], [*P[a], w1]])
                out.append(Face(self.to_xyz(uvw), self.lateral_patch(group, layer)))
        for blk in self.blocks:
            c = list(blk.corners)
            bottom = np.column_stack([P[c[::-1]], np.zeros(4)])
            top = np.column_stack([P[c], np.full(4, self.levels[-1])])
            out.append(Face(self.to_xyz(bottom), self.bottom))
            out.append(Face(self.to_xyz(top), self.top))
        return out

    def patches(self) -> list[Patch]:
        """The patches in a stable order (the order of first appearance in :meth:`faces`)."""
        names = list(dict.fromkeys(f.patch for f in self.faces()))
        return [Patch(n, self.patch_types[n]) for n in names]

    # ------------------------------------------------------------------ exact measures
    def section_area(self) -> float:
        return float(sum(_quad_area(self.points[list(b.corners)]) for b in self.blocks))

    def volume(self) -> float:
        return self.section_area() * float(self.levels[-1])

    def patch_area(self, name: str) -> float:
        return float(sum(quad_area_3d(f.corners) for f in self.faces() if f.patch == name))

    def bounds(self) -> np.ndarray:
        """(2, 3) bounding box of the domain in xyz."""
        lo = self.to_xyz(np.array([*self.points.min(axis=0), 0.0]))
        hi = self.to_xyz(np.array([*self.points.max(axis=0), self.levels[-1]]))
        return np.array([lo, hi])

    def contains(self, xyz: np.ndarray, tol: float = 0.0) -> np.ndarray:
        """Whether points (..., 3) lie inside the domain (at least ``tol`` from its boundary)."""
        xyz = np.asarray(xyz, dtype=float)
        uvw = xyz[..., list(AXES[self.axes])]
        inside_w = (uvw[..., 2] >= tol) & (uvw[..., 2] <= self.levels[-1] - tol)
        inside_uv = np.zeros(uvw.shape[:-1], dtype=bool)
        for b in self.blocks:
            q = self.points[list(b.corners)]
            d = [_signed_distance(uvw[..., :2], q[i], q[(i + 1) % 4]) for i in range(4)]
            inside_uv |= np.all(np.stack(d) >= -1e-15, axis=0)
        if tol > 0.0:
            for a, b in self.boundary_edges().values():
                inside_uv &= _segment_distance(uvw[..., :2], self.points[a], self.points[b]) >= tol
        return inside_uv & inside_w


def _quad_area(q: np.ndarray) -> float:
    """Signed area of a planar (4, 2) polygon (shoelace), positive when counter-clockwise."""
    x, y = q[:, 0], q[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def quad_area_3d(q: np.ndarray) -> float:
    """Area of a planar quadrilateral in 3-D (half the norm of the diagonal cross product)."""
    return 0.5 * float(np.linalg.norm(np.cross(q[2] - q[0], q[3] - q[1])))


def _signed_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of points p (..., 2) to the line a->b, positive on its left."""
    t = b - a
    return (t[0] * (p[..., 1] - a[1]) - t[1] * (p[..., 0] - a[0])) / np.linalg.norm(t)


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    t = b - a
    s = np.clip(((p - a) @ t) / (t @ t), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[..., None] * t), axis=-1)
