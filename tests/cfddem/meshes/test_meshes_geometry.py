"""Every geometry at two resolutions: checkMesh, declared patches and types, and the volume and
areas of the OpenFOAM mesh and of the STL against closed-form values (1e-6 relative)."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cfddem.meshes import stl

TOL = 1e-6


def chute_exact(p) -> dict[str, float]:
    b0, bc, H, L = p.width, p.exit_ratio * p.width, p.height, p.contraction_length
    zs = p.length - L if p.contraction_start is None else p.contraction_start
    g = H if p.gate_height is None else p.gate_height
    down = p.length - zs - L                       # the section downstream of the contraction
    wedges = p.exit == "wedges"                    # full width b0 past the wedges, else b_c
    b_down = b0 if wedges else bc
    plan = b0 * zs + 0.5 * (b0 + bc) * L + b_down * down
    converging = 2.0 * H * math.hypot(L, 0.5 * (b0 - bc))
    out = {"volume": H * plan, "inlet": b0 * g, "outlet": b_down * H, "floor": plan,
           "lid" if p.lid else "top": plan,
           # the wedges' blunt back faces, normal to z, belong to the contraction walls
           "contractionWalls": converging + (H * (b0 - bc) if wedges else 0.0)}
    if zs + down > 1e-9 * p.length:                # straight walls: upstream, downstream
        out["sideWalls"] = 2.0 * H * (zs + down)
    if g < H:
        out["gate"] = b0 * (H - g)
    return out


def constriction_exact(p) -> dict[str, float]:
    W, w, t = p.width, p.opening, p.thickness
    Lt = 0.0 if p.taper_angle == 90 else 0.5 * (W - w) / math.tan(math.radians(p.taper_angle))
    section = W * p.upstream_length + 0.5 * (W + w) * Lt + w * p.downstream_length
    return {"volume": t * section, "inlet": W * t, "outlet": w * t, "frontAndBack": 2 * section,
            "constrictionWalls": 2.0 * t * math.hypot(Lt, 0.5 * (W - w))}


CHUTE_CLOSED = {"inlet": "patch", "gate": "wall", "floor": "wall", "sideWalls": "wall",
                "contractionWalls": "wall", "lid": "wall", "outlet": "patch"}
CHUTE_OPEN = {"inlet": "patch", "floor": "wall", "sideWalls": "wall",
              "contractionWalls": "wall", "top": "patch", "outlet": "patch"}
CONDUIT_2D = {"inlet": "patch", "outlet": "patch", "walls": "wall", "constrictionWalls": "wall",
              "frontAndBack": "empty"}

# id: (preset, overrides, exact(p), declared patch types, two resolutions (cell_to_particle))
GEOMETRIES = {
    "chute-small": ("chute-small", {}, chute_exact, CHUTE_CLOSED, (2.0, 3.0)),
    "chute-open-exit": ("chute-small", dict(lid=False, gate_height=None, contraction_start=0.02),
                        chute_exact, CHUTE_OPEN, (2.0, 3.0)),
    "chute-wet": ("chute-wet", {}, chute_exact, CHUTE_CLOSED, (2.5, 4.0)),
    "chute-wedges": ("chute-wet", dict(exit="wedges", contraction_start=0.07), chute_exact,
                     CHUTE_CLOSED, (2.5, 4.0)),
    "chute-open-wedges": ("chute-small", dict(lid=False, gate_height=None, exit="wedges",
                                              contraction_start=0.02), chute_exact, CHUTE_OPEN,
                          (2.0, 3.0)),
    "chute-dry": ("chute-dry", {}, chute_exact, CHUTE_CLOSED, (4.0, 6.0)),
    "constriction-2d": ("constriction-2d", {}, constriction_exact, CONDUIT_2D, (2.0, 2.5)),
    "constriction-step": ("constriction-small", dict(taper_angle=90.0), constriction_exact,
                          CONDUIT_2D, (2.0, 2.5)),
    "constriction-steep-2d": ("constriction", dict(opening_to_particle=2.5, taper_angle=15.0),
                              constriction_exact, {**CONDUIT_2D, "frontAndBack": "symmetry"},
                              (2.0, 3.0)),
    "constriction-3d": ("constriction-3d", {}, constriction_exact,
                        {**CONDUIT_2D, "frontAndBack": "wall"}, (2.5, 3.5)),
}
CASES = [pytest.param(gid, c, id=f"{gid}-c{c:g}")
         for gid, (*_, res) in GEOMETRIES.items() for c in res]


def _build(built, gid, c):
    preset, overrides, exact, types, _ = GEOMETRIES[gid]
    if gid == "constriction-steep-2d":
        overrides = {**overrides, "front_back": "symmetry"}
    p, r, case = built(preset, cell_to_particle=c, **overrides)
    return p, r, case, exact(p), types


@pytest.mark.parametrize("gid, c", CASES)
def test_checkmesh_and_patches(built, gid, c):
    from cfddem.meshes.foam import read_boundary

    p, r, case, exact, types = _build(built, gid, c)
    assert r.check is not None and r.check.ok, r.check.output[-2000:]
    assert r.check.cells == sum(r.cells.values())
    # OpenFOAM's own cell volumes (checkMesh prints 17 digits with the scratch controlDict)
    total = re.search(r"Total volume = ([-+0-9.eE]+)", r.check.output)
    assert total and float(total.group(1).rstrip(".")) == pytest.approx(exact["volume"], rel=TOL)
    boundary = read_boundary(case)
    assert {n: d["type"] for n, d in boundary.items()} == types
    assert all(d["nFaces"] > 0 for d in boundary.values())


@pytest.mark.parametrize("gid, c", CASES)
def test_mesh_and_stl_measures(built, gid, c):
    from cfddem.meshes.foam import measure

    p, r, case, exact, types = _build(built, gid, c)
    m = measure(case)
    assert m.volume == pytest.approx(exact["volume"], rel=TOL)
    triangles = {name: stl.read(path) for name, path in r.stl.items() if name != "allWalls"}
    assert stl.enclosed_volume(list(triangles.values())) == pytest.approx(exact["volume"], rel=TOL)
    for name, area in exact.items():
        if name == "volume":
            continue
        assert m.patch_area[name] == pytest.approx(area, rel=TOL), name
        assert stl.area(triangles[name]) == pytest.approx(area, rel=TOL), name
    wall_area = sum(a for n, a in m.patch_area.items() if types[n] != "patch")
    assert stl.area(stl.read(r.stl["allWalls"])) == pytest.approx(wall_area, rel=TOL)


@pytest.mark.parametrize("gid, c", CASES)
def test_cells(built, gid, c):
    """Hexahedra (a few prisms allowed in a free-meshed taper); the cell size from d_p."""
    p, r, case, exact, _ = _build(built, gid, c)
    n = sum(r.cells.values())
    assert r.cells.get("hexahedron", 0) >= 0.95 * n
    if "chute" in gid or p.taper_angle == 90:
        assert set(r.cells) == {"hexahedron"}
    if getattr(p, "dimension", 3) == 2:  # one cell through the thickness
        prism = p.prism()
        assert n == pytest.approx(exact["volume"] / p.thickness / p.cell_size ** 2, rel=0.6)
        assert prism.layer_divisions() == [1]
    # mean cell no smaller than the target size in the structured chute
    if "chute" in gid:
        assert exact["volume"] / n >= 0.999 * p.cell_size ** 3


def test_stl_walls_on_mesh_boundary(built):
    """Every STL vertex lies on the boundary of the fluid domain, none outside it."""
    p, r, case = built("chute-small")
    prism = p.prism()
    v = stl.read(r.stl["allWalls"]).reshape(-1, 3)
    scale = np.ptp(prism.bounds(), axis=0).max()
    assert prism.contains(v * (1 - 1e-12) + 1e-12 * v.mean(axis=0)).all()
    assert not prism.contains(v, tol=1e-9 * scale).any()
