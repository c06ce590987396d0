"""cfddem.dragcoefficient: references against published values, force and Cd arithmetic."""
from __future__ import annotations

import math

import numpy as np
import pytest

from cfddem import dragcoefficient as dc

# (function, argument, expected, relative tolerance, source of the expected value)
REFERENCES = [
    (dc.haberman_sayre_fixed, 0.0, 1.0, 1e-15, "no wall: Stokes"),
    (dc.haberman_sayre_moving, 0.0, 1.0, 1e-15, "no wall: Stokes"),
    # first-order wall effect 1 + 2.105 lam (Faxen/Bohlin coefficient of the series' denominator)
    (dc.haberman_sayre_moving, 0.01, 1 + 2.105 * 0.01, 5e-4, "small lam: 1 + 2.105 lam"),
    # the closed form evaluated by hand at lam = 0.25
    (dc.haberman_sayre_fixed, 0.25,
     (1 - 2 / 3 * 0.0625 - 0.20217 * 0.25**5)
     / (1 - 2.1050 * 0.25 + 2.0865 * 0.25**3 - 1.7068 * 0.25**5 + 0.72603 * 0.25**6),
     1e-15, "closed form"),
    (dc.haberman_sayre_fixed, 0.25, 1.8978, 1e-4, "value at d/D = 0.25"),
    # Clift, Grace & Weber's curve and Schiller-Naumann agree to a few per cent
    (dc.clift_grace_weber, 400.0, 0.5930, 2e-3, "CGW Table 5.2 at Re 400"),
    (dc.schiller_naumann, 400.0, 24 / 400 * (1 + 0.15 * 400**0.687), 1e-15, "definition"),
    (dc.clift_grace_weber, 100.0, dc.schiller_naumann(100.0), 0.03, "CGW ~ SN at Re 100"),
    (dc.clift_grace_weber, 1e-3, 24e3 + 3 / 16, 1e-15, "Oseen at Re 0.001"),
    (dc.stokes_cd, 0.1, 240.0, 1e-15, "24/Re"),
]


@pytest.mark.parametrize("fn, arg, expected, tol, why", REFERENCES,
                         ids=[f"{r[0].__name__}-{r[1]}" for r in REFERENCES])
def test_reference_values(fn, arg, expected, tol, why):
    assert fn(arg) == pytest.approx(expected, rel=tol), why


def test_clift_grace_weber_is_continuous_at_its_range_limits():
    for re in (0.01, 20.0, 260.0, 1500.0):
        lo, hi = dc.clift_grace_weber(re * (1 - 1e-9)), dc.clift_grace_weber(re * (1 + 1e-9))
        assert lo == pytest.approx(hi, rel=0.02), re


def test_confined_stokes_cd():
    assert dc.confined_stokes_cd(0.1, 0.25) == pytest.approx(240 * dc.haberman_sayre_fixed(0.25))


@pytest.mark.parametrize("fn, bad", [(dc.haberman_sayre_fixed, 1.0), (dc.haberman_sayre_moving, -0.1),
                                     (dc.stokes_cd, 0.0), (dc.schiller_naumann, -1.0),
                                     (dc.clift_grace_weber, 2e4)])
def test_out_of_range_arguments_are_errors(fn, bad):
    with pytest.raises(ValueError):
        fn(bad)


def test_poiseuille_profile():
    r = np.array([0.0, 0.5, 1.0, 1.2])
    assert dc.poiseuille(r, 1.0, 2.0) == pytest.approx([2.0, 1.5, 0.0, 0.0])


def test_drag_coefficient_of_stokes_force_is_24_over_re():
    mu, d, u, rho = 1e-3, 0.01, 0.01, 1000.0
    F = 3 * math.pi * mu * d * u
    assert dc.drag_coefficient(F, rho, u, d) == pytest.approx(24 / (rho * u * d / mu))


def test_exchange_force_sums_rho_v_k_slip():
    K = np.array([1.0, 2.0, 0.0])
    V = np.array([1.0, 0.5, 3.0])
    U = np.array([[0, 0, 1.0], [1.0, 0, 2.0], [9, 9, 9]])
    F = dc.exchange_force(K, U, V, rho=10.0)
    assert F == pytest.approx([10.0, 0.0, 30.0])
    Us = np.array([[0, 0, 1.0], [0, 0, 0], [0, 0, 0]])
    assert dc.exchange_force(K, U, V, 10.0, Us) == pytest.approx([10.0, 0.0, 20.0])
    with pytest.raises(ValueError):
        dc.exchange_force(K[:2], U, V, 1.0)


def test_time_mean():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    f = np.array([10.0, 1.0, 3.0, 5.0])
    assert dc.time_mean(t, f, 1.0) == pytest.approx((2 + 4) / 2)
    assert dc.time_mean(t, f, 3.0) == pytest.approx(5.0)
    with pytest.raises(ValueError):
        dc.time_mean(t, f, 4.0)


def test_read_forces_dat(tmp_path):
    p = tmp_path / "force.dat"
    p.write_text("# Force\n# CofR : (0 0 0)\n# Time total_x total_y total_z ...\n"
                 "1\t(1.0 2.0 3e-1)\t(0.5 1 0)\t(0.5 1 0.3)\n"
                 "2 4 5 6 1 1 1 3 4 5\n")
    t, F = dc.read_forces_dat(p)
    assert t == pytest.approx([1, 2])
    assert F == pytest.approx(np.array([[1, 2, 0.3], [4, 5, 6]]))
    (tmp_path / "empty.dat").write_text("# nothing\n")
    with pytest.raises(ValueError):
        dc.read_forces_dat(tmp_path / "empty.dat")


def test_face_area_vectors():
    pts = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0], [0, 0, 1.0]])
    S = dc.face_area_vectors(pts, [[0, 1, 2, 3], [0, 1, 4], [3, 2, 1, 0]])
    assert S == pytest.approx(np.array([[0, 0, 2.0], [0, -1.0, 0], [0, 0, -2.0]]))
