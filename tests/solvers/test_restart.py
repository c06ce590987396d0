"""A coupled run killed with SIGKILL at a chosen step and restarted with
`Allrun -restart` ends exactly where an uninterrupted run ends: bit-identical
serial, and on 2 ranks too (measured: identical; the bound asserted there is
1e-12 relative in case reductions reorder). A checkpoint cut off while
writing (no completion marker) is skipped for the previous one.

The run kills itself: the test's function object killAtStep (tests/solvers/apps)
sends SIGKILL on every rank once the chosen step is complete, so the cut is at a
seeded, reproducible step and no polling of the log races the solver."""
from __future__ import annotations

import random

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem.foamcase import copy_case, run, set_entry

END, STEPS, EVERY, DT = 0.02, 200, 20, 1e-4   # 200 coupling steps, a checkpoint every 20
SEED = 20261217


def prepare(tmp_path, name):
    case = copy_case("smokeBox", tmp_path / name)
    set_entry(case, "system/controlDict", "endTime", END)
    set_entry(case, "system/controlDict", "writeInterval", EVERY)
    set_entry(case, "system/controlDict", "writePrecision", 17)
    return case


def run_and_kill(case, args, at_step):
    """Run Allrun with the solver set to SIGKILL itself after time step at_step."""
    control = case / "system/controlDict"
    plain = control.read_text()
    control.write_text(plain + "\nfunctions { kill { type killAtStep; libs (\"libkillAtStep.so\"); "
                       f"step {at_step}; }} }}\n")
    proc = run(["./Allrun", *args], cwd=case, check=False)
    control.write_text(plain)
    return proc


def final_state(case):
    dump = (case / f"dem/out/dump.{int(round(END / 2e-6))}.liggghts").read_text().splitlines()
    start = next(i for i, ln in enumerate(dump) if ln.startswith("ITEM: ATOMS")) + 1
    atoms = np.array([[float(v) for v in ln.split()] for ln in dump[start:]])
    atoms = atoms[np.argsort(atoms[:, 0])]
    U = np.asarray(FoamFieldFile(case / f"{END:g}/U").internal_field, float)
    return atoms, U


@pytest.mark.parametrize("ranks", [1, 2])
def test_kill_and_restart_matches_uninterrupted(tmp_path, ranks):
    par = ["parallel"] if ranks > 1 else []
    ref = prepare(tmp_path, "ref")
    run(["./Allrun", *par], cwd=ref)

    case = prepare(tmp_path, "killed")
    # a seeded step between the third checkpoint and the end, not on a checkpoint
    at = random.Random(SEED + ranks).choice(
        [s for s in range(2 * EVERY + 5, STEPS - 10) if s % EVERY])
    proc = run_and_kill(case, par, at)
    log = (case / "log.vansDemFoam").read_text()
    assert proc.returncode != 0 and "End\n" not in log, "the run was not killed"
    assert log.count("\nTime = ") == at, "killed at another step than the chosen one"
    done = sorted(float(p.stem) for p in (case / "dem/restart").glob("*.complete"))
    assert done == [pytest.approx(k * EVERY * DT) for k in range(1, at // EVERY + 1)]
    # the checkpoint being written when killed would have no marker: make
    # the newest one look cut off, too, to exercise the fallback
    markers = sorted((case / "dem/restart").glob("*.complete"), key=lambda p: float(p.stem))
    assert len(markers) >= 2, "fewer than two checkpoints before the kill"
    markers[-1].unlink()
    out = run(["./Allrun", "-restart", *par], cwd=case).stdout
    restart_from = float(out.split("t = ")[1].split()[0])
    assert restart_from == float(markers[-2].stem)

    a_ref, u_ref = final_state(ref)
    a, u = final_state(case)
    assert a.shape == a_ref.shape
    d_atoms = np.max(np.abs(a - a_ref))
    d_u = np.max(np.abs(u - u_ref))
    print(f"np{ranks}: killed at step {at}, restarted from t = {restart_from}: "
          f"max |diff| particles {d_atoms:.3e}, U {d_u:.3e}")
    if ranks == 1:
        assert d_atoms == 0 and d_u == 0
    else:
        assert d_atoms <= 1e-12 * np.max(np.abs(a_ref)) and d_u <= 1e-12 * np.max(np.abs(u_ref)) + 1e-300


def test_start_from_an_incomplete_time_is_refused(tmp_path):
    case = prepare(tmp_path, "cut")
    set_entry(case, "system/controlDict", "endTime", 0.002)
    run(["./Allrun"], cwd=case)
    (case / "dem/restart/0.002.complete").unlink()
    set_entry(case, "system/controlDict", "startFrom", "latestTime")
    proc = run(["vansDemFoam"], cwd=case, check=False)
    assert proc.returncode != 0
    assert "no complete DEM checkpoint" in proc.stdout + proc.stderr
