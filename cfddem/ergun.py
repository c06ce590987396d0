"""The fixed bed of cases/verification/ergunBed, the reference of its test, its Allrun's report
and bench: a simple-cubic lattice of spheres whose void fraction follows from the geometry alone
(independent of the code), against Ergun's (1952) pressure drop
(:func:`cfddem.closures.ergun_gradient`),

    dP/L = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 / (eps^3 d),

U the superficial velocity.
"""
from __future__ import annotations

import math

#: the lattice the test and bench run: 16 layers of 8 x 8 spheres of D at spacing S, in a
#: fluid of density RHO and viscosity NU (a gas-like fluid: the Ergun terms of one order)
D, RHO, NU = 1e-3, 10.0, 1.5e-4
N_LAYERS, N_LAT = 16, 8
S = 0.98445e-3
L, W = N_LAYERS * S, N_LAT * S


def lattice_void_fraction(d: float, spacing: float) -> float:
    """Void fraction of spheres of diameter d on a simple-cubic lattice of that spacing."""
    return 1 - math.pi * d**3 / (6 * spacing**3)


#: the void fraction of that lattice
EPS = lattice_void_fraction(D, S)
