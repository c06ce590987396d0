"""Readers: dump custom round trip, malformed dumps, VTK via meshio, a real LIGGGHTS dump."""

import gzip
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cfddem.dump import DumpFormatError, expand_paths, iter_dump, iter_frames, write_dump, write_vtk
from pp_synth import make_frame


def frames(n_frames=3, n=50, seed=0):
    rng = np.random.default_rng(seed)
    return [make_frame(rng.random((n + k, 3)), rng.normal(size=(n + k, 3)), 5e-4, 100 * k,
                       box=[[0, 1], [0, 2], [0, 3]]) for k in range(n_frames)]


@pytest.mark.parametrize("compress", [False, True])
def test_dump_round_trip(tmp_path, compress):
    src = frames()
    p = tmp_path / "dump.liggghts"
    write_dump(p, src, precision=17)
    if compress:
        with open(p, "rb") as f, gzip.open(str(p) + ".gz", "wb") as g:
            g.write(f.read())
        p = Path(str(p) + ".gz")
    got = list(iter_dump(p, dt=1e-4))
    assert [f.timestep for f in got] == [0, 100, 200]
    assert [f.time for f in got] == pytest.approx([0.0, 0.01, 0.02])
    for a, b in zip(src, got):
        assert b.columns == a.columns
        np.testing.assert_array_equal(b.data, a.data)
        np.testing.assert_array_equal(b.box, [[0, 1], [0, 2], [0, 3]])
        np.testing.assert_allclose(b.volume(), 4 / 3 * np.pi * 5e-4 ** 3)


def test_multi_file_glob_natural_order_and_select(tmp_path):
    for _k, fr in enumerate(frames(4)):
        write_dump(tmp_path / f"dump{fr.timestep}.liggghts", [fr])
    files = expand_paths(str(tmp_path / "dump*.liggghts"))
    assert [Path(f).name for f in files] == ["dump0.liggghts", "dump100.liggghts",
                                             "dump200.liggghts", "dump300.liggghts"]
    got = list(iter_frames(str(tmp_path / "dump*.liggghts"), select=lambda s: s >= 200))
    assert [f.timestep for f in got] == [200, 300]


def test_empty_frame(tmp_path):
    p = tmp_path / "d"
    write_dump(p, [make_frame(np.empty((0, 3)), np.empty((0, 3)), 5e-4, 7)])
    (f,) = iter_dump(p)
    assert len(f) == 0 and f.timestep == 7


GOOD = frames(1, 3)[0]


def _text(fr):
    import io
    s = io.StringIO()
    s.write(f"ITEM: TIMESTEP\n{fr.timestep}\nITEM: NUMBER OF ATOMS\n{len(fr)}\n"
            "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS " + " ".join(fr.columns) + "\n")
    np.savetxt(s, fr.data, fmt="%.6g")
    return s.getvalue()


# (transformation of a good 3-particle frame, line number in the message, fragment)
BROKEN = [
    (lambda t: t.replace("ITEM: TIMESTEP\n0", "ITEM: TIMESTEP\nabc"), 2, "timestep"),
    (lambda t: t.replace("NUMBER OF ATOMS\n3", "NUMBER OF ATOMS\n5"), 12, "truncated"),
    (lambda t: "junk\n" + t, 1, "ITEM: TIMESTEP"),
    (lambda t: t.replace("ITEM: ATOMS", "ITEM: ATOMZ"), 9, "ITEM: ATOMS"),
    (lambda t: t.rsplit("\n", 2)[0] + "\n1 1 0.5 0.5 x 0 0 0 0.0005 1e-6\n", 12, "cannot parse"),
    (lambda t: t.rsplit("\n", 2)[0] + "\n1 1 0.5 0.5\n", 12, "cannot parse"),
]


@pytest.mark.parametrize("edit,line,fragment", BROKEN)
def test_malformed_dump_names_the_line(tmp_path, edit, line, fragment):
    p = tmp_path / "bad.dump"
    p.write_text(edit(_text(GOOD)))
    with pytest.raises(DumpFormatError) as exc:
        list(iter_dump(p, strict=True))
    assert str(exc.value).startswith(f"{p}:{line}:"), str(exc.value)
    assert fragment in str(exc.value)


def test_truncated_last_frame_is_dropped_with_a_warning(tmp_path):
    p = tmp_path / "running.dump"
    write_dump(p, frames(3))
    text = p.read_text()
    p.write_text(text[: len(text) - 200])          # the simulation is still writing frame 3
    with pytest.warns(UserWarning, match="truncated"):
        got = list(iter_dump(p))
    assert [f.timestep for f in got] == [0, 100]


def test_vtk_round_trip(tmp_path):
    src = frames(2, 20)
    for fr in src:
        write_vtk(tmp_path / f"particles_{fr.timestep}.vtk", fr)
    got = list(iter_frames(str(tmp_path / "particles_*.vtk"), dt=0.5))
    assert [f.timestep for f in got] == [0, 100]
    for a, b in zip(src, got):
        np.testing.assert_allclose(b.positions(), a.positions(), rtol=1e-6)
        for c in ("id", "vx", "radius", "mass"):
            np.testing.assert_allclose(b[c], a[c], rtol=1e-6)


def test_vtu_binary_vectors_round_trip(tmp_path):
    """write_vtk(binary, vectors): vx vy vz -> one vector v (what ParaView glyphs by), id and
    type integers, exact float64 values; iter_vtk splits the vector back into vx vy vz."""
    import meshio

    src = frames(2, 20)
    for fr in src:
        write_vtk(tmp_path / f"particles_{fr.timestep}.vtu", fr, binary=True, vectors=True)
    m = meshio.read(tmp_path / "particles_100.vtu")
    assert m.point_data["v"].shape == (21, 3) and "vx" not in m.point_data
    assert m.point_data["id"].dtype.kind == "i"
    got = list(iter_frames(str(tmp_path / "particles_*.vtu")))
    assert [f.timestep for f in got] == [0, 100]
    for a, b in zip(src, got):
        np.testing.assert_array_equal(b.positions(), a.positions())
        for c in ("id", "type", "vx", "vy", "vz", "radius"):
            np.testing.assert_array_equal(b[c], a[c])


LIGGGHTS_IN = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region domain block 0 0.02 0 0.02 0 0.04 units box
create_box 1 domain
neighbor 0.0005 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz tangential history
pair_coeff * *
timestep 2.5e-5
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix wz all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.0005
fix pdd1 all particledistribution/discrete 32452843 1 pts1 1.0
region bc block 0.001 0.019 0.001 0.019 0.005 0.035 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd1 vel constant 0. 0. -0.1 &
    insert_every once overlapcheck yes all_in yes particles_in_region 300 region bc
fix integr all nve/sphere
run 1
dump d1 all custom 100 dump.test id type x y z vx vy vz radius mass
run 400
"""


@pytest.mark.skipif(shutil.which("liggghts") is None, reason="liggghts not installed")
def test_real_liggghts_dump(tmp_path):
    (tmp_path / "in.test").write_text(LIGGGHTS_IN)
    # '-screen none' crashes LIGGGHTS when a fix insert/* exists: send the screen to a file
    r = subprocess.run(["liggghts", "-in", "in.test", "-log", "log.test", "-screen", "screen.txt"],
                       cwd=tmp_path, timeout=60, capture_output=True)
    assert r.returncode == 0, (tmp_path / "screen.txt").read_text()[-2000:]
    got = list(iter_dump(tmp_path / "dump.test", dt=2.5e-5))
    assert len(got) >= 4 and all(len(f) == 300 for f in got)
    f = got[-1]
    assert f.columns == ["id", "type", "x", "y", "z", "vx", "vy", "vz", "radius", "mass"]
    assert sorted(f["id"].astype(int)) == list(range(1, 301))
    np.testing.assert_allclose(f.radius(), 5e-4)
    np.testing.assert_allclose(f.mass(), 2500 * np.pi / 6 * 1e-9, rtol=1e-3)
    assert np.all((f["x"] > 0) & (f["x"] < 0.02) & (f["z"] > 0) & (f["z"] < 0.04))
    # the particles fall: mean vertical velocity becomes more negative with time
    assert np.mean(got[-1]["vz"]) < np.mean(got[0]["vz"]) < 0
    # round trip of the real dump through the writer
    write_dump(tmp_path / "copy.dump", got, precision=17)
    again = list(iter_dump(tmp_path / "copy.dump"))
    for a, b in zip(got, again):
        np.testing.assert_array_equal(a.data, b.data)


def test_mass_from_a_given_density_wins_over_the_mass_column():
    """Under added mass the mass column is the apparent mass: a given density gives the solid
    mass rho_p V_p; without one the column is what there is."""
    fr = make_frame(np.zeros((2, 3)), np.zeros((2, 3)), 5e-4)
    fr.data[:, fr.columns.index("mass")] = 2.31e-6
    np.testing.assert_allclose(fr.mass(2500.0), 2500.0 * np.pi / 6 * 1e-9)
    np.testing.assert_allclose(fr.mass(), 2.31e-6)


def test_of_types_keeps_the_flowing_beads():
    fr = make_frame(np.arange(12.0).reshape(4, 3), np.zeros((4, 3)), 5e-4, box=[[0, 1]] * 3)
    fr.data[[1, 3], fr.columns.index("type")] = 2
    beads = fr.of_types((1,))
    assert len(beads) == 2 and np.all(beads["type"] == 1)
    np.testing.assert_array_equal(beads["x"], [0.0, 6.0])
    assert beads.timestep == fr.timestep and beads.box is fr.box
    assert len(fr.of_types((1, 2))) == 4 and fr.of_types(None) is fr
    assert len(fr.of_types((3,))) == 0
    from cfddem.dump import Frame
    notype = Frame(0, ["x", "y", "z"], np.zeros((3, 3)))
    assert len(notype.of_types((1,))) == 3
