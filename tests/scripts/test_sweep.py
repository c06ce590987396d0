"""scripts.sweep statistics and early-stop logic (no runs)."""
from __future__ import annotations

import numpy as np
import pytest

from scripts import sweep


@pytest.mark.parametrize("k,n,lo,hi", [(0, 4, 0.0, 0.2), (4, 4, 0.8, 1.0), (2, 4, 0.25, 0.75)])
def test_wilson(k, n, lo, hi):
    a, b = sweep.wilson(k, n)
    assert a <= k / n <= b and a >= lo - 1e-9 and b <= hi + 1e-9


def test_logistic_recovers_critical_ratio():
    rng = np.random.default_rng(0)
    x = np.repeat(np.arange(2.0, 7.01, 0.5), 60)
    y = (rng.random(x.size) < 1 / (1 + np.exp((x - 4.3) / 0.4))).astype(float)
    c = sweep.critical_ratio(x, y, n_boot=100)
    assert c["x_c"] == pytest.approx(4.3, abs=0.15)   # 60 runs a ratio: sampling noise
    assert 0 < c["uncertainty"] < 0.2


@pytest.mark.parametrize("y,method,xc", [
    ([1, 1, 0, 0], "separation midpoint", 3.5), ([1, 1, 1, 1], "all clogged", None),
    ([0, 0, 0, 0], "none clogged", None)])
def test_critical_degenerate(y, method, xc):
    c = sweep.critical_ratio(np.array([2.0, 3, 4, 5]), np.array(y, float))
    assert c["method"] == method and c["x_c"] == xc


def flow(t, n_ins, n_up, n_cross):
    return {"t": np.asarray(t, float), "n_inserted": np.asarray(n_ins, float),
            "n_upstream": np.asarray(n_up, float), "n_crossed": np.asarray(n_cross, float)}


def test_decide():
    t = np.arange(0, 1.0, 0.01)
    full = np.full(t.size, 100)
    # still inserting: go on
    assert sweep.decide(flow(t, np.minimum(t * 50, 100), full, 0 * t), 100, 0.3, 2) is None
    # drained
    assert sweep.decide(flow(t, full, np.r_[full[:-1], 0], t), 100, 0.3, 2) == "drained"
    # no crossing for 0.5 s with particles upstream
    cross = np.minimum(t, 0.5) * 100
    assert sweep.decide(flow(t, full, full, cross), 100, 0.3, 2) == "quiet"
    assert sweep.decide(flow(t, full, full, t * 100), 100, 0.3, 2) is None


def test_seeds_are_distinct_primes():
    s = [x for k in range(5) for x in sweep.seeds_for(k)]
    assert len(set(s)) == len(s) and all(p > 10000 for p in s)
    assert all(all(p % q for q in range(2, int(p ** 0.5) + 1)) for p in s)
