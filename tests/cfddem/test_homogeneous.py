"""cfddem/homogeneous.py: the references of the periodic hindered-settling case, against
formulas written out independently here (closures' single-sphere coefficients only)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from cfddem import closures as c
from cfddem import homogeneous as h

D, RHO_P, RHO_F = 1e-3, 2500.0, 1000.0


@pytest.mark.parametrize("nu", [3.776e-5, 1.262e-6])
def test_isolated_bead_is_the_dallavalle_terminal_velocity(nu):
    """At eps = 1 Di Felice is Dallavalle's sphere: 1/2 Cd rho (pi d^2/4) u^2 = buoyant weight."""
    u = h.drag_law_slip("DiFelice", 1.0, D, RHO_P, RHO_F, nu)
    drag = 0.5 * c.dallavalle_cd(u * D / nu) * RHO_F * math.pi * D**2 / 4 * u**2
    weight = math.pi / 6 * D**3 * (RHO_P - RHO_F) * c.G
    assert drag == pytest.approx(weight, rel=1e-9)


@pytest.mark.parametrize("eps", [0.9, 0.8, 0.7, 0.6])
def test_suspension_slip_balances_the_buoyant_weight_in_formulation_b(eps):
    """Formulation B: libcoupling's drag is the A-drag over eps, so at the root
    di_felice_force/eps is the buoyant weight; the slip falls as eps does (hindrance)."""
    nu = 1.262e-6
    s = h.drag_law_slip("DiFelice", eps, D, RHO_P, RHO_F, nu)
    weight = math.pi / 6 * D**3 * (RHO_P - RHO_F) * c.G
    assert c.di_felice_force(eps, s, D, RHO_F, nu) / eps == pytest.approx(weight, rel=1e-9)
    assert s < h.drag_law_slip("DiFelice", min(1.0, eps + 0.1), D, RHO_P, RHO_F, nu)


@pytest.mark.parametrize("eps,n", [(0.9, 4.8), (0.6, 3.0), (0.75, 2.4)])
def test_richardson_zaki_slip_is_the_fluidized_bed_slip(eps, n):
    """In a fluidized bed at rest the slip is U/eps with U = u_t eps^n (Richardson-Zaki's own
    void fraction inverted): the same slip as the settling suspension's u_t eps^(n-1)."""
    ut = 0.13
    U = ut * eps**n
    assert c.richardson_zaki_void_fraction(U, ut, n) == pytest.approx(eps, rel=1e-12)
    assert c.richardson_zaki_slip(ut, eps, n) == pytest.approx(U / eps, rel=1e-12)


def test_references_use_garside_al_dibouni_on_the_drag_laws_re_t():
    nu = 1.2619045978301355e-06
    r = h.references("DiFelice", 0.7, D, RHO_P, RHO_F, nu)
    assert r["Re_t"] == pytest.approx(r["u_t"] * D / nu)
    assert r["Re_t"] == pytest.approx(100, rel=1e-6)        # the case's inertial preset
    assert r["n"] == pytest.approx(c.rz_exponent_garside_al_dibouni(r["Re_t"]))
    assert r["slip_rz"] == pytest.approx(r["u_t"] * 0.7 ** (r["n"] - 1))


def test_unknown_drag_law_names_the_file_and_key():
    with pytest.raises(ValueError, match=r"constant/couplingProperties: forceModels/drag type "
                                         r"Beetstra.*DiFelice"):
        h.drag_law_slip("Beetstra", 0.7, D, RHO_P, RHO_F, 1e-6)


def test_random_suspension_has_no_overlap_across_the_periodic_faces():
    box, d, n = 0.011, 1e-3, 512            # solid fraction 0.2
    x = h.random_suspension(n, box, d, seed=3)
    assert x.shape == (n, 3) and (x >= 0).all() and (x < box).all()
    r = x[:, None, :] - x[None, :, :]
    r -= box * np.round(r / box)
    dist = np.sqrt((r**2).sum(-1)) + np.eye(n) * box
    assert dist.min() >= d
    np.testing.assert_array_equal(x, h.random_suspension(n, box, d, seed=3))


def test_random_suspension_too_dense_is_a_clear_error():
    with pytest.raises(ValueError, match="no room for sphere"):
        h.random_suspension(1000, 0.008, 1e-3, seed=1, max_tries=50)
