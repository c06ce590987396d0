"""While a case's solver runs, its progress is on the terminal, not only in the log: every
Allrun's runApplication/runParallel (etc/caseFunctions) follows log.vansDemFoam with
cfddem.progress. The real smokeBox, serial, on 2 ranks and continued (-restart, the log
log.vansDemFoam.restart): Allrun's stderr ends each run with the solver's last state (simulated
time, share done, particles, elapsed and ETA as h:mm:ss) and the log's path; the log's own
progress lines carry h:mm:ss too, not raw seconds."""
from __future__ import annotations

import re

import pytest

from cfddem.foamcase import copy_case, run, set_entry

HMS = r"\d+:\d\d:\d\d"


def final_line(err: str, t: str, log: str) -> re.Match | None:
    return re.search(rf"(?m)^vansDemFoam: t = {re.escape(t)} s, 100 % done, particles (\d+), "
                     rf"elapsed {HMS}, ETA 0:00:00 \| log {re.escape(log)}$", err)


@pytest.mark.parametrize("ranks", [1, 2])
def test_progress_on_the_terminal(tmp_path, ranks):
    case = copy_case("smokeBox", tmp_path)
    p = run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case)
    log = case / "log.vansDemFoam"
    assert re.search(rf"(?m)^vansDemFoam: starting \| log {re.escape(str(log))}$", p.stderr)
    m = final_line(p.stderr, "0.001", str(log))
    assert m, p.stderr
    assert 250 <= int(m.group(1)) <= 300
    # the terminal shows no progress of the other tools
    assert not re.search(r"(?m)^(blockMesh|decomposePar|reconstructPar):", p.stderr)
    lines = re.findall(r"(?m)^Progress: .*$", log.read_text())
    assert lines and all(re.fullmatch(rf"Progress: t = \S+ s, \d+ % done, particles \d+, "
                                      rf"elapsed {HMS}, ETA ({HMS}|-:--:--)", ln)
                         for ln in lines), lines
    assert lines[-1].startswith("Progress: t = 0.001 s, 100 % done")

    set_entry(case, "system/controlDict", "endTime", 0.0015)
    p = run(["./Allrun", "-restart"] + (["parallel"] if ranks > 1 else []), cwd=case)
    assert final_line(p.stderr, "0.0015", str(case / "log.vansDemFoam.restart")), p.stderr
