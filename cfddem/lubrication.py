"""Two equal spheres approaching head-on in liquid at rest, the Stokes lubrication force the
only one: the reference of cases/verification/lubricationPair (its test and its Allrun's report).

With F = -6 pi mu r*^2 v (1/h - 1/h_c) for a surface gap h < h_c (r* = d/4 for equal spheres,
Nguyen & Ladd 2002) and the reduced mass m/2, the approach speed as a function of the gap is

    v(h) = v0 - (12 pi mu r*^2 / m) [ln(h0/h) - (h0 - h)/h_c],

from v0 at the gap h0, valid until the pair has nearly stopped.
"""
from __future__ import annotations

import math

import numpy as np


def approach_speed(h: np.ndarray, v0: float, h0: float, hc: float, d: float, rho_p: float,
                   rho_f: float, nu: float) -> np.ndarray:
    """Approach speed [m/s] at the gaps h [m]."""
    r_star = d / 4
    m = rho_p * math.pi / 6 * d**3
    k = 12 * math.pi * rho_f * nu * r_star**2 / m
    return v0 - k * (np.log(h0 / np.asarray(h, float)) - (h0 - np.asarray(h, float)) / hc)
