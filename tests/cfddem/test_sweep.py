"""cfddem.sweep statistics and early-stop logic (no runs)."""
from __future__ import annotations

import numpy as np
import pytest

from cfddem import sweep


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


def test_quiet_window_of_exactly_the_window_confirms(tmp_path):
    """A jam whose quiet period spans exactly ``window`` in the dumps (frames 5 ms apart at
    dt = 2.5e-6: t = step*dt is not exact in binary) is confirmed; the early stop waits
    STOP_MARGIN past the window, so the dumps always hold the whole window."""
    from cfddem import bridging as B
    from cfddem.dump import write_dump
    from pp_synth import make_frame
    d, dt, every = 4e-3, 2.5e-6, 2000
    arch = np.array([[-0.004, d / 2, 0], [0.0, d / 2, 0], [0.004, d / 2, 0]])   # spans +-4 mm
    faller = np.array([[0.0, 3 * d, 0]])
    k_cross, k_end = 472, 532                          # crossing seen at 2.36 s, last at 2.66 s

    def frames():
        for k in range(400, k_end + 1):
            f = faller if k < k_cross else faller - [0, 10 * d, 0]
            pos = np.concatenate([arch, arch + [0, d, 0], f])
            yield make_frame(pos, np.zeros_like(pos), d / 2, k * every,
                             box=[[-0.03, 0.03], [-0.05, 0.05], [-0.001, 0.001]],
                             ids=np.arange(1, len(pos) + 1))
    p = tmp_path / "dump.slot"
    write_dump(p, frames())
    op = B.Opening(1, -1.0, 0.0, 0, -0.004, 0.004)
    res = B.detect_jam(str(p), dt, op, window=0.3, min_upstream=2, require_arch=True)
    assert res.jammed and res.t_jam == pytest.approx(k_cross * every * dt)
    assert sweep.STOP_MARGIN >= 2 * every * dt


# outlet counts of the flow record, the balance row expected (index; -1: the last)
BALANCE_ROWS = [
    ([140, 144, 145, 145, 146], 3),    # last record printed on a crossing step: the one before
    ([140, 144, 145, 146, 146], 4),    # settled at the end: the last
    ([1, 2, 3], -1),                   # crossing at every record: nothing better than the last
    ([7], -1),
]


@pytest.mark.parametrize("removed,row", BALANCE_ROWS)
def test_balance_row_skips_a_crossing_step(removed, row):
    # LIGGGHTS counts a crossing particle at once and deletes it later: on the crossing step
    # it is both in the domain and removed (seen in a coupled w/d_p = 8 run: 5 + 146 of 150)
    assert sweep.balance_row({"n_removed": np.array(removed, dtype=float)}) == row
