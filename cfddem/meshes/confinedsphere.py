"""Confined sphere: one sphere on the axis of a circular pipe (cases/verification/confinedSphere).

The 3-D analogue of the bridging paper's "flow past a confined cylinder" check of the PSI-Cell
staircase. **z along the axis** (flow +z, inlet at ``z = -upstream*d``, outlet at
``z = downstream*d``), the sphere centred at the origin, pipe diameter ``D = d/blockage``.

Two meshes of the same pipe (gmsh Python API, ASCII MSH 2.2, ``gmshToFoam``):

- ``obstacle=false`` ("represented"): the empty pipe, all hexahedra. The section is an O-grid (a
  central square of side ``D/2`` with ``2*cells_per_d`` divisions per edge, so its cells are
  exactly ``d/cells_per_d`` wide, and four curved blocks to the wall), extruded in layers of the
  same thickness; the sphere centre is a mesh vertex. The sphere is put in later as a frozen DEM
  particle (bigParticle void fraction): no STL, no DEM walls are needed.
- ``obstacle=true`` ("resolved"): the pipe with the sphere cut out (OpenCASCADE), tetrahedra
  graded from ``d/surface_cells_per_d`` on the sphere to ``d/cells_per_d`` away from it, with a
  refined wake box of ``d/wake_cells_per_d`` up to ``wake_length*d`` behind the sphere; the sphere
  is the wall patch ``sphere``.

Patches: ``inlet``, ``outlet`` (patch), ``pipeWall`` (``wall_type``: wall, or patch for a slip
wall set in 0/U), and ``sphere`` (wall, resolved only).

Command (``cfddem meshes confined-sphere [key=value ...] --case DIR``), or ``python -m
cfddem.meshes.confinedsphere``; it writes ``<case>/constant/polyMesh`` (checkMesh must say Mesh OK) and
``<case>/constant/geometry.json`` (parameters and cell counts).
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import math
import shutil
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .foam import FoamError, check_mesh, convert, missing_tools, scratch_case
from .gmsh_model import generate_and_write, gmsh_session
from .params import coerce, require, require_positive
from .prism import Patch

#: preset name -> parameter overrides
PRESETS: dict[str, dict[str, Any]] = {
    "confined-sphere": {},
    "confined-sphere-resolved": {"obstacle": True},
}


@dataclass(frozen=True)
class ConfinedSphere:
    """Parameters of the pipe and its sphere (SI units; lengths in sphere diameters where said)."""

    d: float = 0.01                 #: sphere diameter [m]
    blockage: float = 0.25          #: d/D
    upstream: float = 6.0           #: inlet to sphere centre [d]
    downstream: float = 10.0        #: sphere centre to outlet [d]
    cells_per_d: int = 4            #: hex cells per d (represented); far-field tet size (resolved)
    obstacle: bool = False          #: cut the sphere out (resolved) or not (represented)
    surface_cells_per_d: float = 16.0  #: resolved: tet size d/this on the sphere
    wake_cells_per_d: float = 8.0   #: resolved: tet size d/this in the wake box
    wake_length: float = 3.0        #: resolved: wake box length behind the sphere [d]
    wall_type: str = "wall"         #: pipeWall patch type: wall (no-slip) or patch (slip in 0/U)

    def __post_init__(self) -> None:
        require_positive("d", self.d)
        require(0 < self.blockage <= 0.5, "blockage", f"d/D must be in (0, 0.5], got {self.blockage!r}")
        require(self.upstream >= 1, "upstream", f"must be >= 1 (sphere diameters), got {self.upstream!r}")
        require(self.downstream >= 1, "downstream", f"must be >= 1, got {self.downstream!r}")
        require(int(self.cells_per_d) == self.cells_per_d and self.cells_per_d >= 1, "cells_per_d",
                f"must be a whole number >= 1, got {self.cells_per_d!r}")
        require(self.surface_cells_per_d >= self.cells_per_d, "surface_cells_per_d",
                "must be >= cells_per_d")
        require(self.wake_cells_per_d >= self.cells_per_d, "wake_cells_per_d", "must be >= cells_per_d")
        require(self.wake_length >= 0, "wake_length", "must be >= 0")
        require(self.wall_type in ("wall", "patch"), "wall_type", "must be wall or patch")
        # the represented O-grid puts whole layers between inlet, sphere centre and outlet
        for name in ("upstream", "downstream"):
            n = getattr(self, name) * self.cells_per_d
            require(self.obstacle or abs(n - round(n)) < 1e-9, name,
                    "times cells_per_d must be a whole number of layers")

    @property
    def D(self) -> float:
        """Pipe diameter [m]."""
        return self.d / self.blockage

    @property
    def h(self) -> float:
        """Cell edge of the represented core [m]."""
        return self.d / self.cells_per_d

    def patches(self) -> list[Patch]:
        out = [Patch("inlet", "patch"), Patch("outlet", "patch"), Patch("pipeWall", self.wall_type)]
        if self.obstacle:
            out.append(Patch("sphere", "wall"))
        return out

    def exact_volume(self) -> float:
        """Fluid volume of the (ideal) geometry [m3]."""
        L = (self.upstream + self.downstream) * self.d
        v = math.pi * self.D**2 / 4 * L
        return v - (math.pi * self.d**3 / 6 if self.obstacle else 0.0)


def _ogrid(gmsh: Any, p: ConfinedSphere) -> None:
    """Hexahedral pipe: O-grid section at the inlet, extruded along +z."""
    geo = gmsh.model.geo
    R, b, n = p.D / 2, p.D / 4, int(p.cells_per_d)
    z0 = -p.upstream * p.d
    nsq = 2 * n                                   # square edge D/2 in cells of d/n
    # radial: from the square (distance b..b*sqrt2) to the wall (R = 2b); cells about d/n
    nrad = max(1, round((R - b * (1 + math.sqrt(2)) / 2) / p.h))
    c = geo.addPoint(0, 0, z0)
    sq = [geo.addPoint(sx * b, sy * b, z0) for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
    s = R / math.sqrt(2)
    ci = [geo.addPoint(sx * s, sy * s, z0) for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
    sql = [geo.addLine(sq[i], sq[(i + 1) % 4]) for i in range(4)]
    arc = [geo.addCircleArc(ci[i], c, ci[(i + 1) % 4]) for i in range(4)]
    rad = [geo.addLine(sq[i], ci[i]) for i in range(4)]
    for t in sql + arc:
        geo.mesh.setTransfiniteCurve(t, nsq + 1)
    for t in rad:
        geo.mesh.setTransfiniteCurve(t, nrad + 1)
    surfs = [geo.addPlaneSurface([geo.addCurveLoop(sql)])]
    for i in range(4):
        j = (i + 1) % 4
        surfs.append(geo.addPlaneSurface([geo.addCurveLoop([sql[i], rad[j], -arc[i], -rad[i]])]))
    for sf in surfs:
        geo.mesh.setTransfiniteSurface(sf)
        geo.mesh.setRecombine(2, sf)
    nz = round((p.upstream + p.downstream) * n)
    L = (p.upstream + p.downstream) * p.d
    geo.extrude([(2, sf) for sf in surfs], 0, 0, L, numElements=[nz], recombine=True)
    geo.synchronize()
    _physical_by_position(gmsh, p)


def _cut(gmsh: Any, p: ConfinedSphere) -> None:
    """Tetrahedral pipe with the sphere cut out, sizes graded by distance from the sphere."""
    occ = gmsh.model.occ
    R = p.D / 2
    z0, L = -p.upstream * p.d, (p.upstream + p.downstream) * p.d
    pipe = occ.addCylinder(0, 0, z0, 0, 0, L, R)
    ball = occ.addSphere(0, 0, 0, p.d / 2)
    occ.cut([(3, pipe)], [(3, ball)])
    occ.synchronize()
    _physical_by_position(gmsh, p)
    f = gmsh.model.mesh.field
    sphere_surfs = [t for (dim, t) in gmsh.model.getEntities(2)
                    if _kind(gmsh, t, p) == "sphere"]
    hs, hw, hf = p.d / p.surface_cells_per_d, p.d / p.wake_cells_per_d, p.d / p.cells_per_d
    dist = f.add("Distance")
    f.setNumbers(dist, "SurfacesList", sphere_surfs)
    f.setNumber(dist, "Sampling", 200)
    thr = f.add("Threshold")
    f.setNumber(thr, "InField", dist)
    f.setNumber(thr, "SizeMin", hs)
    f.setNumber(thr, "SizeMax", hf)
    f.setNumber(thr, "DistMin", 0.05 * p.d)
    f.setNumber(thr, "DistMax", 0.05 * p.d + (hf - hs) / 0.15)   # growth ~15 % per cell
    fields = [thr]
    if p.wake_length > 0:
        box = f.add("Box")
        f.setNumber(box, "VIn", hw)
        f.setNumber(box, "VOut", hf)
        f.setNumber(box, "XMin", -0.75 * p.d)
        f.setNumber(box, "XMax", 0.75 * p.d)
        f.setNumber(box, "YMin", -0.75 * p.d)
        f.setNumber(box, "YMax", 0.75 * p.d)
        f.setNumber(box, "ZMin", -0.75 * p.d)
        f.setNumber(box, "ZMax", p.wake_length * p.d)
        f.setNumber(box, "Thickness", 0.5 * p.d)
        fields.append(box)
    mn = f.add("Min")
    f.setNumbers(mn, "FieldsList", fields)
    f.setAsBackgroundMesh(mn)
    for opt in ("Mesh.MeshSizeExtendFromBoundary", "Mesh.MeshSizeFromPoints",
                "Mesh.MeshSizeFromCurvature"):
        gmsh.option.setNumber(opt, 0)
    gmsh.option.setNumber("Mesh.Algorithm3D", 1)       # Delaunay
    gmsh.option.setNumber("Mesh.Optimize", 1)


def _kind(gmsh: Any, surf: int, p: ConfinedSphere) -> str:
    """Patch of a boundary surface from its bounding box."""
    x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(2, surf)
    zin, zout = -p.upstream * p.d, p.downstream * p.d
    tol = 1e-3 * p.d        # OpenCASCADE pads bounding boxes by 1e-7 m
    if abs(z1 - zin) < tol and abs(z0 - zin) < tol:
        return "inlet"
    if abs(z0 - zout) < tol and abs(z1 - zout) < tol:
        return "outlet"
    if max(abs(x0), abs(x1), abs(y0), abs(y1), abs(z0), abs(z1)) < 0.5 * p.d + tol:
        return "sphere"
    return "pipeWall"


def _physical_by_position(gmsh: Any, p: ConfinedSphere) -> None:
    vols = [t for _, t in gmsh.model.getEntities(3)]
    bnd = gmsh.model.getBoundary([(3, v) for v in vols], combined=True, oriented=False)
    groups: dict[str, list[int]] = {}
    for _, t in bnd:
        groups.setdefault(_kind(gmsh, abs(t), p), []).append(abs(t))
    for name in [q.name for q in p.patches()]:
        if name not in groups:
            raise RuntimeError(f"confined sphere: no boundary surface for patch {name}")
        gmsh.model.addPhysicalGroup(2, groups[name], name=name)
    gmsh.model.addPhysicalGroup(3, vols, name="fluid")


def write_msh(p: ConfinedSphere, path: Path, verbosity: int = 0) -> dict[str, int]:
    """Mesh ``p`` and write ``path`` (ASCII MSH 2.2); return the count of each cell type."""
    with gmsh_session(verbosity) as gmsh:
        gmsh.model.add("confinedSphere")
        (_cut if p.obstacle else _ogrid)(gmsh, p)
        return generate_and_write(gmsh, path)


def make(p: ConfinedSphere, case: Path, check: bool = True, verbosity: int = 0) -> dict[str, Any]:
    """Write ``<case>/constant/polyMesh`` and ``<case>/constant/geometry.json``; return the summary."""
    case = Path(case).resolve()
    with tempfile.TemporaryDirectory(prefix="confinedSphere-") as tmp:
        msh = Path(tmp) / "fluid.msh"
        cells = write_msh(p, msh, verbosity)
        convert(msh, p.patches(), case, None)
    ok = None
    if check:
        with tempfile.TemporaryDirectory(prefix="confinedSphere-check-") as tmp:
            work = scratch_case(Path(tmp))
            shutil.copytree(case / "constant" / "polyMesh", work / "constant" / "polyMesh")
            cm = check_mesh(work)
        if not cm.ok:
            raise FoamError("checkMesh did not say Mesh OK:\n"
                            + "\n".join(cm.output.strip().splitlines()[-20:]))
        ok = True
    summary = {"family": "confinedSphere", "parameters": dataclasses.asdict(p), "D": p.D,
               "cells": cells, "n_cells": sum(cells.values()), "checkMesh_ok": ok,
               "exact_volume": p.exact_volume(),
               "patches": {q.name: q.type for q in p.patches()}}
    (case / "constant" / "geometry.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def params(name: str, **overrides: Any) -> ConfinedSphere:
    """Parameters of preset ``name`` with ``overrides`` (validated)."""
    if name not in PRESETS:
        raise ValueError(f"confined sphere: unknown preset {name!r}; known: {', '.join(PRESETS)}")
    return ConfinedSphere(**{**PRESETS[name], **overrides})


def main(argv: list[str] | None = None) -> int:
    """``cfddem meshes confined-sphere[-resolved] [key=value ...] [--case DIR] [--no-check]``."""
    ap = argparse.ArgumentParser(prog="cfddem meshes confined-sphere", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("name", choices=sorted(PRESETS))
    ap.add_argument("overrides", nargs="*", metavar="key=value")
    ap.add_argument("--case", type=Path, default=Path("."))
    ap.add_argument("--no-check", action="store_true")
    ap.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        bad = [kv for kv in a.overrides if "=" not in kv]
        if bad:
            raise ValueError(f"expected key=value, got {' '.join(bad)}")
        kw = coerce(ConfinedSphere, dict(kv.split("=", 1) for kv in a.overrides))
        if "cells_per_d" in kw:
            kw["cells_per_d"] = int(kw["cells_per_d"])
        p = params(a.name, **kw)
    except ValueError as e:
        print(f"cfddem meshes: {e}", file=sys.stderr)
        return 2
    missing = missing_tools()
    if missing:
        print(f"cfddem meshes: OpenFOAM utilities not found: {' '.join(missing)}", file=sys.stderr)
        return 3
    try:
        s = make(p, a.case, check=not a.no_check, verbosity=5 if a.verbose else 0)
    except (FoamError, RuntimeError) as e:
        print(f"cfddem meshes: {e}", file=sys.stderr)
        return 1
    print(f"cfddem meshes: {a.name}, d {p.d:g} m, D {p.D:g} m, "
          + ", ".join(f"{n} {k}" for k, n in s["cells"].items())
          + (", checkMesh OK" if s["checkMesh_ok"] else ", not checked"))
    print(f"  wrote {Path(a.case).resolve() / 'constant' / 'polyMesh'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
