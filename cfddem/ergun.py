"""Ergun's (1952) pressure drop of a packed bed, and the void fraction of a simple-cubic lattice:
the reference of cases/verification/ergunBed (its test and its Allrun's report).

    dP/L = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 / (eps^3 d),

U the superficial velocity, eps the bed's void fraction (from the lattice's geometry alone,
independent of the code).
"""
from __future__ import annotations

import math


def ergun_gradient(U: float, eps: float, d: float, rho: float, nu: float) -> float:
    """Pressure drop per bed length [Pa/m] at superficial velocity U [m/s]."""
    mu = rho * nu
    return (150 * mu * (1 - eps) ** 2 * U / (eps**3 * d**2)
            + 1.75 * rho * (1 - eps) * U**2 / (eps**3 * d))


def lattice_void_fraction(d: float, spacing: float) -> float:
    """Void fraction of spheres of diameter d on a simple-cubic lattice of that spacing."""
    return 1 - math.pi * d**3 / (6 * spacing**3)
