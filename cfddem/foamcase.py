"""The project's one process runner and case helper (tests, bench): the project environment
(`. etc/bashrc`), a command run in it with its whole process tree killed on a timeout, copies
of case folders, dictionary edits (cfddem.caselayer, the project's one way), and the numbers
libcoupling prints in its log."""
from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
from pathlib import Path

from . import caselayer

PROJECT = Path(__file__).resolve().parents[1]
CASES = PROJECT / "cases"
OUTPUT_TAIL = 3000   # characters of a failed command's stdout and stderr each that its error shows

_ENV: dict[str, str] | None = None


def project_env() -> dict[str, str]:
    """The environment of `. etc/bashrc` (OpenFOAM, LIGGGHTS, MPI, project)."""
    global _ENV
    if _ENV is None:
        out = subprocess.run(
            ["bash", "-c", f". '{PROJECT}/etc/bashrc' && env -0"],
            check=True, capture_output=True,
        ).stdout.decode()
        _ENV = dict(kv.split("=", 1) for kv in out.split("\0") if "=" in kv)
        if not _ENV.get("WM_PROJECT_DIR"):
            raise RuntimeError("etc/bashrc set no WM_PROJECT_DIR: run bin/setup")
    return dict(_ENV)


def run(cmd: list[str] | str, cwd: Path, timeout: float = 600,
        check: bool = True) -> subprocess.CompletedProcess:
    """Run a command in the project environment; output captured as text. On a timeout
    the whole process tree is killed (mpirun's ranks would outlive the script)."""
    with subprocess.Popen(
        cmd, cwd=cwd, env=project_env(), shell=isinstance(cmd, str),
        stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True, encoding="utf-8", errors="replace",
    ) as p:
        try:
            out, err = p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            kill_tree(p.pid)
            p.communicate()
            raise
        proc = subprocess.CompletedProcess(p.args, p.returncode, out, err)
    if check and proc.returncode != 0:
        raise AssertionError(
            f"{cmd} failed in {cwd} (exit {proc.returncode}):\n"
            f"{proc.stdout[-OUTPUT_TAIL:]}\n{proc.stderr[-OUTPUT_TAIL:]}")
    return proc


def descendants(pid: int) -> list[int]:
    """pid and every process below it (mpirun's ranks leave its group)."""
    children: dict[int, list[int]] = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                ppid = int(open(f"/proc/{d}/stat").read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(d))
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        todo.extend(children.get(p, []))
    return out


def kill_tree(pid: int) -> None:
    """Kill pid and every process below it (stopped first, then killed)."""
    procs = descendants(pid)
    for p in procs:                 # freeze first, so nothing moves on meanwhile
        try:
            os.kill(p, signal.SIGSTOP)
        except ProcessLookupError:
            pass
    for p in procs:
        try:
            os.kill(p, signal.SIGKILL)
        except ProcessLookupError:
            pass


_OUTPUTS = shutil.ignore_patterns("log.*", "processor*", "polyMesh", "out", "restart")


def _is_time_folder(name: str) -> bool:
    """A written time (0.5, 1, 1e-05), not the initial 0/ nor a source named with a digit (2d)."""
    try:
        return float(name) != 0
    except ValueError:
        return False


def _sources_only(folder: str, names: list[str]) -> set[str]:
    return set(_OUTPUTS(folder, names)) | {n for n in names if _is_time_folder(n)}


def copy_case(name: str, dest: Path) -> Path:
    """Copy cases/<name> (sources only: no logs, processor or time folders, meshes or DEM
    output) to dest/<basename>."""
    src = CASES / name
    target = dest / Path(name).name
    shutil.copytree(src, target, ignore=_sources_only)
    return target


def set_entry(case: Path, file: str, entry: str, value: object) -> None:
    """Set entry a/b/c of case/file (value: Python or OpenFOAM text), top-level $macros
    of a blockMeshDict included (the entries that use them keep the reference)."""
    caselayer.set_entry(case / file, entry, value)


def set_entries(case: Path, file: str, values: dict[str, object]) -> None:
    caselayer.set_entries(case / file, values)


def remove_entry(case: Path, file: str, entry: str) -> None:
    caselayer.remove_entry(case / file, entry)


def log_numbers(text: str, key: str) -> list[float]:
    """Every number printed after `key` in a log (e.g. 'volume error')."""
    pat = re.escape(key) + r"\s+([-+0-9.eE]+)"
    return [float(m) for m in re.findall(pat, text)]


def n_cpus() -> int:
    return os.cpu_count() or 1
