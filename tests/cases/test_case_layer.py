"""The case layer: every scene's presets leave the case's tracked files as committed, the
values the solver reads (foamDictionary, OpenFOAM's own reader of the merged dictionary) are
the preset's and the geometry's, and Allclean leaves no generated file behind.

Each case runs in a git repository of its own (its tracked files and the project's ignore
rules), so that `git status` sees exactly what the run changed."""
from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cfddem import caselayer
from cfddem.closures import G
from cfddem.foamcase import PROJECT, project_env, run


def _git(repo: Path, *args: str) -> str:
    return subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args],
                          cwd=repo, check=True, capture_output=True, text=True).stdout


def committed_copy(tmp_path: Path, name: str) -> Path:
    """cases/<name>'s tracked files (as in the working tree) with the project's ignore
    rules, committed in a repository of its own: the case folder in it."""
    repo = tmp_path / "repo"
    files = _git(PROJECT, "ls-files", "-z", f"cases/{name}", ".gitignore").split("\0")
    for f in filter(None, files):
        (repo / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(PROJECT / f, repo / f)
    _git(repo, "init", "-q")
    _git(repo, "add", "-A")
    _git(repo, "commit", "-q", "-m", "committed state")
    return repo / "cases" / name


def status(case: Path, ignored: bool = False) -> str:
    return _git(case, "status", "--porcelain", *(["--ignored"] if ignored else []), ".")


def foam_value(case: Path, file: str, entry: str):
    """The entry as OpenFOAM reads it (the file with its includes), as a Python value."""
    out = subprocess.run(["foamDictionary", "-entry", entry, "-value", file], cwd=case,
                         env=dict(project_env(), PWD=str(case)), check=True,
                         capture_output=True, text=True).stdout.strip()
    return caselayer.parse_value(out, entry.rsplit("/", 1)[-1])


def assert_same(got, want, where: str) -> None:
    if isinstance(want, (int, float)) and not isinstance(want, bool):
        # foamDictionary writes 6 significant digits
        assert float(got) == pytest.approx(float(want), rel=1e-5, abs=1e-12), where
    elif isinstance(want, (list, tuple, np.ndarray)) and not isinstance(want, str) \
            and all(isinstance(x, (int, float)) for x in np.ravel(want)):
        assert np.allclose(np.asarray(got, float), np.asarray(want, float), rtol=1e-5), where
    else:
        assert got == want, where


def shell_switch(case: Path, file: str, entry: str) -> bool:
    """The entry as the case scripts read a switch (etc/caseFunctions' foamSwitch)."""
    cmd = f". '{PROJECT}/etc/caseFunctions' && foamSwitch {file} {entry}"
    return subprocess.run(["bash", "-c", cmd], cwd=case, env=dict(project_env(), PWD=str(case)),
                          capture_output=True).returncode == 0


def assert_switches_read(case: Path, blocks: dict) -> int:
    """Every on/off entry of a preset reads the same in the Allrun's shell: foamlib writes a
    true as 'yes', which a shell test for 'true' took as off (the steady stop never started)."""
    n = 0
    for file, block in blocks.items():
        for entry, want in caselayer.flatten(block):
            if isinstance(want, bool):
                assert shell_switch(case, file, entry) is want, f"{file} {entry} (foamSwitch)"
                n += 1
    return n


def assert_preset_read(case: Path, blocks: dict) -> int:
    """Every entry of every file block is what OpenFOAM and caselayer.read give."""
    n = 0
    for file, block in blocks.items():
        for entry, want in caselayer.flatten(block):
            assert_same(foam_value(case, file, entry), want, f"{file} {entry} (foamDictionary)")
            assert_same(caselayer.get(case / file, entry), want, f"{file} {entry} (read)")
            n += 1
    return n


def assert_clean_after_allclean(case: Path) -> None:
    run(["./Allclean"], cwd=case)
    assert status(case) == ""
    left = [ln for ln in status(case, ignored=True).splitlines() if ln.endswith(caselayer.SUFFIX)]
    assert left == [], f"Allclean left generated files: {left}"


CHUTE = [("chuteSlurry", "small"), ("chuteSlurry", "paper"),
         ("chuteDry", "small"), ("chuteDry", "fig4"), ("chuteDry", "paper")]


@pytest.mark.parametrize("scene", ["chuteSlurry", "chuteDry"])
def test_chute_presets_leave_the_case_clean(tmp_path, scene):
    case = committed_copy(tmp_path, scene)
    presets = [p for s, p in CHUTE if s == scene]
    assert sorted(presets) == sorted(x.name for x in (case / "presets").iterdir())
    for preset in presets:           # in turn: nothing of the one before may stay
        run(["python", "-m", "cfddem.chutecase", "setup", "--case", ".", "--preset", preset],
            cwd=case)
        assert status(case) == "", f"{scene} {preset}: tracked files changed"
        blocks = caselayer.read_preset(case / "presets" / preset)
        mesh = blocks.pop("mesh")
        assert assert_preset_read(case, blocks) > 0
        assert_switches_read(case, blocks)
        # the paper-size presets stop at a detected steady state, endTime only a cap
        assert shell_switch(case, "system/steadyStopDict", "enabled") is (preset != "small"), \
            f"{scene} {preset}: steadyStopDict enabled"
        # an entry no preset block sets is the template's (the layer of the preset before went)
        assert foam_value(case, "system/decomposeParDict", "numberOfSubdomains") == \
            blocks.get("system/decomposeParDict", {}).get("numberOfSubdomains", 2)
        # what the geometry fixes
        geo = json.loads((case / "dem/mesh/geometry.json").read_text())
        g = foam_value(case, "constant/g", "value")
        assert_same(g, geo["gravity"], f"{preset}: constant/g")
        phi = math.radians(float(mesh["inclination"]))
        assert_same(g, [0, -G * math.cos(phi), G * math.sin(phi)], f"{preset}: g")
        var = "dem/variables/"
        for key, want in [("dp", mesh["d_p"]), ("b0", mesh["width"]),
                          ("chuteLength", mesh["length"]), ("hGate", mesh["gate_height"]),
                          ("bc", mesh["exit_ratio"] * mesh["width"])]:
            assert_same(foam_value(case, "constant/couplingProperties", var + key), want,
                        f"{preset}: {key}")
        if (case / "0/p").is_file():
            prof = foam_value(case, "0/p", "boundaryField/outlet/profile")
            assert prof[0] == "polynomial"
            assert_same(prof[1][0][0], geo["gravity"][1], f"{preset}: outlet p = g_y y")
    assert_clean_after_allclean(case)


def test_bridging_presets_and_run_leave_the_case_clean(tmp_path):
    case = committed_copy(tmp_path, "bridging")
    for names in (["coupled", "3d"], ["prescribed", "2d"], ["dry", "2d"]):
        run(["./Allrun", *names, "--presets-only"], cwd=case)
        assert status(case) == "", f"bridging {names}: tracked files changed"
        for name in names:
            assert assert_preset_read(case, caselayer.read_preset(case / "presets" / name)) > 0
    # the last one ('dry 2d'), run to its end: the values the Allrun derives go to the layer too
    run(["python", "-m", "cfddem.caselayer", "set", "system/controlDict",
         "endTime", "0.002", "writeInterval", "0.002"], cwd=case)
    out = run(["./Allrun"], cwd=case, timeout=300).stdout
    assert "mode dry, 2-D" in out
    assert status(case) == "", "bridging run: tracked files changed"
    assert foam_value(case, "system/conduitProperties", "inletCondition") == "velocity"
    dp = foam_value(case, "constant/couplingProperties", "dem/variables/dp")
    w = foam_value(case, "system/conduitProperties", "openingToParticle")
    assert_same(foam_value(case, "constant/couplingProperties", "dem/variables/halfOpening"),
                0.5 * w * dp, "halfOpening")
    dt = foam_value(case, "constant/couplingProperties", "dem/timeStep")
    n = foam_value(case, "constant/couplingProperties", "dem/stepsPerCoupling")
    assert_same(foam_value(case, "system/controlDict", "deltaT"), dt * n, "deltaT")
    log = (case / "log.vansDemFoam").read_text()
    assert "mode dry" in log and "\nEnd" in log
    assert_clean_after_allclean(case)


def test_a_preset_for_a_dictionary_without_the_include_is_refused(tmp_path):
    case = committed_copy(tmp_path, "bridging")
    bad = tmp_path / "bad"
    bad.write_text('"system/fvSolution" { PIMPLE { nOuterCorrectors 3; } }\n')
    proc = run(["python", "-m", "cfddem.caselayer", "preset", "--case", ".", str(bad)],
               cwd=case, check=False)
    assert proc.returncode != 0
    assert "system/fvSolution" in proc.stderr and 'fvSolution.preset' in proc.stderr
    assert status(case) == ""


def test_a_restart_changes_no_dictionary(tmp_path):
    """Allrun -restart (setRestart) continues from the last complete checkpoint, past a
    newer time without one, by removing that time; controlDict's startFrom latestTime then
    starts from the checkpoint: no dictionary is changed."""
    case = committed_copy(tmp_path, "smokeBox")
    run(["./Allrun"], cwd=case, timeout=300)
    marks = sorted((case / "dem/restart").glob("*.complete"), key=lambda p: float(p.stem))
    assert len(marks) >= 2
    marks[-1].unlink()                        # the newest checkpoint, as if cut off
    out = run(["./Allrun", "-restart"], cwd=case, timeout=300).stdout
    assert float(out.split("t = ")[1].split()[0]) == float(marks[-2].stem)
    log = (case / "log.vansDemFoam.restart").read_text()
    assert f"Create mesh for time = {marks[-2].stem}" in log and "\nEnd" in log
    assert status(case) == ""


def test_setup_with_ranks_keeps_the_presets_split(tmp_path):
    """`chutecase setup --ranks N` (./Allrun <preset> parallel N): N subdomains, the preset's
    cuts across the width kept where N divides by them; the tracked files as committed."""
    for scene, preset, want in (("chuteDry", "paper", [2, 1, 1]),
                                ("chuteSlurry", "paper", [1, 1, 2])):
        case = committed_copy(tmp_path / scene, scene)
        out = run(["python", "-m", "cfddem.chutecase", "setup", "--case", ".", "--preset",
                   preset, "--ranks", "2"], cwd=case).stdout
        assert "2 ranks, simple" in out, out[-1000:]
        assert foam_value(case, "system/decomposeParDict", "numberOfSubdomains") == 2
        assert_same(foam_value(case, "system/decomposeParDict", "coeffs/n"), want, scene)
        assert status(case) == "", f"{scene}: tracked files changed"


RANKS_PRESET = """FoamFile { version 2.0; format ascii; class dictionary; object fourRanks; }
mesh { length 0.05; width 0.015; height 0.018; contraction_length 0.01; exit_ratio 0.99;
       gate_height 0.011; inclination 30; d_p 0.001; }
"system/controlDict" { endTime 0.02; writeInterval 0.02; }
"system/decomposeParDict" { numberOfSubdomains 4; coeffs { n (2 1 2); } }
"constant/couplingProperties" { dem { variables { alphaIn 0.12; dumpEvery 100; } } }
"""


def test_parallel_n_runs_on_n_ranks_and_a_continuation_keeps_them(tmp_path):
    """A preset of 4 ranks run with `parallel 2` runs on 2 (OpenFOAM and LIGGGHTS), the
    tracked files as committed; continuing it on 3 is refused with the count it has."""
    case = committed_copy(tmp_path, "chuteDry")
    preset = tmp_path / "fourRanks"
    preset.write_text(RANKS_PRESET)
    run(["./Allrun", str(preset), "parallel", "2"], cwd=case, timeout=300)
    assert sorted(p.name for p in case.glob("processor*")) == ["processor0", "processor1"]
    assert re.search(r"^nProcs\s*:\s*2$", (case / "log.vansDemFoam").read_text(), re.M)
    assert "2 by 1 by 1 MPI processor grid" in (case / "log.liggghts").read_text()
    assert status(case) == "", "tracked files changed"
    proc = run(["./Allrun", str(preset), "parallel", "3"], cwd=case, timeout=120, check=False)
    assert proc.returncode != 0
    assert "decomposed into 2 ranks" in proc.stderr and "parallel 2" in proc.stderr
    assert_clean_after_allclean(case)


def test_two_presets_are_refused(tmp_path):
    """`./Allrun paper small` named two presets, and the second silently replaced the first."""
    case = committed_copy(tmp_path, "chuteDry")
    proc = run(["./Allrun", "paper", "parallel", "2", "small"], cwd=case, timeout=60, check=False)
    assert proc.returncode != 0
    assert "two presets given ('paper', 'small')" in proc.stderr
    assert not (case / "log.setup").exists()
    assert status(case) == ""
