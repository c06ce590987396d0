"""cfddem.settling: the Schiller-Naumann settling ODE against closed forms."""
import math

import numpy as np
import pytest

from cfddem.closures import G
from cfddem.settling import schiller_naumann_ode, settling_errors


def test_terminal_velocity_1mm_glass_in_water():
    t, v, ut = schiller_naumann_ode(1e-3, 2500.0, 1000.0, 1e-6, 0.15, n=20_000)
    assert ut == pytest.approx(0.146, rel=0.01)
    assert v[0] == 0 and v[-1] < ut and v[-1] == pytest.approx(ut, rel=0.02)


def test_stokes_limit():
    # tiny sphere: Re -> 0, u_t = (rho_p - rho_f) g d^2 / (18 mu), v = u_t (1 - exp(-t/tau))
    d, rp, rf, nu = 1e-5, 2500.0, 1000.0, 1e-6
    t, v, ut = schiller_naumann_ode(d, rp, rf, nu, 1e-4, n=2000)
    stokes = (rp - rf) * G * d**2 / (18 * rf * nu)
    assert ut == pytest.approx(stokes, rel=3e-3)  # Re ~ 1e-3: SN correction ~ 1e-3
    tau = rp * d**2 / (18 * rf * nu)
    assert np.interp(tau, t, v) == pytest.approx(stokes * (1 - math.exp(-1)), rel=4e-3)


def test_errors_of_the_reference_itself_are_zero():
    ref = schiller_naumann_ode(1e-3, 2500.0, 1000.0, 1e-6, 0.1, n=2000)
    t, v, _ = ref
    term, hist = settling_errors(t[::100], v[::100], ref)
    assert hist < 1e-12 and term < 0.05
