"""Build the gmsh model of a :class:`~cfddem.meshes.prism.Prism` and write it as ASCII MSH 2.2.

The section is built with gmsh's built-in kernel at w = 0: structured blocks are transfinite
surfaces, free blocks are meshed with the frontal-Delaunay-for-quads algorithm; every surface is
recombined into quadrilaterals and extruded layer by layer (``recombine=True``), so the cells are
hexahedra (prisms only where a free block could not be fully recombined). Boundary surfaces are
assigned to patches by their position (bounding-box centre against the section's edges and the
layer levels), not by gmsh's internal ordering, and become physical groups named after the patches;
the cells form the physical volume ``fluid``.
"""
from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from .prism import AXES, Prism

#: gmsh element type numbers of 3-D linear elements
_ELEMENT_NAMES = {4: "tetrahedron", 5: "hexahedron", 6: "prism", 7: "pyramid"}


@contextlib.contextmanager
def gmsh_session(verbosity: int = 1) -> Iterator[object]:
    """Initialise gmsh for one model and always finalise it."""
    import gmsh  # imported here: the PyPI wheel loads libgmsh, which takes a moment

    gmsh.initialize(readConfigFiles=False, interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 1 if verbosity > 0 else 0)
        gmsh.option.setNumber("General.Verbosity", verbosity)
        yield gmsh
    finally:
        gmsh.finalize()


def build(gmsh: object, prism: Prism) -> dict[str, list[int]]:
    """Create the geometry, transfinite constraints and physical groups in the current model.

    Returns the surface tags of every patch.
    """
    geo = gmsh.model.geo
    h = prism.cell_size
    xyz = prism.to_xyz(np.column_stack([prism.points, np.zeros(len(prism.points))]))
    pt = [geo.addPoint(*p, h) for p in xyz]
    ndiv = prism.edge_divisions()
    line: dict[frozenset, tuple[int, int]] = {}  # edge -> (tag, start point index)
    for b in prism.blocks:
        for a, c in prism.block_edges(b):
            key = frozenset((a, c))
            if key not in line:
                tag = geo.addLine(pt[a], pt[c])
                geo.mesh.setTransfiniteCurve(tag, ndiv[key] + 1)
                line[key] = (tag, a)
    surfaces = []
    for b in prism.blocks:
        loop = []
        for a, c in prism.block_edges(b):
            tag, start = line[frozenset((a, c))]
            loop.append(tag if start == a else -tag)
        s = geo.addPlaneSurface([geo.addCurveLoop(loop)])
        if b.structured:
            geo.mesh.setTransfiniteSurface(s, "Left", [pt[i] for i in b.corners])
        else:
            geo.mesh.setAlgorithm(2, s, 8)  # frontal-Delaunay for quads
        geo.mesh.setRecombine(2, s)
        surfaces.append(s)

    current = [(2, s) for s in surfaces]
    volumes: list[int] = []
    for n, thickness in zip(prism.layer_divisions(), np.diff(prism.levels)):
        d = prism.to_xyz(np.array([0.0, 0.0, thickness]))
        out = geo.extrude(current, *d, numElements=[n], recombine=True)
        # per input surface: top, volume, then its four lateral surfaces
        current = [out[6 * i] for i in range(len(current))]
        volumes += [out[6 * i + 1][1] for i in range(len(surfaces))]
    geo.synchronize()

    groups = _classify_boundary(gmsh, prism, volumes)
    for name, tags in groups.items():
        gmsh.model.addPhysicalGroup(2, tags, name=name)
    gmsh.model.addPhysicalGroup(3, volumes, name="fluid")
    return groups


def _classify_boundary(gmsh: object, prism: Prism, volumes: list[int]) -> dict[str, list[int]]:
    """Patch of every boundary surface, found from its position."""
    count: dict[int, int] = {}
    for v in volumes:
        for _, s in gmsh.model.getBoundary([(3, v)], oriented=False, combined=False):
            count[abs(s)] = count.get(abs(s), 0) + 1
    scale = float(np.ptp(prism.bounds(), axis=0).max())
    tol = 1e-9 * scale
    edges = [(prism.edge_groups[k], 0.5 * (prism.points[a] + prism.points[b]))
             for k, (a, b) in prism.boundary_edges().items()]
    top = prism.levels[-1]
    groups: dict[str, list[int]] = {}
    for s, c in sorted(count.items()):
        if c != 1:
            continue
        box = np.array(gmsh.model.getBoundingBox(2, s)).reshape(2, 3)
        uvw = box.mean(axis=0)[list(AXES[prism.axes])]
        if abs(uvw[2]) < tol and np.ptp(box[:, AXES[prism.axes][2]]) < tol:
            name = prism.bottom
        elif abs(uvw[2] - top) < tol and np.ptp(box[:, AXES[prism.axes][2]]) < tol:
            name = prism.top
        else:
            k = int(np.searchsorted(prism.levels, uvw[2])) - 1
            hits = [g for g, mid in edges if np.linalg.norm(mid - uvw[:2]) < tol]
            if len(hits) != 1 or not 0 <= k < len(prism.layer_names):
                raise RuntimeError(f"surface {s} at {box.mean(axis=0)} matches no boundary edge")
            name = prism.lateral_patch(hits[0], prism.layer_names[k])
        groups.setdefault(name, []).append(s)
    expected = {p.name for p in prism.patches()}
    if set(groups) != expected:
        raise RuntimeError(f"patches found {sorted(groups)} differ from declared {sorted(expected)}")
    return groups


def write_msh(prism: Prism, path: Path, verbosity: int = 1) -> dict[str, int]:
    """Mesh ``prism`` and write ``path`` (ASCII MSH 2.2); return the count of each cell type."""
    with gmsh_session(verbosity) as gmsh:
        gmsh.model.add("prism")
        build(gmsh, prism)
        gmsh.option.setNumber("Mesh.RecombineAll", 0)
        gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 1)  # blossom: full-quad matching
        return generate_and_write(gmsh, path)


def generate_and_write(gmsh: object, path: Path) -> dict[str, int]:
    """Mesh the current model in 3-D, write ``path`` (ASCII MSH 2.2); the count of each
    cell type."""
    gmsh.model.mesh.generate(3)
    cells: dict[str, int] = {}
    types, tags, _ = gmsh.model.mesh.getElements(3)
    for t, tg in zip(types, tags):
        name = _ELEMENT_NAMES.get(int(t), f"type{int(t)}")
        cells[name] = cells.get(name, 0) + len(tg)
    gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
    gmsh.option.setNumber("Mesh.Binary", 0)
    gmsh.option.setNumber("Mesh.SaveAll", 0)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    gmsh.write(str(path))
    return cells
