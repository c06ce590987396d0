"""ruff (configured in pyproject.toml, pinned in etc/requirements.txt) passes on every tracked
Python file of the project."""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[2]
RUFF = PROJECT / ".venv/bin/ruff"


def _tracked_python() -> list[str]:
    out = subprocess.run(["git", "ls-files", "*.py"], cwd=PROJECT, capture_output=True, text=True,
                         check=True).stdout.split()
    assert out, "git ls-files found no Python"
    return out


def test_ruff_is_the_pinned_version():
    pin = re.search(r"(?m)^ruff==(\S+)", (PROJECT / "etc/requirements.txt").read_text())
    assert pin, "etc/requirements.txt pins no ruff"
    version = subprocess.run([RUFF, "--version"], capture_output=True, text=True, check=True).stdout
    assert version.split() == ["ruff", pin.group(1)], version


def test_ruff_check_is_clean():
    p = subprocess.run([RUFF, "check", "--no-cache", "--output-format", "concise",
                        *_tracked_python()], cwd=PROJECT, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, f"ruff check found problems:\n{p.stdout[-4000:]}{p.stderr[-2000:]}"
