"""cfddem.closures against published values, hand calculations and the correlations' limits."""
from __future__ import annotations

import math

import pytest

from cfddem import closures as c
from cfddem.dragcoefficient import clift_grace_weber

WATER = dict(rho=1000.0, nu=1e-6)
GLASS_1MM = dict(d=1e-3, rho_p=2500.0, rho_f=1000.0, nu=1e-6)


def test_g_is_standard_gravity_to_the_cases_precision():
    assert c.G == 9.81


@pytest.mark.parametrize("re, expected", [(1.0, 27.6), (100.0, 0.24 * (1 + 0.15 * 100**0.687))])
def test_schiller_naumann_cd_by_hand(re, expected):
    # Re = 1: 24 (1 + 0.15) = 27.6; Re = 100: 0.24 (1 + 0.15 * 23.71) = 1.0937
    assert c.schiller_naumann_cd(re) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("re, rel", [(1.0, 0.02), (100.0, 0.01), (500.0, 0.05)])
def test_schiller_naumann_fits_the_standard_drag_curve(re, rel):
    # Clift, Grace & Weber (1978) Table 5.2: 27.2 at Re = 1, 1.09 at Re = 100, 0.55 at 500;
    # Schiller-Naumann is within 5 % of it below Re ~ 800
    assert c.schiller_naumann_cd(re) == pytest.approx(clift_grace_weber(re), rel=rel)


def test_schiller_naumann_force_is_cd_times_dynamic_pressure():
    d, v = 1e-3, 0.05
    re = v * d / WATER["nu"]
    f = c.schiller_naumann_drag(v, d, WATER["rho"], WATER["nu"])
    assert f == pytest.approx(0.5 * c.schiller_naumann_cd(re) * WATER["rho"] * math.pi * d**2 / 4
                              * v**2, rel=1e-12)
    assert c.schiller_naumann_drag(-v, d, WATER["rho"], WATER["nu"]) == -f
    assert c.schiller_naumann_drag(0.0, d, WATER["rho"], WATER["nu"]) == 0.0
    with pytest.raises(ValueError, match="Re must be positive"):
        c.schiller_naumann_cd(0.0)


def test_ergun_by_hand():
    # d = 1 mm, eps = 0.4, water, U = 1 cm/s: viscous 150e-3 * 0.36 * 0.01/(0.064e-6) = 8437.5,
    # inertial 1.75e3 * 0.6 * 1e-4/(0.064e-3) = 1640.625 Pa/m
    assert c.ergun_gradient(0.01, 0.4, 1e-3, **WATER) == pytest.approx(10078.125, rel=1e-12)


@pytest.mark.parametrize("U, eps", [(1e-4, 0.36), (0.01, 0.4), (0.5, 0.45)])
def test_ergun_friction_factor(U, eps):
    # Ergun's (1952) correlating form: f_p = 150/Re_p + 1.75, with
    # f_p = (dP/L)(d/(rho U^2)) eps^3/(1 - eps), Re_p = rho U d/(mu (1 - eps))
    d, rho, nu = 2e-3, 1000.0, 1e-6
    f = c.ergun_gradient(U, eps, d, rho, nu) * d / (rho * U**2) * eps**3 / (1 - eps)
    re = U * d / (nu * (1 - eps))
    assert f == pytest.approx(150 / re + 1.75, rel=1e-12)


def test_ergun_beta_reproduces_the_bed_gradient():
    # the fixed bed's momentum balance (formulation A): dP/L = beta u/eps, u = U/eps
    U, eps, d = 0.01, 0.42, 1e-3
    beta = c.ergun_beta(eps, U / eps, d, **WATER)
    assert beta * (U / eps) / eps == pytest.approx(c.ergun_gradient(U, eps, d, **WATER), rel=1e-12)


def test_wen_yu_dilute_limit_is_the_single_sphere():
    # per particle F = beta V_p/(1 - eps) slip -> 1/2 Cd rho A slip^2 as eps -> 1
    d, slip, eps = 1e-3, 0.1, 1 - 1e-9
    f = c.wen_yu_beta(eps, slip, d, **WATER) * math.pi / 6 * d**3 / (1 - eps) * slip
    re = slip * d / WATER["nu"]
    single = 0.5 * c.schiller_naumann_cd(re) * WATER["rho"] * math.pi * d**2 / 4 * slip**2
    assert f == pytest.approx(single, rel=1e-6)
    assert c.wen_yu_cd(2000.0) == 0.44 and c.wen_yu_cd(999.0) == c.schiller_naumann_cd(999.0)


def test_gidaspow_switches_at_eps_08():
    args = (0.05, 1e-3, 1000.0, 1e-6)
    assert c.gidaspow_beta(0.79, *args) == c.ergun_beta(0.79, *args)
    assert c.gidaspow_beta(0.81, *args) == c.wen_yu_beta(0.81, *args)


def test_di_felice():
    # chi: 3.7 far from Re = 10^1.5, 3.7 - 0.65 = 3.05 at it (Di Felice 1994)
    assert c.di_felice_chi(10**1.5) == pytest.approx(3.05, rel=1e-12)
    assert c.di_felice_chi(1e-6) == pytest.approx(3.7, abs=1e-6)
    assert c.di_felice_chi(1e9) == pytest.approx(3.7, abs=1e-6)
    assert c.dallavalle_cd(1e12) == pytest.approx(0.63**2, rel=1e-4)
    assert c.dallavalle_cd(1.0) == pytest.approx(5.43**2, rel=1e-12)
    # eps = 1: the single sphere with Dallavalle's Cd
    d, slip = 1e-3, 0.1
    re = slip * d / WATER["nu"]
    assert c.di_felice_force(1.0, slip, d, **WATER) == pytest.approx(
        0.5 * c.dallavalle_cd(re) * WATER["rho"] * math.pi * d**2 / 4 * slip**2, rel=1e-12)
    # libcoupling's normalised form: F / (3 pi mu d eps slip) = Cd Re eps^-chi/24, Re on eps slip
    eps = 0.6
    re = eps * slip * d / WATER["nu"]
    f = c.di_felice_force(eps, slip, d, **WATER)
    mu = WATER["rho"] * WATER["nu"]
    assert f / (3 * math.pi * mu * d * eps * slip) == pytest.approx(
        c.dallavalle_cd(re) * re * eps ** -c.di_felice_chi(re) / 24, rel=1e-12)


@pytest.mark.parametrize("fn, low, high", [
    (c.rz_exponent_garside_al_dibouni, 5.1, 2.7),
    (c.rz_exponent_khan_richardson, 4.8, 2.4),
    (c.rz_exponent_rowe, 4.7, 0.41 / 0.175),
])
def test_rz_exponent_limits(fn, low, high):
    assert fn(1e-12) == pytest.approx(low, rel=1e-6)
    assert fn(1e14) == pytest.approx(high, rel=1e-3)
    values = [fn(x) for x in (1e-2, 1.0, 1e2, 1e4)]
    assert values == sorted(values, reverse=True), "n falls from the viscous to the inertial end"


def test_rz_exponent_richardson_zaki_1954_pieces():
    assert c.rz_exponent_richardson_zaki(0.1) == 4.65
    assert c.rz_exponent_richardson_zaki(0.1, d_over_D=0.1) == pytest.approx(4.65 + 1.95)
    assert c.rz_exponent_richardson_zaki(0.5) == pytest.approx(4.35 * 0.5**-0.03)
    assert c.rz_exponent_richardson_zaki(100.0) == pytest.approx(4.45 * 100**-0.1)
    assert c.rz_exponent_richardson_zaki(300.0) == pytest.approx(4.45 * 300**-0.1)
    assert c.rz_exponent_richardson_zaki(1e4) == 2.39


def test_the_named_exponents_of_1mm_glass_in_water():
    """The two correlations the project's references use, for the fluidized bed's beads: they
    differ by 11 %, which is why each reference names its own."""
    ar = c.archimedes_number(**GLASS_1MM)
    assert ar == pytest.approx(1e-9 * 1500 * 9.81 / (1000 * 1e-12))    # 14715
    n_kr = c.rz_exponent_khan_richardson(ar)
    # k = 0.043 * 14715^0.57 = 10.2 -> n = (4.8 + 2.4 k)/(1 + k) = 2.61
    assert n_kr == pytest.approx(2.615, abs=0.005)
    # Re_t = 146 (Schiller-Naumann terminal velocity 0.146 m/s): x = 0.1 * 146^0.9 = 8.93
    n_gad = c.rz_exponent_garside_al_dibouni(146.0)
    assert n_gad == pytest.approx(2.94, abs=0.005)
    assert c.richardson_zaki_void_fraction(0.03, 0.146, n_gad) == pytest.approx(0.584, abs=0.002)
    assert c.richardson_zaki_wall_velocity(0.146, 1e-3, 0.01) == pytest.approx(
        0.146 * 10**-0.1, rel=1e-12)


# The hand-computed rows of libcoupling's force-model table (tests/coupling/forceModels/
# test_force_tables.py): the Python closures are the same laws as the compiled models.
#   Fnorm_eps = F/(3 pi mu d eps |u|), Re = eps |u| d/nu;  Fnorm = beta_p/(3 pi mu d), Re = |u| d/nu
FORCE_TABLE = [
    ("DiFelice", 0.6, 1, 7.3015, 1e-4), ("DiFelice", 0.6, 10, 9.4929, 1e-4),
    ("DiFelice", 0.6, 100, 25.3523, 1e-4), ("DiFelice", 0.9, 10, 2.6722, 1e-4),
    ("DiFelice", 0.4, 50, 59.0618, 1e-4),
    ("SchillerNaumann", 1.0, 0.1, 1.03084, 1e-5), ("SchillerNaumann", 1.0, 1, 1.15, 1e-6),
    ("SchillerNaumann", 1.0, 10, 1.72961, 1e-5), ("SchillerNaumann", 1.0, 100, 4.54888, 1e-5),
    ("GidaspowErgunWenYu", 0.45, 1, 10.28241, 1e-5), ("GidaspowErgunWenYu", 0.45, 100, 19.90741, 1e-5),
    ("GidaspowErgunWenYu", 0.6, 10, 6.52778, 1e-5), ("GidaspowErgunWenYu", 0.85, 10, 2.54208, 1e-5),
    ("GidaspowErgunWenYu", 0.95, 1, 1.31149, 1e-5),
]


@pytest.mark.parametrize("model, eps, re, expected, tol", FORCE_TABLE,
                         ids=[f"{r[0]}-{r[1]}-{r[2]}" for r in FORCE_TABLE])
def test_closures_give_the_force_model_table(model, eps, re, expected, tol):
    d, rho, nu = 1e-3, 1000.0, 1e-6
    mu = rho * nu
    if model == "DiFelice":
        slip = re * nu / (eps * d)
        value = c.di_felice_force(eps, slip, d, rho, nu) / (3 * math.pi * mu * d * eps * slip)
    elif model == "SchillerNaumann":
        slip = re * nu / d
        value = c.schiller_naumann_drag(slip, d, rho, nu) / slip / (3 * math.pi * mu * d)
    else:
        slip = re * nu / d
        beta_p = c.gidaspow_beta(eps, slip, d, rho, nu) * math.pi / 6 * d**3 / (1 - eps)
        value = beta_p / (3 * math.pi * mu * d)
    assert value == pytest.approx(expected, rel=tol)
