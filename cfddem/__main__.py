"""``python -m cfddem``: list the package's commands, each with its docstring's first line.

Generated from the package's modules, not a typed list: a command is a module with an
``if __name__ == "__main__":`` block. The modules are read (``ast``), not imported, so the list
is instant and a module that fails to import still shows.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent


def _is_main_guard(node: ast.stmt) -> bool:
    if not isinstance(node, ast.If) or not isinstance(node.test, ast.Compare):
        return False
    parts = [node.test.left, *node.test.comparators]
    names = {p.id for p in parts if isinstance(p, ast.Name)}
    consts = {p.value for p in parts if isinstance(p, ast.Constant)}
    return names == {"__name__"} and consts == {"__main__"}


def modules() -> list[tuple[str, str, bool]]:
    """(name, first docstring line, is a command) of every module of the package, by name."""
    out = []
    for path in sorted(PACKAGE.glob("*.py")):
        name = path.stem
        if name.startswith("_"):
            continue
        try:
            tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        except (OSError, SyntaxError) as exc:
            out.append((name, f"(cannot be read: {exc})", False))
            continue
        doc = (ast.get_docstring(tree) or "").strip().splitlines()
        out.append((name, doc[0].strip() if doc else "(no docstring)",
                    any(_is_main_guard(n) for n in tree.body)))
    return out


def commands() -> list[tuple[str, str]]:
    """(name, first docstring line) of every command module."""
    return [(n, d) for n, d, cmd in modules() if cmd]


def main() -> None:
    cmds = commands()
    width = max((len(n) for n, _ in cmds), default=0)
    print("post-processing commands (python -m cfddem.<name> --help):")
    for name, doc in cmds:
        print(f"  {name:<{width}s}  {doc}")
    lib = [n for n, _, cmd in modules() if not cmd]
    print(f"library modules (import cfddem.<name>; cfddem/README.md): {', '.join(lib)}")


if __name__ == "__main__":
    main()
