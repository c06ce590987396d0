"""Shared pytest set-up: the markers by folder and module (pyproject.toml declares them).

``quick`` (``./Alltest -m quick``, under 3 minutes): geometry, post-processing and the
package, the force-model tables, bad input, and one coupled smoke run: everything under QUICK
except what SLOW names. ``slow``: the tests of those folders that take seconds each (the shallow
model's runs, the longest post-processing runs, every installed script started once); the full
suite runs them. ``long`` (``./Alltest --long``, or ``-m long`` for those alone): the scene runs
of a minute or more each that keep the full suite over its 30 minutes on 2 cores (the chute in
water, the coupled clogging rows, the bench's own end-to-end runs), and the rows of a table
whose ground a cheaper row of it covers; not run without --long.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent

#: a folder (ending in /), a module, one test (module::name, parameters included or not), or
#: every test of a module with one parameter id (module::*[id])
QUICK = (
    "cfddem/",      # the package, its geometries (cfddem/meshes/) among it
    "coupling/forceModels/test_force_tables.py",
    "coupling/test_bad_input.py",
    "coupling/test_periodic.py::test_periodic_mismatch_is_a_clear_error",
    "cases/test_smokeBox.py::test_smoke_coupled_chain[1-None]",
    "setup/test_lint.py",
)

SLOW = (
    "cfddem/test_shallow.py",
    "cfddem/test_shallow_map.py",
    "cfddem/test_shallow_wedges.py::test_mass_balance_through_the_step",
    "cfddem/test_shallow_wedges.py::test_widening_momentum_and_energy",
    "cfddem/test_animate.py::test_chute_hook",
    "cfddem/test_post_profiles.py::test_only_the_flowing_beads_count",
    "cfddem/test_post_profiles.py::test_depth_is_measured_from_the_floor_not_the_box_padding",
    "cfddem/test_post_profiles.py::test_progress_bar_over_the_dump_files",
    "cfddem/test_post_chutepost.py::test_chutepost_on_a_synthetic_case",
    "cfddem/test_packaging.py::test_installed_script_answers_help",
)

#: measured on the quiet machine, each over a minute: run with --long (before a change to the
#: physics they cover, and at a release), not by ./Alltest alone
LONG = (
    "cases/chute/test_chute.py::*[chuteSlurry]",
    "cases/bridging/test_bridging.py::test_wide_never_narrow_always[coupled-1.5-True]",
    "cases/bridging/test_bridging.py::test_wide_never_narrow_always[coupled-8-False]",
    "bench/test_bench_quick.py",
    "bench/test_soak.py::test_a_stopped_rank_is_caught_with_its_stacks",
    "coupling/test_smoothing.py::test_fluidized_bed_with_smoothing[1-cell-per-d]",
    "coupling/test_smoothing.py::test_fluidized_bed_with_smoothing[2-cells-per-d]",
    # rows whose ground the full suite keeps covered by a cheaper row (CI 1,843 s at stop 25):
    # the smoothed settling sphere at 0.5 and 1 cells/d (2 ranks too), the bed smoothed at 1
    # and 2 cells/d above and unsmoothed in verification/, the force balance at phi 0.1 and
    # 0.4 of both regimes (0.3 with the fixed drive), the 3-D preset dry and 2-D coupled
    "coupling/test_smoothing.py::test_settling_sphere_with_smoothing[2-bigParticle]",
    "coupling/test_smoothing.py::test_fluidized_bed_with_smoothing[0.5-cells-per-d]",
    "cases/verification/test_homogeneousSettling.py::test_slip_is_the_drag_law_force_balance[phi0.2-stokes]",
    "cases/verification/test_homogeneousSettling.py::test_slip_is_the_drag_law_force_balance[phi0.3-stokes]",
    "cases/verification/test_homogeneousSettling.py::test_slip_is_the_drag_law_force_balance[phi0.2-inertial]",
    "cases/verification/test_homogeneousSettling.py::test_slip_is_the_drag_law_force_balance[phi0.3-inertial]",
    "cases/bridging/test_bridging.py::test_3d_runs[coupled]",
)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--long", action="store_true",
                     help="also run the long tests (tests/conftest.py LONG: a minute or more each)")


def _id(item: pytest.Item) -> str:
    """The item's id relative to tests/: 'cfddem/test_x.py::test_y[param]'."""
    name = item.nodeid.split("::", 1)[1] if "::" in item.nodeid else ""
    return f"{Path(item.path).resolve().relative_to(TESTS).as_posix()}::{name}"


def _matches(test_id: str, pattern: str) -> bool:
    if pattern.endswith("/"):
        return test_id.startswith(pattern)
    module, _, rest = test_id.partition("::")
    if "::" not in pattern:
        return module == pattern
    pmodule, _, name = pattern.partition("::")
    if name.startswith("*["):
        return module == pmodule and test_id.endswith(name[1:])
    if "[" in pattern:
        return test_id == pattern
    return test_id == pattern or test_id.startswith(pattern + "[")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    ids = [_id(item) for item in items]
    collected = {i.partition("::")[0] for i in ids}
    # a stale pattern is an error, checked where whole modules were collected (a node id on
    # the command line, module::test[row], leaves the module's other rows out)
    by_node = {a.partition("::")[0] for a in config.args if "::" in a}
    for pattern in SLOW + QUICK + LONG:
        module = pattern.partition("::")[0]
        if any(Path(a).resolve() == (TESTS / module).resolve() for a in by_node):
            continue
        if module in collected and not any(_matches(i, pattern) for i in ids):
            raise pytest.UsageError(f"tests/conftest.py: '{pattern}' names no test of {module}")
    for item, test_id in zip(items, ids):
        if any(_matches(test_id, p) for p in SLOW):
            item.add_marker(pytest.mark.slow)
        elif any(_matches(test_id, p) for p in QUICK):
            item.add_marker(pytest.mark.quick)
        if any(_matches(test_id, p) for p in LONG):
            item.add_marker(pytest.mark.long)
    if config.getoption("--long") or re.search(r"\blong\b", config.getoption("markexpr") or ""):
        return
    left = [item for item in items if item.get_closest_marker("long")]
    if left:
        config.hook.pytest_deselected(items=left)
        items[:] = [item for item in items if not item.get_closest_marker("long")]
