"""cfddem.particlevtk: LIGGGHTS dumps -> VTU files + a .pvd collection whose times are
step x dem/timeStep of the case. The written files are read back with a VTK reader (the
``vtk`` module when installed, else meshio) and the collection's XML with ElementTree: the
particle count, ids, positions, velocity vectors and time of every frame equal the dump's.
Incremental: unchanged dumps are not read again, new/grown/changed/removed ones are."""

from __future__ import annotations

import gzip
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cfddem.dump import Frame, write_dump
from cfddem.particlevtk import convert
from vtkfiles import check_against_dumps as _check
from vtkfiles import read_pvd, read_vtu

DT = 2.5e-5
COLS = "id type x y z vx vy vz radius mass".split()
COUPLING = """FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
mode coupled;
dem
{
    input           "dem/in.liggghts";
    timeStep        %g;           // -> ${dt_dem}
    stepsPerCoupling 40;
    variables { dp 0.001; rhop 2500; }
}
"""


def make_frame(step: int, n: int, seed: int) -> Frame:
    rng = np.random.default_rng(seed)
    data = np.column_stack([np.arange(1, n + 1), rng.integers(1, 3, n), rng.random((n, 3)),
                            rng.normal(size=(n, 3)), np.full(n, 5e-4), np.full(n, 1.3e-6)])
    return Frame(step, COLS, data.reshape(n, len(COLS)), np.array([[0, 1.0]] * 3))


@pytest.fixture
def case(tmp_path):
    c = tmp_path / "myChute"
    (c / "constant").mkdir(parents=True)
    (c / "dem/out").mkdir(parents=True)
    (c / "constant/couplingProperties").write_text(COUPLING % DT)
    return c


def dump(case: Path, step: int, n: int, seed: int = 0) -> Path:
    path = case / f"dem/out/dump.{step}.liggghts"
    write_dump(path, [make_frame(step, n, seed)])
    return path


def check_against_dumps(case: Path) -> list[tuple[float, Path]]:
    return _check(case, DT)


def mtimes(case: Path) -> dict[str, int]:
    return {p.name: p.stat().st_mtime_ns for p in (case / "dem/out/vtk").glob("*.vtu")}


def test_frames_times_and_counts_match_the_dumps(case):
    dump(case, 0, 0)                    # the chute's first dump: no bead inserted yet
    dump(case, 400, 7, 1)
    dump(case, 800, 12, 2)
    s = convert(case)
    assert (s.converted_frames, s.converted_files, s.unchanged) == (3, 3, 0)
    coll = check_against_dumps(case)
    assert [t for t, _ in coll] == pytest.approx([0.0, 0.01, 0.02])
    assert (case / "myChute.foam").is_file() and (case / "myChute.foam").stat().st_size == 0


def test_incremental_new_changed_and_removed_dumps(case):
    for k in range(3):
        dump(case, 400 * k, 5 + k, k)
    convert(case)
    before = mtimes(case)

    s = convert(case)                   # nothing new: nothing read or written
    assert (s.converted_frames, s.unchanged) == (0, 3)
    assert mtimes(case) == before

    dump(case, 1200, 9, 9)              # a new dump
    s = convert(case)
    assert (s.converted_frames, s.unchanged) == (1, 3)
    after = mtimes(case)
    assert {k: after[k] for k in before} == before
    check_against_dumps(case)

    path = dump(case, 400, 11, 42)      # rewritten (a rerun without Allclean)
    os.utime(path, ns=(path.stat().st_atime_ns, path.stat().st_mtime_ns + 10**9))
    s = convert(case)
    assert s.converted_frames == 1
    assert read_vtu(case / "dem/out/vtk/particles_400.vtu")[0] == 11
    check_against_dumps(case)

    (case / "dem/out/dump.800.liggghts").unlink()       # removed
    s = convert(case)
    assert s.removed_frames == 1 and not (case / "dem/out/vtk/particles_800.vtu").exists()
    assert len(check_against_dumps(case)) == 3

    for f in (case / "dem/out").glob("dump*"):           # all gone: so is the collection
        f.unlink()
    convert(case)
    assert not (case / "dem/out/particles.pvd").exists()
    assert not (case / "dem/out/vtk").exists()


def test_growing_multiframe_file_and_a_frame_being_written(case):
    """One file of many frames (gzip too): appended frames are the only ones converted; a
    truncated last frame (the run is writing it) is left for the next call."""
    path = case / "dem/out/dump.all.liggghts"
    write_dump(path, [make_frame(100 * k, 4 + k, k) for k in range(5)])
    full = path.read_bytes()
    three = full.index(b"ITEM: TIMESTEP\n300\n")
    path.write_bytes(full[:full.index(b"\n", three + 200) + 1])    # 3 frames + part of one
    s = convert(case)
    assert (s.converted_frames, s.incomplete) == (3, 1)
    assert len(read_pvd(case / "dem/out/particles.pvd")) == 3
    with open(path, "ab") as f:         # the run goes on: the rest of it and a fifth frame
        f.write(full[path.stat().st_size:])
    s = convert(case)
    assert (s.converted_frames, s.incomplete) == (2, 0)
    with gzip.open(case / "dem/out/dump.extra.liggghts.gz", "wt") as g:
        tmp = case / "x.liggghts"
        write_dump(tmp, [make_frame(900, 3, 7)])
        g.write(tmp.read_text())
        tmp.unlink()
    assert convert(case).converted_frames == 1
    assert len(check_against_dumps(case)) == 6


def test_command_line(case):
    cmd = [sys.executable, "-m", "cfddem.particlevtk", "--case", str(case)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert "no particle dumps" in p.stdout and (case / "myChute.foam").exists()
    assert not (case / "dem/out/vtk").exists()
    dump(case, 40, 3)
    p = subprocess.run(cmd + ["--dt", "1e-3"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert "1 frame(s) converted" in p.stdout and "dem/out/particles.pvd" in p.stdout
    assert read_pvd(case / "dem/out/particles.pvd")[0][0] == pytest.approx(0.04)
    (case / "constant/couplingProperties").unlink()
    p = subprocess.run(cmd + ["--force"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 1 and "--dt" in p.stderr
