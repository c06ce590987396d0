"""Hindered settling of a homogeneous suspension in a fully periodic box
(cases/verification/homogeneousSettling): the mean slip velocity against two references.

1. The drag law itself (the exact check). At steady state every particle's drag carries its
   buoyant weight. In formulation B with ``archimedes`` buoyancy, libcoupling's drag on a
   particle is the formulation-A drag divided by eps (Zhou et al. 2010); for Di Felice (1994)
   that is ``di_felice_force(eps, slip)/eps``, so the slip of a homogeneous suspension solves
       di_felice_force(eps, slip, d, rho_f, nu) / eps = (pi/6) d^3 (rho_p - rho_f) g.
   The run's mean slip must equal that root: only the coupling's discretisation and the
   averaging separate the two.
2. Richardson & Zaki (the physics comparison): ``slip = u_t eps^(n-1)`` with Garside &
   Al-Dibouni's exponent on ``Re_t = u_t d/nu`` (:mod:`cfddem.closures`), ``u_t`` the isolated
   bead's terminal velocity with the same drag law at eps = 1 (Dallavalle's Cd for Di Felice), so
   that the comparison judges the law's voidage function, not its single-sphere curve. Di Felice
   is not Richardson-Zaki: the deviation is the law's, reported, not a solver error.

The run's slip is the fluid's mean interstitial velocity, sum(eps U V)/sum(eps V) (the
``fluidVelocity`` function object), minus the particles' mean velocity (dem/out/velocity.txt),
along gravity, averaged over the second half of the run (steady after the first tenth here).
"""
from __future__ import annotations

import math
import re
from collections.abc import Callable
from pathlib import Path

import numpy as np

from . import caselayer, diagnostics
from .closures import (
    G,
    di_felice_force,
    richardson_zaki_slip,
    rz_exponent_garside_al_dibouni,
)

CP, TP = "constant/couplingProperties", "constant/transportProperties"
#: fraction of the run before the averaging window (the transient is over by a tenth here)
SETTLED = 0.5
#: relative width of the bisection bracket's end
BISECT_TOL = 1e-12


def _di_felice_b(eps: float, slip: float, d: float, rho: float, nu: float) -> float:
    return di_felice_force(eps, slip, d, rho, nu) / eps


#: the drag on one particle [N] in formulation B, as libcoupling computes it, by force model
DRAG_FORCES_B: dict[str, Callable[[float, float, float, float, float], float]] = {
    "DiFelice": _di_felice_b,
}


def drag_force(name: str) -> Callable[[float, float, float, float, float], float]:
    if name not in DRAG_FORCES_B:
        raise ValueError(f"{CP}: forceModels/drag type {name}: no homogeneous-suspension "
                         f"reference here (known: {', '.join(sorted(DRAG_FORCES_B))})")
    return DRAG_FORCES_B[name]


def buoyant_weight(d: float, rho_p: float, rho_f: float, g: float = G) -> float:
    return math.pi / 6 * d**3 * (rho_p - rho_f) * g


def drag_law_slip(drag: str, eps: float, d: float, rho_p: float, rho_f: float, nu: float,
                  g: float = G) -> float:
    """The slip at which the drag law's force on a particle of a homogeneous suspension is its
    buoyant weight (bisection in log space; the force grows with the slip)."""
    f = drag_force(drag)
    w = buoyant_weight(d, rho_p, rho_f, g)
    lo, hi = 1e-12, 1e3
    while hi / lo - 1 > BISECT_TOL:
        mid = math.sqrt(lo * hi)
        if f(eps, mid, d, rho_f, nu) < w:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


def references(drag: str, eps: float, d: float, rho_p: float, rho_f: float, nu: float,
               g: float = G) -> dict[str, float]:
    """The drag law's slip, the isolated bead's u_t and Re_t, Garside & Al-Dibouni's n and the
    Richardson-Zaki slip."""
    ut = drag_law_slip(drag, 1.0, d, rho_p, rho_f, nu, g)
    re_t = ut * d / nu
    n = rz_exponent_garside_al_dibouni(re_t)
    return {"slip_drag": drag_law_slip(drag, eps, d, rho_p, rho_f, nu, g), "u_t": ut,
            "Re_t": re_t, "n": n, "slip_rz": richardson_zaki_slip(ut, eps, n)}


def random_suspension(n: int, box: float, d: float, seed: int,
                      max_tries: int = 1000) -> np.ndarray:
    """n non-overlapping spheres of diameter d placed uniformly at random in a periodic cube of
    side box (random sequential addition with the nearest-image distance): an (n, 3) array.
    Fails beyond the reach of sequential addition (about 0.38 solid fraction)."""
    rng = np.random.default_rng(seed)
    x = np.empty((n, 3))
    for i in range(n):
        for _ in range(max_tries):
            p = rng.uniform(0.0, box, 3)
            r = x[:i] - p
            r -= box * np.round(r / box)
            if not i or np.min(np.einsum("ij,ij->i", r, r)) >= d * d:
                x[i] = p
                break
        else:
            raise ValueError(f"random_suspension: no room for sphere {i + 1} of {n} "
                             f"(solid fraction {n * math.pi / 6 * d**3 / box**3:.3f})")
    return x


def read_particle_velocity(case: Path, dt_dem: float) -> tuple[np.ndarray, np.ndarray]:
    """(t, mean particle velocity [n, 3]) of dem/out/velocity.txt (fix ave/time: step vx vy vz)."""
    data = np.loadtxt(case / "dem" / "out" / "velocity.txt", comments="#", ndmin=2)
    return data[:, 0] * dt_dem, data[:, 1:4]


def read_fluid_velocity(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, mean interstitial fluid velocity [n, 3]) of postProcessing/fluidVelocity."""
    files = sorted((case / "postProcessing" / "fluidVelocity").glob("*/volFieldValue*.dat"))
    if not files:
        raise FileNotFoundError(f"{case}: no postProcessing/fluidVelocity/*/volFieldValue.dat")
    rows = []
    for f in files:
        for line in f.read_text().splitlines():
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in re.sub(r"[()]", " ", line).split()])
    a = np.asarray(rows)
    return a[:, 0], a[:, 1:4]


def box_volume(case: Path) -> float:
    """The fluid mesh's box volume from constant/polyMesh/points (ASCII)."""
    text = (case / "constant" / "polyMesh" / "points").read_text()
    num = r"([-+0-9.eE]+)"
    xyz = np.array(re.findall(rf"\(\s*{num}\s+{num}\s+{num}\s*\)", text), dtype=float)
    if not len(xyz):
        raise ValueError(f"{case}/constant/polyMesh/points: no ASCII points")
    return float(np.prod(xyz.max(axis=0) - xyz.min(axis=0)))


def evaluate(case: Path, settled: float = SETTLED) -> dict[str, object]:
    """The run's mean slip and both references, from the case's own dictionaries."""
    cp = caselayer.read(case / CP)
    tp = caselayer.read(case / TP)
    var = cp["dem"]["variables"]
    d, rho_p = float(var["dp"]), float(var["rhop"])
    rho_f, nu = float(tp["rho"]), float(tp["nu"])
    gvec = np.asarray(caselayer.read(case / "constant/g")["value"], float)
    g = float(np.linalg.norm(gvec))
    down = gvec / g
    drag = str(cp["forceModels"]["drag"]["type"])
    if str(cp.get("formulation", "A")) != "B":
        raise ValueError(f"{case / CP}: formulation: the reference is formulation B's drag")
    n_part = int(diagnostics.table(case)["particles"][-1])
    phi = n_part * math.pi / 6 * d**3 / box_volume(case)
    eps = 1 - phi
    tp_, vp = read_particle_velocity(case, float(cp["dem"]["timeStep"]))
    tf, uf = read_fluid_velocity(case)
    t_end = float(min(tp_[-1], tf[-1]))
    t_from = settled * t_end
    kp, kf = tp_ >= t_from, tf >= t_from
    # slip along gravity: the particles fall through the fluid (positive)
    vp_mean, uf_mean = vp[kp].mean(axis=0), uf[kf].mean(axis=0)
    slip = float((vp_mean - uf_mean) @ down)
    # steadiness: the two halves of the window
    half = t_from + 0.5 * (t_end - t_from)
    s1 = float((vp[kp & (tp_ < half)].mean(0) - uf[kf & (tf < half)].mean(0)) @ down)
    s2 = float((vp[tp_ >= half].mean(0) - uf[tf >= half].mean(0)) @ down)
    ref = references(drag, eps, d, rho_p, rho_f, nu, g)
    timing = diagnostics.timing(case)
    return {"phi": phi, "eps": eps, "particles": n_part, "drag": drag, "d": d, "rho_p": rho_p,
            "rho_f": rho_f, "nu": nu, "g": g, "t_from": t_from, "t_end": t_end,
            "slip_run": slip, "drift": (s2 - s1) / slip, "Re_p": eps * slip * d / nu,
            "error_drag": slip / ref["slip_drag"] - 1, "error_rz": slip / ref["slip_rz"] - 1,
            "drag_vs_rz": ref["slip_drag"] / ref["slip_rz"] - 1,
            "ranks": int(timing.get("ranks", 1)), "wall_s": float(timing.get("wallTime", 0.0)),
            **ref}


def slip_history(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, slip along gravity) at the fluid's samples, the particles' interpolated there."""
    cp = caselayer.read(case / CP)
    gvec = np.asarray(caselayer.read(case / "constant/g")["value"], float)
    down = gvec / np.linalg.norm(gvec)
    tp_, vp = read_particle_velocity(case, float(cp["dem"]["timeStep"]))
    tf, uf = read_fluid_velocity(case)
    vpd = np.interp(tf, tp_, vp @ down)
    return tf, vpd - uf @ down
