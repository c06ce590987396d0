"""``cfddem [<command> [args]]`` (or ``python -m cfddem``): the package's commands.

Without arguments it lists them, each with its docstring's first line; ``cfddem <command> ...``
runs one (the same as ``python -m cfddem.<command> ...`` and the ``cfddem-<command>`` script).
Generated from the package's modules, not a typed list: a command is a module with an
``if __name__ == "__main__":`` block and a ``main(argv)``. The modules are read (``ast``), not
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


def listing() -> str:
    cmds = commands()
    width = max((len(n) for n, _ in cmds), default=0)
    lines = ["usage: cfddem [<command> [args]]   (cfddem <command> --help for one)",
             "post-processing commands (cfddem <name>, cfddem-<name>, python -m cfddem.<name>):"]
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
    return importlib.import_module(f"cfddem.{name}").main(rest)


if __name__ == "__main__":
    sys.exit(main())
