"""The top-level ./Allrun explains itself: ``-h`` and an unknown scene list every scene
(each folder under cases/ with an Allrun) with one line, without running the
set-up (bin/setup); a known scene runs the set-up first. The Allrun is run from a copy of
the project's top level whose bin/setup only leaves a mark and fails."""
from __future__ import annotations

import shutil
import subprocess
import time
from pathlib import Path

import pytest

from cfddem.foamcase import PROJECT


@pytest.fixture
def top(tmp_path):
    shutil.copy(PROJECT / "Allrun", tmp_path / "Allrun")
    (tmp_path / "bin").mkdir()
    setup = tmp_path / "bin/setup"
    setup.write_text("#!/bin/bash\ntouch \"${0%/*}/../setup-ran\"\necho 'setup: fake' >&2\n"
                     "exit 3\n")
    setup.chmod(0o755)
    (tmp_path / "cases").symlink_to(PROJECT / "cases")
    return tmp_path


def scenes() -> list[str]:
    return sorted(str(a.parent.relative_to(PROJECT / "cases"))
                  for a in [*PROJECT.glob("cases/*/Allrun"), *PROJECT.glob("cases/*/*/Allrun")])


def allrun(top: Path, *args: str) -> tuple[subprocess.CompletedProcess, float]:
    t0 = time.monotonic()
    p = subprocess.run([str(top / "Allrun"), *args], capture_output=True, text=True,
                       timeout=30)
    return p, time.monotonic() - t0


def listed(text: str) -> dict[str, str]:
    """scene -> its line, from the listing's indented lines."""
    out = {}
    for ln in text.splitlines():
        if ln.startswith("  ") and ln.split():
            name, _, desc = ln.strip().partition(" ")
            out[name] = desc.strip()
    return out


@pytest.mark.parametrize("args", [["-h"], ["--help"]])
def test_help_lists_the_scenes_without_the_setup(top, args):
    p, wall = allrun(top, *args)
    assert p.returncode == 0, p.stderr
    print(f"./Allrun {args[0]}: {wall:.1f} s")
    assert not (top / "setup-ran").exists(), "the set-up ran"
    got = listed(p.stdout)
    assert len(scenes()) >= 9 and "verification/settlingSphere" in scenes()
    for s in scenes():
        assert got.get(s), f"scene {s} missing or without a line:\n{p.stdout}"
    assert "chuteShared" not in got            # no Allrun: not a scene


@pytest.mark.parametrize("scene", ["noSuchScene", "chuteShared", "-x"])
def test_unknown_scene_lists_the_scenes_without_the_setup(top, scene):
    p, wall = allrun(top, scene)
    assert p.returncode == 2
    print(f"./Allrun {scene}: {wall:.1f} s")
    assert not (top / "setup-ran").exists(), "the set-up ran"
    assert f"no scene cases/{scene}" in p.stderr
    assert set(scenes()) <= set(listed(p.stderr))


def test_a_known_scene_runs_the_setup_first(top):
    """The harness sees the set-up when it runs (and Allrun stops when it fails)."""
    p, _ = allrun(top, "smokeBox")
    assert (top / "setup-ran").exists()
    assert p.returncode == 1 and "running cases/smokeBox" not in p.stdout
