"""A single sphere settling from rest in a liquid at rest, Schiller-Naumann drag:
    m dv/dt = (m - rho_f V) g - 3 pi mu d (1 + 0.15 Re^0.687) v,
integrated with RK4; the terminal velocity by bisection on the force balance.
The reference of tests/cases/verification/test_settlingSphere.py and bench/."""
from __future__ import annotations

import math

import numpy as np

from .closures import G, schiller_naumann_drag


def terminal_velocity(d: float, rho_p: float, rho_f: float, nu: float, g: float = G) -> float:
    """Terminal settling velocity by bisection on weight - buoyancy = drag."""
    V = math.pi / 6 * d**3
    w = (rho_p - rho_f) * V * g
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if w > schiller_naumann_drag(mid, d, rho_f, nu) else (lo, mid)
    return 0.5 * (lo + hi)


def schiller_naumann_ode(d, rho_p, rho_f, nu, t_end, n=200_000, g=G):
    """Velocity history (t, v(t)), v positive downwards, and the terminal velocity."""
    V = math.pi / 6 * d**3
    m = rho_p * V

    def acc(v):
        return ((m - rho_f * V) * g - schiller_naumann_drag(v, d, rho_f, nu)) / m

    dt = t_end / n
    t = np.linspace(0, t_end, n + 1)
    v = np.zeros(n + 1)
    for i in range(n):
        k1 = acc(v[i]); k2 = acc(v[i] + 0.5 * dt * k1)
        k3 = acc(v[i] + 0.5 * dt * k2); k4 = acc(v[i] + dt * k3)
        v[i + 1] = v[i] + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return t, v, terminal_velocity(d, rho_p, rho_f, nu, g)


def settling_errors(t_sim, v_sim, ref):
    """(terminal error, history error) of a simulated history against
    ref = schiller_naumann_ode(...), both relative to the terminal velocity."""
    t, v, ut = ref
    terminal = abs(v_sim[-1] - ut) / ut
    history = float(np.max(np.abs(v_sim - np.interp(t_sim, t, v))) / ut)
    return terminal, history
