"""Jam detection: a synthetic hopper that discharges, then bridges; one that drains; one that
clogs for a while and resumes."""

import json

import numpy as np
import pytest

from cfddem import bridging as B
from cfddem.dump import write_dump
from pp_synth import make_frame

D = 2e-3                                  # particle diameter
OPEN = (-0.005, 0.005)                    # opening in x; plane y = 0, flow towards -y
DT, EVERY = 1e-4, 500                     # frames every 0.05 s


def arch_and_pile():
    """Ids 1..6: a touching chain spanning the opening at y = D/2; ids 7..: a pile above it."""
    xa = np.array([-0.005, -0.003, -0.001, 0.001, 0.003, 0.005])
    arch = np.column_stack([xa, np.full(6, D / 2), np.zeros(6)])
    gx, gy = np.meshgrid(np.arange(-0.008, 0.0081, D), np.arange(0.004, 0.030, D))
    pile = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    return np.concatenate([arch, pile])


def hopper(schedule, n_frames=40, seed=0):
    """Frames where ``schedule(k)`` particles leave the pile (to y < 0) before frame k."""
    up = arch_and_pile()
    ids = np.arange(1, len(up) + 1)
    state = up.copy()
    gone = 0
    order = np.random.default_rng(seed).permutation(np.arange(6, len(up)))   # never the arch
    for k in range(n_frames):
        m = schedule(k)
        for j in order[gone:gone + m]:
            state[j, 1] = -0.02 - 0.001 * k       # fell through the opening
        gone += m
        yield make_frame(state.copy(), np.zeros_like(state), D / 2, k * EVERY,
                         box=[[-0.01, 0.01], [-0.05, 0.04], [-0.001, 0.001]], ids=ids)


OP = B.Opening(flow_axis=1, direction=-1.0, plane=0.0, lateral_axis=0, lo=OPEN[0], hi=OPEN[1])

# (schedule, expected jammed, expected jam time, expected transient clogs)
CASES = [
    (lambda k: 3 if 1 <= k <= 20 else 0, True, 1.0, 0),                 # bridges at t = 1.0 s
    (lambda k: 3 if 1 <= k <= 10 or k >= 25 else 0, False, None, 1),   # clog, resumes
    (lambda k: 500 if k == 1 else 0, False, None, 0),                   # pile drained: no jam
]


@pytest.mark.parametrize("schedule,jammed,t_jam,nclogs", CASES)
def test_detect_jam(tmp_path, schedule, jammed, t_jam, nclogs):
    p = tmp_path / "dump.hopper"
    write_dump(p, hopper(schedule))
    # the drained hopper keeps only the arch upstream: require more than the arch upstream
    res = B.detect_jam(str(p), DT, OP, window=0.3, min_upstream=10)
    assert res.jammed is jammed
    if jammed:
        assert res.t_jam == pytest.approx(t_jam)
        assert res.mass_before_jam == pytest.approx(60 * 2500 * np.pi / 6 * D ** 3, rel=1e-6)
        assert sorted(res.arch.ids.tolist()) == [1, 2, 3, 4, 5, 6]
        assert res.arch.centre[1] == pytest.approx(D / 2)
    transient = res.clogs[:-1] if jammed else res.clogs
    assert len(transient) == nclogs
    # mass is conserved: discharged + upstream at the end = initial
    n0 = len(arch_and_pile())
    assert res.series["n_discharged"].sum() + res.series["n_upstream"][-1] == n0


def test_bridging_command(tmp_path):
    p = tmp_path / "dump.hopper"
    write_dump(p, hopper(CASES[0][0]))
    out = tmp_path / "br"
    rc = B.main([str(p), "--dt", str(DT), "--flow-axis", "y", "--direction", "-1", "--plane", "0",
                 "--lateral-axis", "x", "--opening", *map(str, OPEN), "--window", "0.3",
                 "--min-upstream", "10", "--out", str(out)])
    assert rc == 0
    s = json.loads((out / "bridging.json").read_text())
    assert s["jammed"] and s["arch"]["n"] == 6
    assert s["arch"]["height_above_plane"] == pytest.approx(D / 2)
    assert (out / "arch.png").stat().st_size > 3000
    assert (out / "arch.csv").exists() and (out / "discharge.csv").exists()
