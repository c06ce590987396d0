"""Periodic domains through the coupling (coupling/locate/periodicBox, coupling/fluidDrive), on
the fully periodic box of cases/verification/homogeneousSettling (4 x 4 x 4 cells of 2.76 mm,
cyclic pairs along x, y and z, LIGGGHTS `boundary p p p`).

- Translation invariance: in a periodic box, moving every particle by one cell along each axis
  (wrapped into the box) moves the void fraction field by one cell, whatever lies across the
  periodic faces. The particles are placed across them (a face, an edge and a corner): the
  `divided` parts and the `bigParticle` staircase that lie beyond a cyclic face must land in the
  cells across it, and the diffusion smoothing must spread across it. Compared cell by cell,
  serial, and on 2 ranks cut normal to z (the z pair becomes processorCyclic: the shift is then
  along x and y, whose cyclic pairs stay on each rank).
- Particle volume: sum pi d^3/6 = sum (1 - eps) V in every run (nothing lost across a face).
- Lubrication across a periodic face: two beads closing head-on across the x faces slow down
  exactly as the same pair closing in the middle of the box (and not as a pair without
  lubrication).
- The DEM and the mesh must agree: a clear error naming the file and the key when LIGGGHTS is
  not periodic along a cyclic axis, when the mesh has no cyclic pair along a LIGGGHTS-periodic
  axis, when the periods differ, and when the drive meets the pressureGradient force.
"""
from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem import caselayer
from cfddem.foamcase import copy_case, run, set_entry

CP = "constant/couplingProperties"
CASE = "verification/homogeneousSettling"
N = 4                                   # cells a side
DT = 1e-4                               # one CFD step = one coupling step


def _copy(dest):
    """A copy of the case as committed (the checkout's generated layer, if any, removed)."""
    case = copy_case(CASE, dest)
    caselayer.clean(case)
    return case


def _box(case) -> float:
    return 8 * float(caselayer.read(case / "system/blockMeshDict")["scale"])


def _prepare(tmp_path, model: str, smoothing: str | None, positions: np.ndarray):
    """The box with the given particles (x y z d, metres), frozen, one coupling step."""
    case = _copy(tmp_path)
    set_entry(case, CP, "mode", "frozenParticles")
    set_entry(case, CP, "voidFractionModel", model)
    if smoothing:
        set_entry(case, CP, "smoothing", smoothing)
    set_entry(case, CP, "dem/positionsFile", '"constant/particlePositions"')
    set_entry(case, CP, "dem/positionsDensity", 2500)
    set_entry(case, "system/controlDict", "endTime", DT)
    set_entry(case, "system/controlDict", "writeInterval", DT)
    (case / "constant/particlePositions").write_text(
        "".join(f"{x:.17g} {y:.17g} {z:.17g} {d:.17g}\n" for x, y, z, d in positions))
    return case


def _run(case, ranks: int) -> np.ndarray:
    steps = ["runApplication blockMesh"]
    if ranks > 1:
        steps += ["runApplication decomposePar -force", "runParallel vansDemFoam",
                  "runApplication reconstructPar -latestTime"]
    else:
        steps += ["runApplication vansDemFoam"]
    script = f". \"$CFDDEM_PROJECT/etc/caseFunctions\" && mkdir -p dem/out && {' && '.join(steps)}"
    r = run(["bash", "-c", script], cwd=case, timeout=600, check=False)
    assert r.returncode == 0, (case / "log.vansDemFoam").read_text()[-3000:]
    eps = np.asarray(FoamFieldFile(case / f"{DT:g}" / "voidfraction").internal_field, float)
    return np.broadcast_to(eps, (N**3,)).copy()


def _shift_cells(eps: np.ndarray, di: int, dj: int, dk: int) -> np.ndarray:
    """eps moved by (di, dj, dk) cells (blockMesh order: x fastest, then y, then z)."""
    return np.roll(eps.reshape(N, N, N), (dk, dj, di), axis=(0, 1, 2)).ravel()


def _particles(L: float, model: str) -> np.ndarray:
    c = L / N
    if model == "divided-zfaces":
        return np.array([[0.37 * c, 0.41 * c, 1e-4, 1e-3],
                         [2.2 * c, 1.6 * c, L - 2e-4, 1e-3],
                         [1.7 * c, 2.2 * c, 2.4 * c, 1e-3]])
    if model == "bigParticle":
        # 3 mm across the xmin face on the row of cell centres: covers the centres of the
        # cells on both sides of it (1.28 and 1.48 mm away)
        return np.array([[1e-4, 0.5 * c, 0.5 * c, 3e-3],
                         [2.5 * c, 2.5 * c, L - 1e-4, 3e-3]])
    # 1 mm beads across a face, an edge and a corner of the box, and one inside
    return np.array([[1e-4, 0.37 * c, 0.41 * c, 1e-3],
                     [0.6 * c, L - 2e-4, L - 1.5e-4, 1e-3],
                     [2e-4, 1.5e-4, 1e-4, 1e-3],
                     [1.7 * c, 2.2 * c, 2.4 * c, 1e-3]])


# id, void-fraction model, smoothing, ranks, shift in cells
TRANSLATION = [
    ("divided", "divided", None, 1, (1, 1, 1)),
    ("bigParticle", "bigParticle", None, 1, (1, 1, 1)),
    ("divided-diffusion", "divided", "{ model diffusion; bandwidth 3; }", 1, (1, 1, 1)),
    ("divided-diffusion-2ranks", "divided", "{ model diffusion; bandwidth 3; }", 2, (1, 1, 0)),
    # beads across the z faces only (processorCyclic on 2 ranks), moved along z too: their
    # parts there go to the cells across on the other rank (a part beyond an edge or a corner
    # lands in the face neighbour, an approximation this row keeps out)
    ("divided-2ranks-across-z", "divided-zfaces", None, 2, (1, 1, 1)),
]


@pytest.mark.parametrize("row", TRANSLATION, ids=[r[0] for r in TRANSLATION])
def test_void_fraction_moves_with_the_particles_across_periodic_faces(tmp_path, row):
    name, model, smoothing, ranks, shift = row
    probe = _copy(tmp_path / "probe")
    L = _box(probe)
    shutil.rmtree(probe)
    p = _particles(L, model)
    q = p.copy()
    q[:, :3] = np.mod(p[:, :3] + np.asarray(shift) * L / N, L)
    vf = model.split("-")[0]
    eps_a = _run(_prepare(tmp_path / "a", vf, smoothing, p), ranks)
    eps_b = _run(_prepare(tmp_path / "b", vf, smoothing, q), ranks)
    V = (L / N) ** 3
    solid = math.pi / 6 * np.sum(p[:, 3] ** 3)
    for eps in (eps_a, eps_b):
        assert np.sum(1 - eps) * V == pytest.approx(solid, rel=1e-12)
    # the particles reach across the faces: cells on both sides of the xmin (zmin) face hold
    # solid
    solid_a = (1 - eps_a).reshape(N, N, N)
    if model == "divided-zfaces":
        assert solid_a[0].max() > 0 and solid_a[N - 1].max() > 0
    else:
        assert solid_a[:, :, 0].max() > 0 and solid_a[:, :, N - 1].max() > 0
    # round-off: the cells' volumes (from their points) and the wrapped positions differ in
    # the last digits from cell to cell (measured 9e-12 relative, bigParticle); with
    # smoothing, the linear solve's tolerance 1e-10 sets the digits
    tol = 1e-8 if smoothing else 1e-10
    np.testing.assert_allclose(1 - eps_b, _shift_cells(1 - eps_a, *shift), rtol=0,
                               atol=tol * (1 - eps_a).max())


def test_big_particle_across_processor_faces_as_serial(tmp_path):
    """The bigParticle staircase on 2 ranks (cut normal to z) is the serial one, cell by cell:
    the cells across a processor face (the plane z = L/2, and the processorCyclic z faces)
    whose centres a sphere covers take their share on the neighbouring rank, instead of the
    whole volume folding back into the cells of the particle's own rank."""
    probe = _copy(tmp_path / "probe")
    L = _box(probe)
    shutil.rmtree(probe)
    c = L / N
    p = np.array([[0.5 * c, 0.5 * c, 2 * c + 1e-4, 3e-3],     # on the processor plane
                  [2.5 * c, 2.5 * c, 1e-4, 3e-3],            # on the processorCyclic faces
                  [1.5 * c, 2.5 * c, 2 * c - 2e-4, 3.5e-3]])  # larger, on the plane
    serial = _run(_prepare(tmp_path / "serial", "bigParticle", None, p), 1)
    parallel = _run(_prepare(tmp_path / "parallel", "bigParticle", None, p), 2)
    solid = math.pi / 6 * np.sum(p[:, 3] ** 3)
    V = c ** 3
    assert np.sum(1 - parallel) * V == pytest.approx(solid, rel=1e-12)
    s3 = (1 - serial).reshape(N, N, N)
    # each sphere covers the cell centres on both sides of its plane (serial)
    assert s3[1, 0, 0] > 0 and s3[2, 0, 0] > 0 and s3[0, 2, 2] > 0 and s3[N - 1, 2, 2] > 0
    np.testing.assert_allclose(1 - parallel, 1 - serial, rtol=0, atol=1e-10 * (1 - serial).max())


def _last_dump(case) -> dict[int, np.ndarray]:
    """id -> (vx, vy, vz) of the last LIGGGHTS dump (dem/out/dump.<step>.liggghts)."""
    dumps = sorted((case / "dem/out").glob("dump.*.liggghts"), key=lambda p: int(p.name.split(".")[1]))
    lines = dumps[-1].read_text().splitlines()
    cols = lines[8].split()[2:]
    out = {}
    for line in lines[9:]:
        row = dict(zip(cols, line.split()))
        out[int(row["id"])] = np.array([float(row[k]) for k in ("vx", "vy", "vz")])
    return out


def _pair(tmp_path, across: bool, lubrication: bool) -> dict[int, np.ndarray]:
    """Two 1 mm beads 0.1 mm apart closing head-on along x at 2 x 10 mm/s, no gravity, across
    the x faces or in the middle of the box; 40 coupling steps."""
    case = _copy(tmp_path)
    L = _box(case)
    x1 = L - 5e-4 if across else 0.5 * L - 5e-4
    x2 = x1 + 1.1e-3 - (L if across else 0)
    y = z = 0.5 * L
    (case / "constant/particlePositions").write_text(
        f"{x1:.17g} {y:.17g} {z:.17g} 0.001 0.01 0 0\n{x2:.17g} {y:.17g} {z:.17g} 0.001 -0.01 0 0\n")
    set_entry(case, CP, "dem/positionsFile", '"constant/particlePositions"')
    set_entry(case, CP, "dem/positionsDensity", 2500)
    set_entry(case, CP, "dem/variables/dumpEvery", 40)
    if lubrication:
        set_entry(case, CP, "forceModels/lubrication", "{ type lubrication; }")
    _text(case, "constant/g", "(0 0 -9.81)", "(0 0 0)")
    set_entry(case, "system/controlDict", "endTime", 40 * DT)
    script = ('. "$CFDDEM_PROJECT/etc/caseFunctions" && mkdir -p dem/out && '
              "runApplication blockMesh && runApplication vansDemFoam")
    r = run(["bash", "-c", script], cwd=case, timeout=300, check=False)
    assert r.returncode == 0, (case / "log.vansDemFoam").read_text()[-3000:]
    return _last_dump(case)


def test_lubrication_acts_across_periodic_faces(tmp_path):
    across = _pair(tmp_path / "across", True, True)
    middle = _pair(tmp_path / "middle", False, True)
    free = _pair(tmp_path / "free", False, False)
    assert sorted(across) == sorted(middle) == sorted(free)
    for i in across:
        np.testing.assert_allclose(across[i], middle[i], rtol=1e-9, atol=1e-12)
        # the lubrication force is felt: the pair closes slower than without it
        assert abs(middle[i][0]) < abs(free[i][0]) * (1 - 1e-3)


def _text(case, file: str, old: str, new: str) -> None:
    path = case / file
    text = path.read_text()
    assert old in text, f"{path}: no '{old}'"
    path.write_text(text.replace(old, new))


def _no_z_cyclic(case) -> None:
    """The mesh's z faces as walls (slip for U), the LIGGGHTS input left periodic."""
    bm = case / "system/blockMeshDict"
    text = bm.read_text()
    for name, other in (("zmin", "zmax"), ("zmax", "zmin")):
        text = text.replace(f"{name} {{ type cyclic; neighbourPatch {other};",
                            f"{name} {{ type wall;")
    bm.write_text(text)
    _text(case, "0/U", '".*"        { type cyclic; }',
          '".*"        { type cyclic; }\n    "z.*"       { type slip; }')
    _text(case, "0/p", '".*"        { type cyclic; }',
          '".*"        { type cyclic; }\n    "z.*"       { type zeroGradient; }')


# id, edit of a copy of the case, fragments the error must contain
BAD = [
    ("dem-not-periodic-along-z",
     lambda c: _text(c, "dem/in.liggghts", "boundary        p p p", "boundary        p p f"),
     ["periodic along z", "cyclic patch zmin", "constant/polyMesh/boundary", "in.liggghts",
      "'boundary' must be p along z"]),
    ("mesh-not-periodic-along-z", _no_z_cyclic,
     ["in.liggghts", "periodic along z", "'boundary' p", "no cyclic patch pair normal to z",
      "constant/polyMesh/boundary"]),
    ("periods-differ",
     lambda c: _text(c, "dem/in.liggghts", "${mesh_zmax} units box", "$(0.9*v_mesh_zmax) units box"),
     ["periodic along z", "the periods must be equal", "in.liggghts", "cyclic patch zmin"]),
    ("drive-with-pressureGradient",
     lambda c: set_entry(c, CP, "forceModels/pressure", "{ type pressureGradient; }"),
     ["meanPressureGradient", "forceModels/pressure", "pressureGradient", "archimedes"]),
    ("drive-in-formulation-A",
     lambda c: set_entry(c, CP, "formulation", "A"),
     ["meanPressureGradient", "needs 'formulation B'", "couplingProperties"]),
    ("unknown-drive",
     lambda c: set_entry(c, CP, "meanPressureGradient/type", "nonsense"),
     ["nonsense", "mixtureWeight", "fixed", "couplingProperties"]),
]


@pytest.mark.parametrize("row", BAD, ids=[r[0] for r in BAD])
def test_periodic_mismatch_is_a_clear_error(tmp_path, row):
    name, edit, fragments = row
    case = _copy(tmp_path)
    set_entry(case, "system/controlDict", "endTime", DT)
    edit(case)
    script = ('. "$CFDDEM_PROJECT/etc/caseFunctions" && mkdir -p dem/out && '
              "runApplication blockMesh && vansDemFoam > log.vansDemFoam 2>&1")
    r = run(["bash", "-c", script], cwd=case, timeout=300, check=False)
    log = (case / "log.vansDemFoam").read_text(errors="replace")
    assert r.returncode != 0, log[-2000:]
    text = " ".join(log.split())
    for f in fragments:
        assert f in text, f"{name}: '{f}' not in the error:\n{log[-2000:]}"
    assert "Time = " not in log            # stopped at start-up, before the first step
