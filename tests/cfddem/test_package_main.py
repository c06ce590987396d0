"""``python -m cfddem`` lists every command module of the package (a module with a
``__main__`` block) with its docstring's first line, found from the package's files, not a
typed list: a new command shows up without editing __main__.py."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MAIN_GUARD = re.compile(r"""(?m)^if __name__ == ["']__main__["']:""")


def listing() -> str:
    p = subprocess.run([sys.executable, "-m", "cfddem"], capture_output=True, text=True,
                       cwd=ROOT, timeout=60)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_every_command_module_is_listed_with_its_docstring():
    out = listing()
    lines = out.splitlines()
    commands, library = [], []
    # modules by name, and subpackages by their __main__.py (a command) or __init__.py
    sources = {path.stem: path for path in (ROOT / "cfddem").glob("*.py")}
    for init in (ROOT / "cfddem").glob("*/__init__.py"):
        main = init.with_name("__main__.py")
        sources[init.parent.name] = main if main.exists() else init
    for name, path in sorted(sources.items()):
        if name.startswith("_"):
            continue
        text = path.read_text()
        (commands if MAIN_GUARD.search(text) else library).append(name)
        if MAIN_GUARD.search(text):
            doc = ast.get_docstring(ast.parse(text))
            assert doc, f"{path}: a command without a docstring"
            first = doc.strip().splitlines()[0].strip()
            assert any(re.match(rf"\s+{name}\s+{re.escape(first)}$", ln) for ln in lines), \
                f"{name}: not listed with '{first}'\n{out}"
    # commands a typed list is likely to miss (meshes: a subpackage), and this one
    assert {"digitized", "steadywatch", "particlevtk", "profiles", "bridging",
            "meshes"} <= set(commands)
    listed = [ln.split()[0] for ln in lines if ln.startswith("  ")]
    assert listed == commands, "only commands, each once, in name order"
    lib_line = next(ln for ln in lines if ln.startswith("library modules"))
    assert all(re.search(rf"\b{m}\b", lib_line) for m in library)
