"""The installed package (pyproject.toml, installed editable into .venv by bin/setup): its
script table is the package's generated command list, its pins are etc/requirements.txt's, and
every installed script answers --help without the checkout on PYTHONPATH."""

from __future__ import annotations

import os
import re
import subprocess
import tomllib
from pathlib import Path

import pytest

from cfddem.__main__ import commands, target

ROOT = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
SCRIPTS = PYPROJECT["project"]["scripts"]
VENV_BIN = ROOT / ".venv/bin"


def _pins(lines: list[str]) -> dict[str, str]:
    out = {}
    for ln in lines:
        ln = ln.split("#", 1)[0].strip()
        if ln:
            name, version = ln.split("==")
            out[name.strip().lower()] = version.strip()
    return out


def test_script_table_is_the_generated_command_list():
    generated = [name for name, _ in commands()]
    assert generated, "no command module found"
    assert SCRIPTS["cfddem"] == "cfddem.__main__:main"
    table = {k: v for k, v in SCRIPTS.items() if k != "cfddem"}
    assert sorted(table) == [f"cfddem-{n}" for n in generated], \
        "pyproject.toml [project.scripts] differs from the command modules (python -m cfddem)"
    for name in generated:
        assert table[f"cfddem-{name}"] == f"{target(name)}:main"
    assert table["cfddem-meshes"] == "cfddem.meshes.__main__:main", "the subpackage's command"


def test_dependencies_are_the_pinned_requirements():
    req = _pins((ROOT / "etc/requirements.txt").read_text().splitlines())
    proj = PYPROJECT["project"]
    declared = _pins([*proj["dependencies"], *proj["optional-dependencies"]["dev"]])
    for name, version in declared.items():
        assert req.get(name) == version, f"pyproject.toml pins {name}=={version}, " \
                                         f"etc/requirements.txt {req.get(name)}"


def _clean_env() -> dict[str, str]:
    # the installed package alone: not the checkout through etc/bashrc's PYTHONPATH
    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


@pytest.mark.parametrize("script", ["cfddem", *sorted(k for k in SCRIPTS if k != "cfddem")])
def test_installed_script_answers_help(script, tmp_path):
    exe = VENV_BIN / script
    assert exe.is_file(), f"{exe} is not installed: run bin/setup (pip install -e .)"
    p = subprocess.run([exe, "--help"], capture_output=True, text=True, cwd=tmp_path,
                       env=_clean_env(), timeout=120)
    assert p.returncode == 0, f"{script} --help: exit {p.returncode}\n{p.stderr[-2000:]}"
    assert re.match(r"usage: ", p.stdout), p.stdout[:500]
    assert not list(tmp_path.iterdir()), f"{script} --help wrote files"


def test_dispatcher_runs_a_command_and_refuses_an_unknown_one(tmp_path):
    p = subprocess.run([VENV_BIN / "cfddem", "theory", "--help"], capture_output=True,
                       text=True, cwd=tmp_path, env=_clean_env(), timeout=120)
    assert p.returncode == 0, p.stderr
    assert "--fr" in p.stdout
    p = subprocess.run([VENV_BIN / "cfddem", "no-such-command"], capture_output=True,
                       text=True, cwd=tmp_path, env=_clean_env(), timeout=120)
    assert p.returncode == 2
    assert "unknown command 'no-such-command'" in p.stderr
