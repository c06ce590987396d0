"""Steady-state detection on synthetic series with known settling times."""

import numpy as np
import pytest

from cfddem.steady import detect_many, detect_steady, moving_average, slab_flux

T = np.linspace(0.0, 10.0, 201)


def rise(T_fill, noise, seed=0):
    rng = np.random.default_rng(seed)
    return 1000 * (1 - np.exp(-T / T_fill)) * (1 + noise * rng.normal(size=T.size))


# (series, rel_tol, expected steady time, tolerance [s]); None = not steady
CASES = [
    (rise(1.0, 0.0), 0.05, np.log(20.0), 0.3),          # e^{-t} < 5 %: t = ln 20
    (rise(0.5, 0.0), 0.02, 0.5 * np.log(50.0), 0.3),
    (rise(1.0, 0.01, 1), 0.05, np.log(20.0), 0.6),      # with 1 % noise
    (np.full(T.size, 7.0), 0.05, 0.0, 1e-12),           # steady from the start
    (100 + 10 * T, 0.05, None, 0),                      # a ramp never settles
    (rise(8.0, 0.0), 0.05, None, 0),                    # still filling at the end
]


@pytest.mark.parametrize("y,tol,expected,atol", CASES)
def test_detect_steady(y, tol, expected, atol):
    r = detect_steady(T, y, rel_tol=tol, window=5)
    if expected is None:
        assert not r.steady
    else:
        assert r.steady and r.t_steady == pytest.approx(expected, abs=atol)


def test_detect_many_takes_the_latest():
    t, res = detect_many(T, {"count": rise(1.0, 0.0), "flux": rise(0.5, 0.0)}, rel_tol=0.05)
    assert t == pytest.approx(np.log(20.0), abs=0.3)
    assert [r.name for r in res] == ["count", "flux"]
    t, _ = detect_many(T, {"count": rise(1.0, 0.0), "ramp": 1 + T})
    assert t is None


def test_moving_average_and_slab_flux():
    np.testing.assert_allclose(moving_average(np.arange(6.0), 3), [0, 0.5, 1, 2, 3, 4])
    s = np.array([0.09, 0.1, 0.105, 0.5])
    v = np.array([1.0, 2.0, 3.0, 4.0])
    m = np.ones(4)
    # slab of half-width 0.01 around 0.1: the first three particles, flux = 6 / 0.02
    np.testing.assert_allclose(slab_flux(s, v, m, np.array([0.1, 0.3]), 0.0101), [6 / 0.0202, 0])
