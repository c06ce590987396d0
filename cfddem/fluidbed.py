"""A liquid-fluidized bed (cases/verification/fluidizedBed and bench/): its two checks.

1. Pressure drop. At steady fluidization the fluid carries the whole buoyant weight of the
   bed, whatever the drag law: the frictional pressure drop (inlet minus outlet pressure
   less the clear-fluid hydrostatic head) is
       dP_fr = N (pi/6) d^3 (rho_p - rho_f) g / A.
2. Expansion. The bed's mean void fraction, from the bed height H = 2 z_cm (particles
   spread uniformly over [0, H]), eps = 1 - N V_p / (A H), against Richardson & Zaki
   (1954), U / u_t = eps^n, with u_t the Schiller-Naumann terminal velocity and n from
   Khan & Richardson (1989): (4.8 - n) / (n - 2.4) = 0.043 Ar^0.57 (wall effects of the
   column not included; cfddem.closures.rz_exponent_khan_richardson). Semi-empirical
   (scatter of a few percent in eps): it judges the drag closure, not the solver."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .closures import (
    G,
    archimedes_number,
    richardson_zaki_void_fraction,
    rz_exponent_khan_richardson,
)
from .settling import terminal_velocity


def buoyant_weight_per_area(n: int, d: float, rho_p: float, rho_f: float, area: float,
                            g: float = G) -> float:
    """dP_fr of a fully fluidized bed [Pa]."""
    return n * math.pi / 6 * d**3 * (rho_p - rho_f) * g / area


def richardson_zaki(d: float, rho_p: float, rho_f: float, nu: float, U: float,
                    g: float = G) -> tuple[float, float, float]:
    """(eps, u_t, n) of a homogeneous bed at superficial velocity U: Richardson-Zaki with
    Khan & Richardson's exponent on the Archimedes number."""
    n = rz_exponent_khan_richardson(archimedes_number(d, rho_p, rho_f, nu, g))
    ut = terminal_velocity(d, rho_p, rho_f, nu, g)
    return richardson_zaki_void_fraction(U, ut, n), ut, n


def bed_void_fraction(z_cm: np.ndarray, n: int, d: float, area: float) -> np.ndarray:
    """Mean void fraction of a uniform bed from its centre-of-mass height."""
    return 1 - n * math.pi / 6 * d**3 / (area * 2 * np.asarray(z_cm))


def read_inlet_pressure(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, p) of the inletPressure function object (kinematic p, areaAverage)."""
    files = sorted((case / "postProcessing" / "inletPressure").glob("*/surfaceFieldValue*.dat"))
    if not files:
        raise FileNotFoundError(f"{case}: no postProcessing/inletPressure/*/surfaceFieldValue.dat")
    data = np.vstack([np.loadtxt(f, comments="#", ndmin=2) for f in files])
    return data[:, 0], data[:, 1]


def read_bed_height(case: Path, dt_dem: float) -> tuple[np.ndarray, np.ndarray]:
    """(t, z_cm) of dem/out/bed.txt (LIGGGHTS fix ave/time: step, centre-of-mass z)."""
    data = np.loadtxt(case / "dem" / "out" / "bed.txt", comments="#", ndmin=2)
    return data[:, 0] * dt_dem, data[:, 1]


def evaluate(case: Path, *, n: int, d: float, rho_p: float, rho_f: float, nu: float,
             width: float, length: float, U: float, dt_dem: float, t_from: float,
             g: float = G) -> dict:
    """The bed's checks, averaged over t >= t_from."""
    area = width * width
    t, p = read_inlet_pressure(case)
    keep = t >= t_from
    if keep.sum() < 10:
        raise ValueError(f"{case}: fewer than 10 pressure samples after t = {t_from}")
    dp_fr = rho_f * (p[keep].mean() - g * length)
    dp_th = buoyant_weight_per_area(n, d, rho_p, rho_f, area, g)
    tb, zc = read_bed_height(case, dt_dem)
    eps = float(bed_void_fraction(zc[tb >= t_from], n, d, area).mean())
    eps_rz, ut, n_rz = richardson_zaki(d, rho_p, rho_f, nu, U, g)
    # standard error of the mean pressure, from blocks of 50 samples (correlated noise)
    blocks = p[keep][: (keep.sum() // 50) * 50].reshape(-1, 50).mean(1)
    sem = rho_f * blocks.std(ddof=1) / math.sqrt(len(blocks)) if len(blocks) > 1 else math.nan
    return {"dp_fr": dp_fr, "dp_theory": dp_th, "dp_error": abs(dp_fr - dp_th) / dp_th,
            "dp_sem": sem, "eps_bed": eps, "eps_rz": eps_rz, "eps_error": abs(eps - eps_rz) / eps_rz,
            "u_t": ut, "n_rz": n_rz}
