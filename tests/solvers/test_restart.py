"""A coupled run killed with SIGKILL at a random step and restarted with
`Allrun -restart` ends exactly where an uninterrupted run ends: bit-identical
serial, and on 2 ranks too (measured: identical; the bound asserted there is
1e-12 relative in case reductions reorder). A checkpoint cut off while
writing (no completion marker) is skipped for the previous one."""
from __future__ import annotations

import random
import signal
import subprocess
import time

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem.foamcase import copy_case, kill_tree, project_env, run, set_entry

END, STEPS, EVERY = 0.02, 200, 20      # 200 coupling steps, a checkpoint every 20


def prepare(tmp_path, name):
    case = copy_case("smokeBox", tmp_path / name)
    set_entry(case, "system/controlDict", "endTime", END)
    set_entry(case, "system/controlDict", "writeInterval", EVERY)
    set_entry(case, "system/controlDict", "writePrecision", 17)
    return case


def run_and_kill(case, args, at_step):
    """Start Allrun, SIGKILL its process group once the solver logged at_step steps."""
    proc = subprocess.Popen(["./Allrun", *args], cwd=case, env=project_env(),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    log = case / "log.vansDemFoam"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if log.is_file() and log.read_text(errors="replace").count("\nTime = ") >= at_step:
            kill_tree(proc.pid)
            break
        time.sleep(0.005)
    proc.wait()
    return proc.returncode


def final_state(case):
    dump = (case / f"dem/out/dump.{int(round(END / 2e-6))}.liggghts").read_text().splitlines()
    start = next(i for i, l in enumerate(dump) if l.startswith("ITEM: ATOMS")) + 1
    atoms = np.array([[float(v) for v in l.split()] for l in dump[start:]])
    atoms = atoms[np.argsort(atoms[:, 0])]
    U = np.asarray(FoamFieldFile(case / f"{END:g}/U").internal_field, float)
    return atoms, U


@pytest.mark.parametrize("ranks", [1, 2])
def test_kill_and_restart_matches_uninterrupted(tmp_path, ranks):
    par = ["parallel"] if ranks > 1 else []
    ref = prepare(tmp_path, "ref")
    run(["./Allrun", *par], cwd=ref)

    case = prepare(tmp_path, "killed")
    # leave the run time to be killed before its end (the log arrives in buffered chunks)
    at = random.Random().randint(2 * EVERY + 5, STEPS - 60)
    rc = run_and_kill(case, par, at)
    assert rc == -signal.SIGKILL, f"the run was not killed (exit {rc}); raise STEPS"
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
