"""cfddem/README.md's module table against the package: one row per module or subpackage
(``name.py``, ``name/``), and the rows marked **command** exactly the modules ``cfddem`` lists as
commands (its generated list)."""

import re

from cfddem.__main__ import PACKAGE, modules

README = PACKAGE / "README.md"


def table_rows() -> dict[str, str]:
    """module name -> its description, from the rows '| `name.py` | ... |' and '| `name/` | ... |'."""
    rows = {}
    for line in README.read_text(encoding="utf-8").splitlines():
        m = re.match(r"\|\s*`(\w+)(?:\.py|/)`\s*\|(.*)\|\s*$", line)
        if m:
            assert m.group(1) not in rows, f"{README}: {m.group(1)} has two rows"
            rows[m.group(1)] = m.group(2)
    return rows


def test_every_module_has_a_row():
    rows = table_rows()
    names = {n for n, _, _ in modules()}
    assert set(rows) == names, (f"{README}: rows for modules that do not exist: "
                                f"{sorted(set(rows) - names)}; modules without a row: "
                                f"{sorted(names - set(rows))}")


def test_commands_are_marked():
    rows = table_rows()
    marked = {n for n, text in rows.items() if text.strip().startswith("**command**")}
    commands = {n for n, _, cmd in modules() if cmd}
    assert marked == commands, (f"{README}: marked but not commands {sorted(marked - commands)}, "
                                f"commands not marked {sorted(commands - marked)}")

