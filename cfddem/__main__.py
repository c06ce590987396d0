"""``cfddem [<command> [args]]`` (or ``python -m cfddem``): the package's commands.

Without arguments it lists them, each with its docstring's first line; ``cfddem <command> ...``
runs one (the same as ``python -m cfddem.<command> ...`` and the ``cfddem-<command>`` script).
Generated from the package's modules, not a typed list: a command is a module with an
``if __name__ == "__main__":`` block and a ``main(argv)``, or a subpackage whose ``__main__.py``
is one (``cfddem meshes`` is ``python -m cfddem.meshes``). The modules are read (``ast``), not
imported, so the list is instant and a module that fails to import still shows.
"""

from __future__ import annotations

import ast
import importlib
import sys
from collections.abc import Sequence
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent


def _is_main_guard(node: ast.stmt) -> bool:
    if not isinstance(node, ast.If) or not isinstance(node.test, ast.Compare):
        return False
    parts = [node.test.left, *node.test.comparators]
    names = {p.id for p in parts if isinstance(p, ast.Name)}
    consts = {p.value for p in parts if isinstance(p, ast.Constant)}
    return names == {"__name__"} and consts == {"__main__"}


def _sources() -> list[tuple[str, Path]]:
    """(name, file read for it) of every module and subpackage: a subpackage by its
    ``__main__.py`` when it has one (its command), else by its ``__init__.py``."""
    out = [(path.stem, path) for path in PACKAGE.glob("*.py")]
    for init in PACKAGE.glob("*/__init__.py"):
        main = init.with_name("__main__.py")
        out.append((init.parent.name, main if main.is_file() else init))
    return sorted((name, path) for name, path in out if not name.startswith("_"))


def target(name: str) -> str:
    """The module a command runs: ``cfddem.<name>``, or a subpackage's ``cfddem.<name>.__main__``."""
    return f"cfddem.{name}.__main__" if (PACKAGE / name / "__main__.py").is_file() else f"cfddem.{name}"


def modules() -> list[tuple[str, str, bool]]:
    """(name, first docstring line, is a command) of every module and subpackage, by name."""
    out = []
    for name, path in _sources():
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


def listing() -> str:
    cmds = commands()
    width = max((len(n) for n, _ in cmds), default=0)
    lines = ["usage: cfddem [<command> [args]]   (cfddem <command> --help for one)",
             "commands (cfddem <name>, cfddem-<name>, python -m cfddem.<name>):"]
    lines += [f"  {name:<{width}s}  {doc}" for name, doc in cmds]
    lib = [n for n, _, cmd in modules() if not cmd]
    lines.append(f"library modules (import cfddem.<name>; cfddem/README.md): {', '.join(lib)}")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] in ("-h", "--help"):
        print(listing())
        return 0
    name, rest = args[0], args[1:]
    if name not in {n for n, _ in commands()}:
        print(f"cfddem: unknown command {name!r}\n{listing()}", file=sys.stderr)
        return 2
    # argparse names the program after argv[0]: the command's usage then reads `cfddem <name>`
    sys.argv = [f"cfddem {name}", *rest]
    return importlib.import_module(target(name)).main(rest)


if __name__ == "__main__":
    sys.exit(main())
