"""The job scripts on a real single-node SLURM (tests/slurmcluster.py: Debian's munged,
slurmctld and slurmd started in a temporary folder, a node of 2 CPUs), submitted as a user
would: from another folder, on tiny presets. Each chute script runs its case on 2 ranks
started by srun in a run folder of its own and keeps its log there; a chute job cut by its
time limit writes a checkpoint at the signal, resubmits itself and the continuation finishes
the run; the bridging script counts the sweep and submits exactly that array, then collects.
The daemons are stopped at the end, whatever happened."""
from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from cfddem.foamcase import PROJECT, project_env
from slurmcluster import SlurmCluster, missing_programs

pytestmark = pytest.mark.slow

TINY_END = 0.1      # s: the small preset's chute to 0.1 s (about 40 s on 2 ranks)
# s: long enough that the run cannot end before the signal (30-90 s after the start) on a fast,
# idle machine (with the neighbour skin of 0.5 d_p, 3.2 s took 64 s on the quiet machine: the
# signal came after the end)
CUT_END = 8.0
CUT_WRITE = 0.1     # s: the cut run's write interval


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    missing = missing_programs()
    if missing:
        pytest.skip(f"SLURM is not installed here (no {', '.join(missing)}): bin/setup installs "
                    "slurmctld slurmd slurm-client munge")
    if os.geteuid() != 0:
        pytest.skip("slurmd and munged of the test cluster must run as root")
    c = SlurmCluster(tmp_path_factory.mktemp("slurm"), cpus=2)
    try:
        up = c.start()
        print(f"\nSLURM: node up {up:.2f} s after the daemons started")
        yield c
    finally:
        print(f"\nSLURM: daemons stopped in {c.stop():.1f} s")


def _preset(name: str, dest: Path, end: float, write: float) -> Path:
    """presets/small of a chute case with another end time and write interval."""
    text = (PROJECT / "cases" / name / "presets/small").read_text()
    text, n = re.subn(r"endTime\s+[^;]+;", f"endTime {end:g};", text)
    assert n == 1
    text, n = re.subn(r"writeInterval\s+[^;]+;", f"writeInterval {write:g};", text)
    assert n == 1
    dest.write_text(text)
    return dest


def _log(run: Path, job: int) -> str:
    path = run / f"log.slurm-{job}"
    assert path.is_file(), f"the job's log {path} is missing: {sorted(os.listdir(run))}"
    return path.read_text(errors="replace")


def _chute_job(cluster, name: str, tmp: Path, subdomains: int | None = None
               ) -> tuple[int, Path, Path, float]:
    """The case's own slurm.sh on 2 tasks, submitted from an empty folder (the tiny preset
    decomposed into ``subdomains`` where given): job id, run folder, the folder sbatch ran in,
    wall seconds."""
    elsewhere = tmp / "elsewhere"
    elsewhere.mkdir()
    preset = _preset(name, tmp / "tiny", TINY_END, TINY_END / 2)
    if subdomains:
        preset.write_text(preset.read_text() + '"system/decomposeParDict" { numberOfSubdomains '
                          f'{subdomains}; coeffs {{ n (1 1 {subdomains}); }} }}\n')
    run = tmp / "run"
    t0 = time.monotonic()
    job = cluster.sbatch(["--ntasks=2", "--time=15", str(PROJECT / "cases" / name / "slurm.sh"),
                          str(preset), "--run-dir", str(run)], elsewhere, project_env())
    rec = cluster.wait(job, timeout=420)
    wall = time.monotonic() - t0
    out = elsewhere / f"{name}-{job}.out"
    assert rec["JobState"] == "COMPLETED" and rec["ExitCode"] == "0:0", \
        f"{name}: job {job} {rec['JobState']} {rec['ExitCode']}:\n" + \
        (out.read_text(errors="replace")[-3000:] if out.exists() else "(no output file)")
    print(f"{name}: tiny job {wall:.1f} s from sbatch to its end")
    return job, run, elsewhere, wall


@pytest.fixture(scope="module")
def dry_job(cluster, tmp_path_factory):
    return _chute_job(cluster, "chuteDry", tmp_path_factory.mktemp("chuteDry"))


def _check_chute_run(name: str, job: int, run: Path, elsewhere: Path) -> None:
    log = _log(run, job)       # written before the run's fresh-start clean-up, and kept
    assert f"job {job} segment 1" in log and "the run is complete" in log, log[-2000:]
    assert "decomposes into" not in log
    assert (elsewhere / f"{name}-{job}.out").is_file()       # SLURM's own output file
    solver = (run / "log.vansDemFoam").read_text(errors="replace")
    assert "launcher: srun --mpi=pmix -n 2 vansDemFoam -parallel" in solver
    assert re.search(r"^nProcs\s*:\s*2$", solver, re.M) and "\nEnd" in solver
    assert (run / f"{TINY_END:g}").is_dir() and (run / f"dem/restart/{TINY_END:g}.complete").is_file()
    assert (run / "post/profiles.csv").is_file()            # the case's post-processing ran
    assert not list(elsewhere.glob("log.*")) and len(list(elsewhere.iterdir())) == 1


def test_chute_dry_job(dry_job):
    job, run, elsewhere, _ = dry_job
    _check_chute_run("chuteDry", job, run, elsewhere)


def test_chute_slurry_job_on_fewer_tasks_than_the_preset(cluster, tmp_path):
    """A preset of 4 subdomains submitted with --ntasks=2 runs on the job's 2 tasks (it was
    refused, when ./Allrun could run a preset only on its own count)."""
    job, run, elsewhere, _ = _chute_job(cluster, "chuteSlurry", tmp_path, subdomains=4)
    _check_chute_run("chuteSlurry", job, run, elsewhere)
    assert "2 rank(s) (the preset's decomposition: 4)" in _log(run, job)
    assert sorted(p.name for p in run.glob("processor*")) == ["processor0", "processor1"]


def test_an_unknown_preset_is_named(cluster, tmp_path):
    """A preset that is neither in the case's presets/ nor a file: the job fails at once,
    naming both places (from any folder). Its 2-minute limit is shorter than the script's
    10-minute --signal lead, so SLURM sends USR1 at the start: the script must survive it (the
    job once died of it, WTERMSIG 10, with an empty output file)."""
    job = cluster.sbatch(["--ntasks=1", "--time=2", str(PROJECT / "cases/chuteDry/slurm.sh"),
                          "smal", "--run-dir", str(tmp_path / "run")], tmp_path, project_env())
    rec = cluster.wait(job, timeout=120)
    out = (tmp_path / f"chuteDry-{job}.out").read_text()
    assert rec["JobState"] == "FAILED" and rec["ExitCode"] == "1:0", (rec, out)
    assert re.search(r"no preset 'smal' \(neither \S+/cases/chuteDry/presets/smal nor a file\)",
                     out), out
    assert not (tmp_path / "run").exists()


def _copy_case(name: str, dest: Path) -> Path:
    """cases/<name> without its outputs (as bin/setup leaves it)."""
    return Path(shutil.copytree(PROJECT / "cases" / name, dest, ignore=shutil.ignore_patterns(
        "log.*", "processor*", "[1-9]*", "0.[0-9]*", "polyMesh", "out", "post", "results",
        "*.preset", "restart", "mesh", "inflow.json", "*.out")))


def _continuation(cluster, run: Path, job: int, timeout: float) -> int | None:
    """While the job runs: the id of the continuation it submitted (None if it ended without)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        path = run / f"log.slurm-{job}"
        m = re.search(r"continuation submitted: job (\d+)",
                      path.read_text(errors="replace") if path.exists() else "")
        if m:
            return int(m.group(1))
        if cluster.job(job).get("JobState") not in ("PENDING", "RUNNING", "CONFIGURING"):
            return None
        time.sleep(1)
    raise AssertionError(f"job {job} still running after {timeout} s")


def test_time_limit_checkpoint_and_continuation(cluster, dry_job, tmp_path):
    """A chute job with a 3-minute limit and the signal 90 s before it (SLURM sends it up to
    60 s earlier: 30-90 s after the start), on a run that takes longer: the solver writes a
    checkpoint at the signal and stops cleanly, the job resubmits itself with the same limit,
    and the continuation finishes the run from that checkpoint. The test holds the continuation
    until the first job has ended, then sets the preset's end time (the continuation applies it
    again) to 0.3-0.4 s past the checkpoint and raises the limit, so that the test ends after
    two jobs at any machine load without simulating the rest of the cut run. Submitted from a
    copy of the case whose folder holds a finished run of another preset (the tiny job's),
    which must neither stop the job nor be touched; the run folder is the default one,
    $CFDDEM_RUNS/chuteDry-cut."""
    _, finished, _, _ = dry_job
    case = _copy_case("chuteDry", tmp_path / "chuteDry")
    subprocess.run(["cp", "-a", f"{finished}/.", str(case)], check=True)
    held = sorted(p.name for p in case.iterdir())
    assert f"{TINY_END:g}" in held and "dem" in held
    preset = _preset("chuteDry", tmp_path / "cut", CUT_END, CUT_WRITE)
    env = dict(project_env(), CFDDEM_RUNS=str(tmp_path / "runs"))
    run = tmp_path / "runs/chuteDry-cut"
    t0 = time.monotonic()
    first = cluster.sbatch(["--ntasks=2", "--time=3", "--signal=B:USR1@90",
                            str(case / "slurm.sh"), str(preset)], tmp_path, env)
    second = _continuation(cluster, run, first, timeout=300)
    assert second is not None, "the time limit did not cut the run:\n" + _log(run, first)[-3000:]
    assert cluster.job(second)["TimeLimit"] == "00:03:00"            # the same limit
    cluster.scontrol("hold", str(second))
    rec1 = cluster.wait(first, timeout=300)
    log1 = _log(run, first)
    assert rec1["JobState"] == "COMPLETED", rec1
    assert "the time limit is near (USR1)" in log1
    m = re.search(r"stopped at t = (\S+) before the end time", log1)
    assert m, f"job {first} did not stop cleanly:\n{log1[-3000:]}"
    stopped = float(m.group(1))
    assert 0 < stopped < CUT_END
    assert (run / f"dem/restart/{stopped:g}.complete").is_file()     # the checkpoint at the signal
    end = round((math.ceil(stopped / CUT_WRITE) + 3) * CUT_WRITE, 6)  # on a write
    preset.write_text(re.sub(r"endTime\s+[^;]+;", f"endTime {end:g};", preset.read_text()))
    cluster.scontrol("update", f"JobId={second}", "TimeLimit=15")
    cluster.scontrol("release", str(second))
    rec2 = cluster.wait(second, timeout=600)
    wall = time.monotonic() - t0
    log2 = _log(run, second)
    print(f"cut run to {CUT_END} s: job {first} {rec1['JobState']} after {rec1['RunTime']}, "
          f"stopped at t = {stopped:g} s; job {second} to {end:g} s {rec2['JobState']} after "
          f"{rec2['RunTime']}; {wall:.0f} s in all")
    assert rec2["JobState"] == "COMPLETED", (rec2, log2[-3000:])
    assert f"job {second} segment 2" in log2
    assert f"continuing the 'cut' run from time {stopped:g}" in log2, log2[:3000]
    assert "the run is complete" in log2
    assert (run / f"{end:g}").is_dir() and (run / "post/profiles.csv").is_file()
    solver = (run / "log.vansDemFoam").read_text(errors="replace")
    assert solver.count("USER REQUESTED ABORT") == 1
    assert not (run / "stop").exists()
    # the case folder's finished run is as it was, and was not the one continued
    assert sorted(p.name for p in case.iterdir()) == held
    assert json.loads((case / "dem/inflow.json").read_text())["preset"] == "tiny"
    assert "a 'tiny' run is here" not in log1 + log2


def test_bridging_array_runs_the_sweep_it_counted(cluster, tmp_path):
    """slurm-array.sh, run from another folder, counts the sweep, submits exactly that array
    and a collect job after it; every task ran one run of that sweep."""
    sweep = ["--treatments", "dry", "--ratios", "2", "8", "--seeds", "1", "--end-time", "0.4",
             "--set", "constant/couplingProperties:dem/variables/nParticles=60",
             "--out", str(tmp_path / "sweep")]
    env = cluster.env(project_env())
    t0 = time.monotonic()
    out = subprocess.run([str(PROJECT / "cases/bridging/slurm-array.sh"), *sweep], cwd=tmp_path,
                         env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    m = re.search(r"(\d+) runs: array job (\d+) \(tasks 0-(\d+)\), collect job (\d+)", out.stdout)
    assert m, out.stdout
    n, array, last, collect = (int(x) for x in m.groups())
    assert n == 2 and last == 1
    rec = cluster.wait(collect, timeout=420)
    print(f"bridging: array of {n} + collect {time.monotonic() - t0:.0f} s")
    tasks = subprocess.run(["scontrol", "show", "job", "-o", str(array)], env=env,
                           capture_output=True, text=True).stdout.strip().splitlines()
    assert len(tasks) == n
    assert all("JobState=COMPLETED" in t for t in tasks), tasks
    assert rec["JobState"] == "COMPLETED", rec
    results = sorted((tmp_path / "sweep/runs").glob("*/*/result.json"))
    assert [p.parent.name for p in results] == ["w2_s0", "w8_s0"]
    assert all(json.loads(p.read_text())["status"] != "failed" for p in results)
    rows = (tmp_path / "sweep/runs.csv").read_text().splitlines()
    assert len(rows) == 1 + n
    assert (tmp_path / "sweep/summary.csv").is_file()
