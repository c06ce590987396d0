"""The DEM side: particles thrown at the contraction walls in LIGGGHTS (walls from the STL) stay
inside the fluid mesh, and the fixed-particle walls sit behind the mesh walls."""
from __future__ import annotations

import math
import shutil
import subprocess

import numpy as np
import pytest

from cfddem.closures import G
from cfddem.meshes import params, wallparticles

LIGGGHTS_INPUT = """\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block {lo[0]} {hi[0]} {lo[1]} {hi[1]} {lo[2]} {hi[2]} units box
create_box 1 box
neighbor {skin} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
fix gravi all gravity {g_mag} vector {g[0]} {g[1]} {g[2]}
fix cad all mesh/surface file {stl} type 1
fix walls all wall/gran model hertz tangential history mesh n_meshes 1 meshes cad
{atoms}
set atom * diameter {d} density 2500
velocity all set 0 0 0 units box
{velocities}
fix integr all nve/sphere
thermo_modify lost ignore norm no
dump d all custom 20 dump.drop id x y z radius
run 4000
"""


def test_particles_thrown_at_the_contraction_stay_in_the_fluid_mesh(built, tmp_path):
    if shutil.which("liggghts") is None:
        pytest.skip("liggghts not on PATH")
    p, r, case = built("chute-small")
    prism, d = p.prism(), p.d_p
    z = 0.5 * (p.z_contraction_start + p.z_contraction_end)
    bz = float(p.half_width(z))
    # two particles 1.5 d from the converging walls, thrown at them; one thrown at the lid
    start = np.array([[bz - 1.5 * d, 0.3 * p.height, z], [-(bz - 1.5 * d), 0.3 * p.height, z],
                      [0.0, 0.5 * p.height, 0.5 * z]])
    vel = [(0.5, 0.0, 0.0), (-0.5, 0.0, 0.0), (0.0, 0.5, 0.0)]
    frames = _throw(tmp_path, p, r, start, vel)
    assert len(frames) > 100 and all(len(f) == 3 for f in frames)
    x = np.stack(frames)                                     # (frames, particles, 3)
    radius = 0.5 * d
    # never more than a fifth of the radius into a wall ...
    assert prism.contains(x, tol=0.8 * radius).all()
    # ... and each particle did touch one (came within 2 % of its radius of contact)
    assert (~prism.contains(x, tol=1.02 * radius)).any(axis=0).all()


def test_particles_thrown_at_the_wedges_blunt_ends_stay_in_the_fluid_mesh(built, tmp_path):
    """Exit ``wedges``: the blunt back faces (contractionWalls.stl) and the full-width side walls
    downstream of them stop beads thrown at them, from the STL of every wall."""
    if shutil.which("liggghts") is None:
        pytest.skip("liggghts not on PATH")
    p, r, case = built("chute-wet", exit="wedges", contraction_start=0.07)
    prism, d = p.prism(), p.d_p
    z1, b0, bc = p.z_contraction_end, 0.5 * p.width, 0.5 * p.exit_width
    xb = 0.5 * (b0 + bc)                               # mid-way across a back face
    start = np.array([[xb, 0.3 * p.height, z1 + 1.5 * d], [-xb, 0.3 * p.height, z1 + 1.5 * d],
                      [b0 - 1.5 * d, 0.3 * p.height, 0.5 * (z1 + p.length)]])
    vel = [(0.0, 0.0, -0.5), (0.0, 0.0, -0.5), (0.5, 0.0, 0.0)]
    x = np.stack(_throw(tmp_path, p, r, start, vel))
    assert x.shape[1] == 3
    radius = 0.5 * d
    assert prism.contains(x, tol=0.8 * radius).all()
    assert (~prism.contains(x, tol=1.02 * radius)).any(axis=0).all()
    # the beads thrown upstream bounced off the back faces, not off anything past them
    assert (x[:, :2, 2] > z1).all()


def _throw(tmp_path, p, r, start, vel) -> list[np.ndarray]:
    """LIGGGHTS with the chute's STL walls and beads started at ``start`` with ``vel``: the
    dump's positions, a frame each."""
    prism, d = p.prism(), p.d_p
    lo, hi = prism.bounds()
    text = LIGGGHTS_INPUT.format(
        lo=lo - 5 * d, hi=hi + 5 * d, skin=0.5 * d, g_mag=G, g=np.array(p.gravity()) / G,
        stl=r.stl["allWalls"], d=d,
        atoms="\n".join(f"create_atoms 1 single {x} {y} {zz} units box" for x, y, zz in start),
        velocities="\n".join(f"set atom {i + 1} vx {v[0]} vy {v[1]} vz {v[2]}"
                             for i, v in enumerate(vel)))
    (tmp_path / "in.drop").write_text(text)
    proc = subprocess.run(["liggghts", "-in", "in.drop", "-log", "log.liggghts"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:]
    return _read_dump(tmp_path / "dump.drop")


def _read_dump(path) -> list[np.ndarray]:
    frames, lines = [], path.read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
            rows = sorted(list(map(float, s.split())) for s in lines[i + 7:i + 7 + n])
            frames.append(np.array([row[1:4] for row in rows]))
            i += 7 + n
        else:
            i += 1
    return frames


def test_wall_particles_sit_behind_the_walls():
    p = params("chute-small")
    prism = p.prism()
    d_w = 0.5 * p.d_p
    for f in (f for f in prism.faces() if f.patch == "contractionWalls"):
        q = f.corners
        c = wallparticles.place([f], d_w, layers=2)
        nu = math.floor(np.linalg.norm(q[1] - q[0]) / d_w)
        nv = math.floor(np.linalg.norm(q[3] - q[0]) / d_w)
        assert len(c) == 2 * nu * nv
        assert not prism.contains(c).any()                 # outside the fluid ...
        n = np.cross(q[1] - q[0], q[2] - q[0])
        n /= np.linalg.norm(n)
        depth = np.round((c - q[0]) @ n / d_w, 9)           # ... first layer tangent to the wall
        assert sorted(set(depth)) == [0.5, 1.5]
