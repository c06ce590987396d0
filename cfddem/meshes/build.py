"""Produce everything a case needs from one set of geometry parameters."""
from __future__ import annotations

import dataclasses
import json
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import foam, stl, wallparticles
from .gmsh_model import write_msh


@dataclass
class Result:
    """What :func:`make` wrote, and the measures of the written mesh."""

    poly_mesh: Path
    msh: Path
    cells: dict[str, int]
    patches: dict[str, str]
    stl: dict[str, Path] = field(default_factory=dict)
    wall_data: Path | None = None
    check: foam.CheckMesh | None = None
    summary: dict = field(default_factory=dict)


def make(p, case: Path, dem_dir: Path | None = None, stl_edge: float | None = None,
         wall_patches: tuple[str, ...] = (), d_w: float | None = None, wall_density: float = 2500.0,
         wall_layers: int = 1, check: bool = True, verbosity: int = 0,
         wall_type: int = 1, n_types: int = 1, box_pad: float | None = None) -> Result:
    """Mesh geometry ``p`` into ``case``.

    Writes ``<case>/constant/polyMesh`` and, in ``dem_dir`` (default ``<case>/dem/mesh``): the
    gmsh file ``fluid.msh``, one ASCII STL per patch ``<patch>.stl``, ``allWalls.stl`` (every
    patch a particle cannot cross, i.e. not of type ``patch``, in one solid), optionally
    ``walls.data`` (fixed particles of diameter ``d_w`` behind ``wall_patches``, atom type
    ``wall_type`` of ``n_types``; with ``box_pad`` its box is the domain's grown by that much, else
    the wall particles' own) and ``geometry.json`` (parameters, gravity, patches, exact and
    measured volume and areas). ``stl_edge``: longest STL triangle edge (default 4 cells).
    """
    case = Path(case).resolve()
    dem = Path(dem_dir).resolve() if dem_dir else case / "dem" / "mesh"
    dem.mkdir(parents=True, exist_ok=True)
    prism = p.prism()
    patches = prism.patches()
    unknown = set(wall_patches) - {q.name for q in patches}
    if unknown:
        raise ValueError(f"wall_particles: unknown patches {sorted(unknown)}")
    msh = dem / "fluid.msh"
    cells = write_msh(prism, msh, verbosity=verbosity)
    poly = foam.convert(msh, patches, case, log_dir=dem)
    res = Result(poly, msh, cells, {q.name: q.type for q in patches})
    if check:
        with tempfile.TemporaryDirectory(prefix="meshes-check-") as tmp:
            work = foam.scratch_case(Path(tmp))
            shutil.copytree(poly, work / "constant" / "polyMesh")
            res.check = foam.check_mesh(work)
            (dem / "log.checkMesh").write_text(res.check.output)
        if not res.check.ok:
            raise foam.FoamError(f"checkMesh failed, see {dem / 'log.checkMesh'}")

    edge = stl_edge if stl_edge else 4.0 * prism.cell_size
    faces = prism.faces()
    walls = []
    for q in patches:
        tri = stl.triangulate([f for f in faces if f.patch == q.name], edge)
        res.stl[q.name] = stl.write(dem / f"{q.name}.stl", q.name, tri)
        if q.type != "patch":  # everything a particle cannot cross: wall, empty, symmetry
            walls.append(tri)
    if walls:
        res.stl["allWalls"] = stl.write(dem / "allWalls.stl", "allWalls",
                                     np.concatenate(walls))
    if wall_patches:
        d = d_w if d_w else 0.5 * p.d_p
        centres = wallparticles.place([f for f in faces if f.patch in wall_patches], d, wall_layers)
        box = None if box_pad is None else prism.bounds() + np.array([[-box_pad], [box_pad]])
        res.wall_data = wallparticles.write_data(dem / "walls.data", centres, d, wall_density,
                                                 wall_type, n_types, box=box)

    m = foam.measure(case)
    res.summary = {
        "family": type(p).__name__,
        "parameters": dataclasses.asdict(p),
        "gravity": list(p.gravity()),
        "cell_size": prism.cell_size,
        "particles_per_cell_at_0.55": 0.55 * prism.volume() / sum(cells.values())
        / (np.pi / 6.0 * p.d_p ** 3),
        "cells": cells,
        "patches": res.patches,
        "exact": {"volume": prism.volume(),
                  "patch_area": {q.name: prism.patch_area(q.name) for q in patches}},
        "mesh": {"volume": m.volume, "patch_area": m.patch_area},
        "stl": {k: str(v) for k, v in res.stl.items()},
        "wall_data": str(res.wall_data) if res.wall_data else None,
    }
    (dem / "geometry.json").write_text(json.dumps(res.summary, indent=2) + "\n")
    return res
