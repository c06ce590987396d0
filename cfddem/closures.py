"""The fluid-particle closures of the project's references, in one place (package, bench, tests).

Symbols: ``d`` particle diameter [m], ``rho`` fluid density [kg/m^3], ``nu`` kinematic viscosity
[m^2/s] (``mu = rho nu``), ``eps`` void fraction, ``slip`` the magnitude of the interstitial
slip velocity ``|u_f - v_p|`` [m/s], ``U`` a superficial velocity ``eps u_f`` [m/s].

* gravity: :data:`G`;
* single sphere: Schiller & Naumann (1933) drag coefficient and force;
* dense suspensions: Ergun (1952) pressure gradient and momentum-exchange coefficient,
  Wen & Yu (1966), Gidaspow (1994) (Ergun below ``eps = 0.8``, Wen-Yu above), Di Felice (1994)
  with Dallavalle's drag coefficient, the forms libcoupling's force models use;
* fluidized-bed expansion and hindered settling: Richardson & Zaki (1954), ``U/u_t = eps^n``
  (the slip of a settling suspension ``u_t eps^(n-1)``), with the exponent ``n``
  from a named correlation: Richardson & Zaki's own piecewise fit, Garside & Al-Dibouni (1977),
  Khan & Richardson (1989) or Rowe (1987). They differ by a few percent in ``n``; a reference
  says which one it uses.
"""
from __future__ import annotations

import math

#: magnitude of the gravitational acceleration [m/s^2] of every case (constant/g, the LIGGGHTS
#: inputs) and default of every reference that needs one
G = 9.81

#: Gidaspow's switch from Ergun to Wen-Yu (libcoupling's switchVoidFraction default)
GIDASPOW_SWITCH = 0.8
#: above this Reynolds number the Wen-Yu drag coefficient is the Newton-regime constant 0.44
WEN_YU_NEWTON_RE = 1000.0
WEN_YU_NEWTON_CD = 0.44


def _positive(name: str, value: float) -> float:
    if not value > 0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return value


# --- single sphere --------------------------------------------------------------------------

def schiller_naumann_cd(re: float) -> float:
    """``Cd = 24/Re (1 + 0.15 Re^0.687)`` (Schiller & Naumann 1933), Re < 1000."""
    _positive("Re", re)
    return 24.0 / re * (1 + 0.15 * re**0.687)


def schiller_naumann_drag(v: float, d: float, rho_f: float, nu: float) -> float:
    """Drag force [N] on a sphere at slip velocity v (same sign as v), Schiller-Naumann:
    ``3 pi mu d (1 + 0.15 Re^0.687) v``, ``Re = |v| d/nu`` (the Stokes drag times the
    correction, which is ``Cd Re/24``; defined at v = 0)."""
    re = abs(v) * d / nu
    return 3 * math.pi * rho_f * nu * d * (1 + 0.15 * re**0.687) * v


def archimedes_number(d: float, rho_p: float, rho_f: float, nu: float, g: float = G) -> float:
    """``Ar = d^3 (rho_p - rho_f) g / (rho_f nu^2)``."""
    return d**3 * (rho_p - rho_f) * g / (rho_f * nu**2)


# --- dense suspensions ----------------------------------------------------------------------

def ergun_gradient(U: float, eps: float, d: float, rho: float, nu: float) -> float:
    """Pressure drop per bed length [Pa/m] of a packed bed at superficial velocity U (Ergun 1952):
    ``150 mu (1-eps)^2 U/(eps^3 d^2) + 1.75 rho (1-eps) U^2/(eps^3 d)``."""
    mu = rho * nu
    return (150 * mu * (1 - eps) ** 2 * U / (eps**3 * d**2)
            + 1.75 * rho * (1 - eps) * U**2 / (eps**3 * d))


def ergun_beta(eps: float, slip: float, d: float, rho: float, nu: float) -> float:
    """Ergun's momentum-exchange coefficient per mixture volume [kg/(m^3 s)]:
    ``150 (1-eps)^2 mu/(eps d^2) + 1.75 (1-eps) rho slip/d``; in a fixed bed
    ``ergun_gradient = beta slip/eps`` with ``slip = U/eps``."""
    mu = rho * nu
    return 150 * (1 - eps) ** 2 * mu / (eps * d**2) + 1.75 * (1 - eps) * rho * slip / d


def wen_yu_cd(re: float) -> float:
    """Wen & Yu's drag coefficient on ``Re = eps rho slip d/mu``: Schiller-Naumann below
    Re = 1000, 0.44 above."""
    return schiller_naumann_cd(re) if re < WEN_YU_NEWTON_RE else WEN_YU_NEWTON_CD


def wen_yu_beta(eps: float, slip: float, d: float, rho: float, nu: float) -> float:
    """Wen & Yu (1966) momentum-exchange coefficient per mixture volume [kg/(m^3 s)]:
    ``0.75 Cd eps (1-eps) rho slip/d eps^-2.65``, Cd from :func:`wen_yu_cd`."""
    mu = rho * nu
    re = eps * rho * slip * d / mu
    return 0.75 * wen_yu_cd(re) * eps * (1 - eps) * rho * slip / d * eps**-2.65


def gidaspow_beta(eps: float, slip: float, d: float, rho: float, nu: float,
                  switch: float = GIDASPOW_SWITCH) -> float:
    """Gidaspow (1994): :func:`ergun_beta` below ``eps = switch``, :func:`wen_yu_beta` above
    (libcoupling's GidaspowErgunWenYu, DPMFoam's ErgunWenYuDrag)."""
    return (ergun_beta if eps < switch else wen_yu_beta)(eps, slip, d, rho, nu)


def dallavalle_cd(re: float) -> float:
    """Dallavalle's drag coefficient ``(0.63 + 4.8/sqrt(Re))^2`` (the one Di Felice uses)."""
    _positive("Re", re)
    return (0.63 + 4.8 / math.sqrt(re)) ** 2


def di_felice_chi(re: float) -> float:
    """Di Felice's (1994) voidage exponent ``chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)``."""
    _positive("Re", re)
    return 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(re)) ** 2)


def di_felice_force(eps: float, slip: float, d: float, rho: float, nu: float) -> float:
    """Drag force [N] on one particle, Di Felice (1994): ``1/2 Cd rho (pi d^2/4) (eps slip)^2
    eps^-chi``, Cd and chi on ``Re = eps slip d/nu`` (the superficial slip)."""
    re = eps * slip * d / nu
    return (0.5 * dallavalle_cd(re) * rho * math.pi * d**2 / 4 * (eps * slip) ** 2
            * eps ** -di_felice_chi(re))


# --- fluidized-bed expansion: Richardson & Zaki --------------------------------------------

def richardson_zaki_void_fraction(U: float, u_t: float, n: float) -> float:
    """Void fraction of a homogeneous bed at superficial velocity U (Richardson & Zaki 1954):
    ``U/u_t = eps^n``; ``u_t`` the terminal velocity (or Richardson-Zaki's ``u_i`` with
    :func:`richardson_zaki_wall_velocity`)."""
    return (U / u_t) ** (1 / n)


def richardson_zaki_slip(u_t: float, eps: float, n: float) -> float:
    """Mean slip velocity ``|u_f - v_p|`` of a homogeneous suspension settling in a closed
    vessel (zero net volume flux), Richardson & Zaki: the particles settle at ``u_t eps^n``, the
    fluid rises at ``(1-eps)/eps`` times that, so the slip is ``u_t eps^(n-1)``."""
    _positive("eps", eps)
    return u_t * eps ** (n - 1)


def richardson_zaki_wall_velocity(u_t: float, d: float, D: float) -> float:
    """Richardson & Zaki's wall-corrected intercept ``log10 u_i = log10 u_t - d/D`` (column
    diameter or width D)."""
    return u_t * 10.0 ** (-d / D)


def rz_exponent_richardson_zaki(re_t: float, d_over_D: float = 0.0) -> float:
    """Richardson & Zaki's (1954) own piecewise exponent on ``Re_t = u_t d/nu``, with the wall
    term ``d/D`` (0: no walls): 4.65 + 19.5 d/D (Re_t < 0.2), (4.35 + 17.5 d/D) Re_t^-0.03
    (< 1), (4.45 + 18 d/D) Re_t^-0.1 (< 200), 4.45 Re_t^-0.1 (< 500), 2.39 above."""
    _positive("Re_t", re_t)
    if re_t < 0.2:
        return 4.65 + 19.5 * d_over_D
    if re_t < 1:
        return (4.35 + 17.5 * d_over_D) * re_t**-0.03
    if re_t < 200:
        return (4.45 + 18 * d_over_D) * re_t**-0.1
    if re_t < 500:
        return 4.45 * re_t**-0.1
    return 2.39


def rz_exponent_garside_al_dibouni(re_t: float) -> float:
    """Garside & Al-Dibouni (1977): ``(5.1 - n)/(n - 2.7) = 0.1 Re_t^0.9``, ``Re_t = u_t d/nu``
    (n from 5.1 at creeping flow to 2.7 at high Re_t)."""
    x = 0.1 * re_t**0.9
    return (5.1 + 2.7 * x) / (1.0 + x)


def rz_exponent_khan_richardson(ar: float) -> float:
    """Khan & Richardson (1989): ``(4.8 - n)/(n - 2.4) = 0.043 Ar^0.57`` on the Archimedes
    number (:func:`archimedes_number`; n from 4.8 to 2.4), no wall effect."""
    k = 0.043 * ar**0.57
    return (4.8 + 2.4 * k) / (1 + k)


def rz_exponent_rowe(re_t: float) -> float:
    """Rowe (1987): ``n = (4.7 + 0.41 Re_t^0.75)/(1 + 0.175 Re_t^0.75)`` (4.7 to 2.34)."""
    x = re_t**0.75
    return (4.7 + 0.41 * x) / (1 + 0.175 * x)
