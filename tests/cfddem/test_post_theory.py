"""1-D shallow-flow theory of a contraction: regime boundaries match the formulas."""

import numpy as np
import pytest

from cfddem.theory import (
    critical_ratio,
    froude_after_jump,
    jump_depth_ratio,
    jump_position,
    jump_ratio_boundary,
    predict,
    profile,
    smooth_depth,
)

FR = [1.2, 1.5, 2.0, 2.5, 3.0, 5.0]


@pytest.mark.parametrize("fr", FR)
def test_critical_ratio_formula(fr):
    assert critical_ratio(fr) == pytest.approx(fr * (3 / (2 + fr ** 2)) ** 1.5, rel=1e-15)
    # at B_crit the smooth supercritical flow is exactly critical at the throat
    p = profile(fr, float(critical_ratio(fr)) * (1 + 1e-9), n=11, state="supercritical")
    assert p["Fr"][-1] == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize("fr", FR)
def test_regime_boundaries(fr):
    bc, bj = float(critical_ratio(fr)), float(jump_ratio_boundary(fr))
    assert bc < bj < 1
    eps = 1e-6
    assert predict(fr, bc * (1 - eps)).regime == "reservoir"
    assert predict(fr, bc * (1 + eps)).regime == "jump"
    assert predict(fr, bj * (1 - eps)).regime == "jump"
    assert predict(fr, min(1.0, bj * (1 + eps))).regime == "supercritical"
    # the jump moves from the throat (x/L = 1) at B_crit to the entrance (x/L = 0) at B_jump
    assert jump_position(fr, bc * (1 + 1e-9))[1] == pytest.approx(1.0, abs=2e-3)  # ~sqrt(eps)
    assert jump_position(fr, bj * (1 - eps))[1] == pytest.approx(0.0, abs=2e-3)


# (Fr, b_c/b_0, regime) for subcritical inflow
SUB = [(0.5, 0.9, "subcritical"), (0.5, 0.5, "reservoir"), (0.9, 0.995, "subcritical"),
       (0.9, 0.99, "reservoir")]


@pytest.mark.parametrize("fr,ratio,regime", SUB)
def test_subcritical_inflow(fr, ratio, regime):
    assert predict(fr, ratio).regime == regime


@pytest.mark.parametrize("fr", FR)
def test_jump_relation_conserves_mass_and_momentum(fr):
    r = float(jump_depth_ratio(fr))
    assert r == pytest.approx((np.sqrt(1 + 8 * fr ** 2) - 1) / 2, rel=1e-15)
    h0, u0 = 1.0, fr            # g_n = 1
    h1, u1 = r, fr / r
    assert h0 * u0 ** 2 + h0 ** 2 / 2 == pytest.approx(h1 * u1 ** 2 + h1 ** 2 / 2, rel=1e-12)
    assert froude_after_jump(fr) == pytest.approx(u1 / np.sqrt(h1), rel=1e-12)


@pytest.mark.parametrize("fr,ratio", [(2.0, 0.75), (2.5, 0.65), (3.0, 0.5), (2.5, 0.38)])
def test_profiles_conserve_mass_and_energy(fr, ratio):
    p = profile(fr, ratio, n=51)
    q = p["b/b0"] * p["h/h0"] * p["u/u0"]
    np.testing.assert_allclose(q, 1.0, rtol=1e-9)
    e = p["h/h0"] + 0.5 * (fr * p["u/u0"]) ** 2
    pr = predict(fr, ratio)
    if pr.regime == "jump":         # energy is lost only at the jump
        before = p["x/L"] < pr.jump_position
        np.testing.assert_allclose(e[before], 1 + fr ** 2 / 2, rtol=1e-9)
        assert np.all(e[~before] < 1 + fr ** 2 / 2)
    assert p["Fr"][-1] == pytest.approx(1.0, abs=1e-6) or pr.regime == "supercritical"


def test_smooth_depth_branches():
    hs = smooth_depth(2.0, 1.0, 3.0, "super")
    hb = smooth_depth(2.0, 1.0, 3.0, "sub")
    assert hs == pytest.approx(1.0, rel=1e-9)             # upstream state of Fr = 2
    assert hb > (2.0 ** (2 / 3)) > hs
    assert np.isnan(smooth_depth(2.0, 0.5, 3.0, "super"))  # choked: no smooth solution


def test_paper_case_is_choked():
    """The chute paper's dry case (Fr 2.5, b_c/b_0 = 0.38) lies below B_crit: a reservoir."""
    p = predict(2.5, 0.38)
    assert p.regime == "reservoir" and p.b_crit == pytest.approx(0.5482, abs=1e-4)
