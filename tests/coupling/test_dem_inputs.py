"""Inputs a user brings to the DEM side (coupling/demEngine), on copies of the fluidized bed
(cases/verification/fluidizedBed), run for two coupling steps with the real solver:
- dem/positionsFile: the particles of a text file (x y z d [u v w]) are the run's particles,
  in the first dump with their positions, diameters, velocities and positionsDensity, on 1 and
  2 ranks, inserted without a log line per particle; a bad row is an error naming the file and
  its line;
- dem/variables that are words or quoted strings reach the input as LIGGGHTS string variables
  (a file name); a value that is neither one number nor one word is an error naming the key;
- a Young's modulus below LIGGGHTS' 5e6 Pa in dem/variables runs (libcoupling gives
  'soft_particles yes'); one typed in the input stops with a message that says where to put it."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cfddem import diagnostics
from cfddem.foamcase import copy_case, remove_entry, run, set_entry

CP = "constant/couplingProperties"
RHO = 2600.0


def bed_case(tmp_path):
    case = copy_case("verification/fluidizedBed", tmp_path)
    (case / "dem/out").mkdir(parents=True, exist_ok=True)
    set_entry(case, "system/controlDict", "endTime", 2e-4)
    set_entry(case, "system/controlDict", "writeInterval", 2e-4)
    run(["blockMesh"], cwd=case)
    return case


def solve(case, ranks=1, check=True):
    if ranks == 1:
        return run(["vansDemFoam"], cwd=case, check=check, timeout=300)
    run(["decomposePar", "-force"], cwd=case)
    return run(["mpirun", "-np", str(ranks), "vansDemFoam", "-parallel"], cwd=case,
               check=check, timeout=300)


def positions():
    """Rows x y z d u v w: 4 x 4 columns, 6 layers, three diameters, some moving."""
    rows = []
    for k in range(6):
        for j in range(4):
            for i in range(4):
                n = len(rows)
                d = (0.8e-3, 1.0e-3, 1.2e-3)[n % 3]
                rows.append((1.5e-3 + 2.3e-3 * i, 1.5e-3 + 2.3e-3 * j, 2e-3 + 2.5e-3 * k, d,
                             0.01 * (n % 2), -0.02 * (n % 5 == 0), 0.0))
    return np.array(rows)


def write_positions(case, rows, velocities=True):
    lines = ["# x y z d u v w [m, m/s]", ""]
    for r in rows:
        cols = r if velocities else r[:4]
        lines.append(" ".join(f"{c:.17g}" for c in cols) + "  // a particle")
    (case / "constant/particlePositions").write_text("\n".join(lines) + "\n")


def first_dump(case):
    f = case / "dem/out/dump.0.liggghts"
    lines = f.read_text().splitlines()
    n = int(lines[3])
    cols = lines[8].split()[2:]
    data = np.array([[float(v) for v in ln.split()] for ln in lines[9:9 + n]])
    return n, dict(zip(cols, data.T))


@pytest.mark.parametrize("ranks", [1, 2], ids=["serial", "2ranks"])
def test_positions_file_gives_the_particles(tmp_path, ranks):
    case = bed_case(tmp_path)
    rows = positions()
    write_positions(case, rows)
    set_entry(case, CP, "dem/positionsFile", '"constant/particlePositions"')
    set_entry(case, CP, "dem/positionsDensity", RHO)
    set_entry(case, CP, "dem/variables/dumpEvery", 10)
    proc = solve(case, ranks)
    assert f"DEM: {len(rows)} particles from" in proc.stdout
    assert "the input created itself" not in proc.stdout

    n, d = first_dump(case)
    assert n == len(rows)                           # the lattice's 2,025 are not there
    order = np.argsort(d["id"])
    close = dict(rtol=1e-5, atol=0)                 # the dump prints 6 significant digits
    for k, col in enumerate(["x", "y", "z"]):
        assert np.allclose(d[col][order], rows[:, k], **close), col
    assert np.allclose(2 * d["radius"][order], rows[:, 3], **close)
    for k, col in enumerate(["vx", "vy", "vz"]):
        assert np.allclose(d[col][order], rows[:, 4 + k], **close), col
    mass = RHO * math.pi / 6 * rows[:, 3] ** 3
    assert np.allclose(d["mass"][order], mass, **close)

    screen = (case / "log.liggghts").read_text(errors="replace")
    assert not re.search(r"Created \d+ atoms", screen)  # no create_atoms, no line per particle
    assert screen.count("Reading data file") == 1
    assert len(screen.splitlines()) < len(rows)


def test_positions_beside_the_inputs_own_particles(tmp_path):
    """An input that creates particles whatever nPositions says keeps them, and the log says so."""
    case = bed_case(tmp_path)
    inp = case / "dem/in.liggghts"
    text = inp.read_text()
    assert '"${restart} == 0 && ${nPositions} == 0"' in text
    inp.write_text(text.replace('"${restart} == 0 && ${nPositions} == 0"', '"${restart} == 0"'))
    rows = positions()[:10]
    rows[:, 2] += 0.03                              # above the lattice (z < 26.75 mm)
    write_positions(case, rows)
    set_entry(case, CP, "dem/positionsFile", '"constant/particlePositions"')
    set_entry(case, CP, "dem/positionsDensity", RHO)
    proc = solve(case)
    assert "DEM: 10 particles from" in proc.stdout
    assert "DEM: and 2025 the input created itself" in proc.stdout


def test_positions_without_velocities_are_at_rest(tmp_path):
    case = bed_case(tmp_path)
    rows = positions()[:10]
    write_positions(case, rows, velocities=False)
    set_entry(case, CP, "dem/positionsFile", '"constant/particlePositions"')
    set_entry(case, CP, "dem/positionsDensity", RHO)
    set_entry(case, CP, "dem/variables/dumpEvery", 10)
    solve(case)
    n, d = first_dump(case)
    assert n == 10
    assert not np.any(d["vx"]) and not np.any(d["vy"]) and not np.any(d["vz"])


GOOD = "0.005 0.005 0.004 0.001\n"
# id, the file's text (None: no file), edits, expected fragments
BAD = [
    ("three-columns", GOOD + "0.005 0.005 0.008\n", [], ["particlePositions line 2", "3 columns"]),
    ("not-a-number", "# comment\n" + GOOD + "\n0.005 0.005 abc 0.001\n", [],
     ["particlePositions line 4", "'abc' is not a number"]),
    ("negative-diameter", "0.005 0.005 0.004 -0.001\n", [],
     ["particlePositions line 1", "diameter -0.001 must be positive"]),
    ("outside-the-mesh", GOOD + "0.005 0.005 0.5 0.001\n", [],
     ["particlePositions line 2", "outside the fluid mesh's box"]),
    ("empty", "# nothing\n\n", [], ["particlePositions", "holds no particle"]),
    ("missing-file", None, [], ["particlePositions", "cannot be read"]),
    ("no-density", GOOD, [(CP, "dem/positionsDensity", None)], ["positionsDensity", "couplingProperties"]),
    ("zero-density", GOOD, [(CP, "dem/positionsDensity", 0)], ["positionsDensity 0", "must be positive"]),
    ("type-zero", GOOD, [(CP, "dem/positionsType", 0)], ["positionsType 0", "start at 1"]),
]


@pytest.mark.parametrize("row", BAD, ids=[r[0] for r in BAD])
def test_bad_positions_file_is_a_clear_error(tmp_path, row):
    _, text, edits, fragments = row
    case = bed_case(tmp_path)
    if text is not None:
        (case / "constant/particlePositions").write_text(text)
    set_entry(case, CP, "dem/positionsFile", '"constant/particlePositions"')
    set_entry(case, CP, "dem/positionsDensity", RHO)
    for file, entry, value in edits:
        if value is None:
            remove_entry(case, file, entry)
        else:
            set_entry(case, file, entry, value)
    proc = solve(case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and proc.returncode not in (-11, 139, -6, 134), out[-2000:]
    for f in fragments:
        assert f in out, f"missing {f!r} in:\n{out[-2500:]}"


@pytest.mark.parametrize("value,use", [('"dem/out/bedFromWord.txt"', "${bedFile}"),
                                       ("bedFromWord.txt", "dem/out/${bedFile}")],
                         ids=["quoted-path", "word"])
def test_word_variable_reaches_the_input(tmp_path, value, use):
    """The bed-height file named by a dem variable: the file LIGGGHTS writes is that one."""
    case = bed_case(tmp_path)
    inp = case / "dem/in.liggghts"
    text = inp.read_text()
    assert "file dem/out/bed.txt" in text
    inp.write_text(text.replace("file dem/out/bed.txt", f"file {use}"))
    set_entry(case, CP, "dem/variables/bedFile", value)
    set_entry(case, CP, "dem/variables/bedEvery", 10)
    solve(case)
    rows = [ln for ln in (case / "dem/out/bedFromWord.txt").read_text().splitlines()
            if ln and not ln.startswith("#")]
    assert len(rows) == 3                           # steps 0, 10 and 20
    assert not (case / "dem/out/bed.txt").exists()


@pytest.mark.parametrize("value", ["(1 2)", "{ a 1; }", "two words", '"with \\" quote"',
                                   "dem/out/unquoted.txt"],
                         ids=["list", "dictionary", "two-tokens", "quote", "unquoted-path"])
def test_bad_variable_value_names_the_key(tmp_path, value):
    case = bed_case(tmp_path)
    set_entry(case, CP, "dem/variables/bedFile", value)
    proc = solve(case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and proc.returncode not in (-11, 139, -6, 134), out[-2000:]
    assert "dem/variables/bedFile" in out and "couplingProperties" in out, out[-2500:]


def test_soft_modulus_in_the_dictionary_runs(tmp_path):
    case = bed_case(tmp_path)
    set_entry(case, CP, "dem/variables/youngsModulus", 1e6)
    proc = solve(case)
    assert "soft_particles yes" in proc.stdout
    assert set(diagnostics.table(case)["particles"]) == {2025}   # the lattice


def test_soft_modulus_typed_in_the_input_says_where_it_belongs(tmp_path):
    case = bed_case(tmp_path)
    inp = case / "dem/in.liggghts"
    text = inp.read_text()
    assert "peratomtype ${youngsModulus}" in text
    inp.write_text(text.replace("peratomtype ${youngsModulus}", "peratomtype 1e6"))
    proc = solve(case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and proc.returncode not in (-11, 139, -6, 134), out[-2000:]
    for f in ["youngsModulus >= 5e6", "soft_particles", "dem/variables", "couplingProperties"]:
        assert f in out, f"missing {f!r} in:\n{out[-2500:]}"


@pytest.mark.parametrize("wall", ["slip", "noSlip"])
def test_wall_type_is_a_case_choice(tmp_path, wall):
    """fluidizedBed's 0/U: the side walls' type is its top-level wallType."""
    case = bed_case(tmp_path)
    set_entry(case, "0/U", "wallType", wall)
    solve(case)
    written = (case / "0.0002/U").read_text()
    block = written[written.index("walls"):]
    assert re.match(r"walls\s*\{\s*type\s+" + wall + r";", block), block[:200]
