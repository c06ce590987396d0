"""libcoupling's diagnostics files (postProcessing/coupling/<startTime>/coupling.dat and
timing.json, read by cfddem.diagnostics) against the run that wrote them:

- one row per coupling step, its numbers those of the log's human line, the timing summary
  that of the log's, serial and on 2 ranks (counts and forces are global: summed once over
  the ranks); a continued run writes a folder of its own start time and the joined table has
  every coupling step once;
- the exchanged force is physics, not bookkeeping: a 1 mm glass sphere settling in water
  (formulation B: drag + buoyancy) at 0.15 s has nearly reached its terminal velocity, so the
  fluid's force on it is its weight less the m a still left, a from its own velocity record
  (dem/out/particle.txt), serial and on 2 ranks with the sphere held by the other rank (its
  force travels back and must be counted once)."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cfddem import diagnostics
from cfddem.foamcase import copy_case, run, set_entries, set_entry

_NUM = r"([-+0-9.eE]+)"
COUPLING_LINE = re.compile(
    r"^Coupling: particles (\d+) of DEM atoms (\d+) \(misfits routed (\d+), kernels rebuilt "
    r"(\d+)\), volume error " + _NUM + r", momentum error " + _NUM + r", exchanged force \("
    + _NUM + " " + _NUM + " " + _NUM + r"\) N, floored cells (\d+)", re.M)


def log_steps(log: str) -> np.ndarray:
    return np.array([[float(x) for x in m] for m in COUPLING_LINE.findall(log)])


@pytest.mark.parametrize("ranks", [1, 2])
def test_table_is_the_log_and_a_restart_appends(tmp_path, ranks):
    case = copy_case("smokeBox", tmp_path)
    par = ["parallel"] if ranks > 1 else []
    run(["./Allrun"] + par, cwd=case)
    log = (case / "log.vansDemFoam").read_text()
    steps = log_steps(log)
    t = diagnostics.table(case)
    n = len(re.findall(r"^Time = ", log, re.M))   # one CFD step per coupling step here
    assert len(t["time"]) == len(steps) == n == 10
    assert t["time"] == pytest.approx(1e-4 * np.arange(1, 11), rel=1e-9)
    assert list(t["particles"]) == list(steps[:, 0])
    assert list(t["demAtoms"]) == list(steps[:, 1])
    assert list(t["misfits"]) == list(steps[:, 2])
    assert list(t["reused"]) == list(steps[:, 0] - steps[:, 3])
    for k, col in enumerate(("Fx", "Fy", "Fz")):
        assert t[col] == pytest.approx(steps[:, 6 + k], rel=1e-9, abs=1e-30)
    assert max(t["momentumError"]) < 1e-12          # the fluid loses what the beads gain
    assert t["demAtoms"][-1] == 300 and t["particles"][-1] == 300
    assert np.all(t["epsMin"][1:] < 1) and np.all(t["epsMax"] <= 1)
    assert np.all(t["DEM"] > 0) and np.all(t["fluid"] > 0)

    timing = diagnostics.timing(case)
    assert timing["ranks"] == ranks and timing["couplingSteps"] == 10
    m = re.search(r"Timing summary \(wall " + _NUM + r" s\):\n\s*DEM: " + _NUM, log)
    assert timing["wallTime"] == pytest.approx(float(m.group(1)), rel=1e-9)
    assert timing["stages"]["DEM"]["seconds"] == pytest.approx(float(m.group(2)), rel=1e-9)
    # the slowest rank's total DEM time is at least rank 0's; serial, the rows sum to it
    slowest = timing["stages"]["DEM"]["slowestRank"]
    assert slowest >= timing["stages"]["DEM"]["seconds"]
    if ranks == 1:
        assert sum(t["DEM"]) == pytest.approx(slowest, rel=1e-6)

    # continued to twice the end time: a folder of its own, every step once
    set_entry(case, "system/controlDict", "endTime", 0.002)
    run(["./Allrun", "-restart"] + par, cwd=case)
    assert (case / "postProcessing/coupling/0.001/coupling.dat").is_file()
    t2 = diagnostics.table(case)
    assert t2["time"] == pytest.approx(1e-4 * np.arange(1, 21), rel=1e-9)
    assert diagnostics.timing(case)["startTime"] == pytest.approx(0.001)


def test_one_row_per_coupling_interval_of_several_cfd_steps(tmp_path):
    """Two CFD steps per coupling interval: a row per interval, its fluid time both steps'."""
    case = copy_case("smokeBox", tmp_path)
    set_entry(case, "system/controlDict", "deltaT", 5e-5)
    set_entry(case, "system/controlDict", "writeInterval", 10)
    run(["./Allrun"], cwd=case)
    log = (case / "log.vansDemFoam").read_text()
    t = diagnostics.table(case)
    assert len(re.findall(r"^Time = ", log, re.M)) == 20
    assert len(t["time"]) == len(log_steps(log)) == 10
    # the coupling steps are the first CFD step of each interval
    assert t["time"] == pytest.approx(5e-5 + 1e-4 * np.arange(10), rel=1e-9)
    timing = diagnostics.timing(case)
    assert sum(t["fluid"]) == pytest.approx(timing["stages"]["fluid"]["seconds"], rel=1e-6)


def test_a_clean_stop_writes_the_summary(tmp_path):
    """stopAt writeNow (what a user sets to stop a run cleanly): the run ends after its first
    step, with that step's row, the checkpoint of that time and the timing summary."""
    case = copy_case("smokeBox", tmp_path)
    set_entry(case, "system/controlDict", "stopAt", "writeNow")
    run(["./Allrun"], cwd=case)
    t = diagnostics.table(case)
    assert t["time"] == pytest.approx([1e-4])
    timing = diagnostics.timing(case)
    assert timing["couplingSteps"] == 1 and timing["endTime"] == pytest.approx(1e-4)
    assert (case / "0.0001").is_dir()


# ranks, DEM processor grid (None: aligned with OpenFOAM's; "2 1 1": the sphere is held by
# the rank whose cells it is not in, so every step it is routed and its force sent back)
@pytest.mark.parametrize("ranks,grid", [(1, None), (2, "2 1 1")])
def test_exchanged_force_balances_the_settling_sphere(tmp_path, ranks, grid):
    d, rho_p, rho_f, nu, g = 1e-3, 2500.0, 1000.0, 1e-6, 9.81
    case = copy_case("verification/settlingSphere", tmp_path)
    if grid:
        dem = case / "dem/in.liggghts"
        dem.write_text(dem.read_text().replace("${procs_x} ${procs_y} ${procs_z}", grid))
    cp = "constant/couplingProperties"
    set_entries(case, cp, {"dem/variables/dp": d, "dem/variables/rhop": rho_p,
                           "dem/timeStep": 1e-5, "dem/stepsPerCoupling": 20})
    set_entries(case, "constant/transportProperties", {"rho": rho_f, "nu": nu})
    set_entries(case, "system/blockMeshDict", {"H": 0.04})
    set_entries(case, "system/controlDict", {"endTime": 0.15, "deltaT": 2e-4,
                                             "writeInterval": 0.15})
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case)

    t = diagnostics.table(case)
    assert len(t["time"]) == 750 and set(t["particles"][1:]) == {1}
    if grid:
        assert t["misfits"][-1] == 1, "the sphere was not held by the other rank"
    m = rho_p * math.pi / 6 * d**3
    # the last row's force acts over the last interval, from the state at its start
    t_force = t["time"][-1] - 2e-4
    data = np.loadtxt(case / "dem/out/particle.txt")     # t, vz, z every 100 DEM steps
    fit = np.polyfit(data[-5:, 0], data[-5:, 1], 2)
    a = np.polyval(np.polyder(fit), t_force)               # dvz/dt, about -1e-3 m/s2
    expected = m * (g + a)                                 # m a = F - m g along z
    print(f"np{ranks}: Fz {t['Fz'][-1]:.7e} N, m(g + a) {expected:.7e} N, m g {m * g:.7e} N, "
          f"a {a:.2e} m/s2")
    assert abs(a) < 1e-3 * g, "not near its terminal velocity"
    assert abs(t["Fx"][-1]) < 1e-12 * m * g and abs(t["Fy"][-1]) < 1e-12 * m * g
    # Without a the balance would be off by 1e-4; with it the residual measured 2e-7 (the
    # finite difference of a): regression check at 10x the measured residual
    assert t["Fz"][-1] == pytest.approx(expected, rel=2e-6)
