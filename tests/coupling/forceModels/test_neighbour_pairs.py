"""The lubrication pair search (coupling/forceModels/lubrication/neighbourPairs.H)
against brute force, through the test application neighbourPairsCheck: on every
point set (random box, thin line, one bin, lattice on the bin boundaries, far from
the origin, two clusters far apart) each pair closer than the bin size is visited
exactly once, and no pair further apart."""
from __future__ import annotations

import re

import pytest

from cfddem.foamcase import run

# set name, whether it has close pairs
SETS = [("box", True), ("line", True), ("oneBin", True), ("far", True),
        ("lattice", True), ("latticeInside", True), ("sparse", True), ("two", True),
        ("one", False)]


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> dict[str, dict[str, int]]:
    out = run(["neighbourPairsCheck"], cwd=tmp_path_factory.mktemp("pairs")).stdout
    rows = {}
    for m in re.finditer(r"set (\w+) ((?:\w+ \d+ ?)+)", out):
        vals = m.group(2).split()
        rows[m.group(1)] = {k: int(v) for k, v in zip(vals[::2], vals[1::2])}
    return rows


@pytest.mark.parametrize("name,has_pairs", SETS, ids=[s[0] for s in SETS])
def test_every_close_pair_once(report, name, has_pairs):
    r = report[name]
    assert r["missed"] == 0 and r["repeated"] == 0 and r["beyond"] == 0, r
    assert r["misreported"] == 0, r
    assert r["found"] == r["close"]
    assert (r["close"] > 0) == has_pairs
