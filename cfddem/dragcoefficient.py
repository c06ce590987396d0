"""Drag coefficient of one fixed obstacle: references, and the force measured in a run.

References (pure functions):

- :func:`haberman_sayre_fixed` — wall factor of a sphere held fixed on the axis of a circular
  tube in Poiseuille flow, ``F = 3 pi mu d V0 K(lambda)``, ``V0`` the centreline velocity,
  ``lambda = d/D`` (Haberman & Sayre 1958); :func:`haberman_sayre_moving` the one of a sphere
  moving along the axis of a tube of fluid at rest;
- :func:`clift_grace_weber` — the standard drag curve of a sphere (Clift, Grace & Weber 1978,
  Table 5.2), :func:`schiller_naumann` its simpler fit (:mod:`cfddem.closures`).

Measured forces:

- :func:`exchange_force` — the force the fluid exerts on a represented (unresolved) obstacle in
  vansDemFoam: the momentum it loses to the cells' implicit drag, ``sum rho V Ksl (U - Us)``;
- :func:`read_forces_dat` — the total force of OpenFOAM's ``forces`` function object (resolved
  obstacle: pressure + viscous stress integrated over the wall);
- :func:`drag_coefficient`, :func:`time_mean`.

Command line (run in the project environment)::

    python -m cfddem.dragcoefficient represented CASE --rho 1000 --u0 0.01 --d 0.01 [--from T]
    python -m cfddem.dragcoefficient resolved CASE --rho 1000 --u0 0.01 --d 0.01 [--from T]
    python -m cfddem.dragcoefficient inlet CASE --u0 0.01 --radius 0.02 [--profile poiseuille]

Each measuring command prints one ``Cd <value>`` line (the time mean from ``--from``).
"""
from __future__ import annotations

import argparse
import math
import re
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .closures import schiller_naumann_cd

# --- references -------------------------------------------------------------------------------

def _hs_denominator(lam: float) -> float:
    return 1 - 2.1050 * lam + 2.0865 * lam**3 - 1.7068 * lam**5 + 0.72603 * lam**6


def haberman_sayre_fixed(lam: float) -> float:
    """Wall factor K of a sphere fixed on the axis of a tube in Poiseuille flow.

    ``F = 3 pi mu d V0 K`` with ``V0`` the undisturbed centreline velocity and ``lam = d/D``:
    ``K = (1 - 2/3 lam^2 - 0.20217 lam^5)/(1 - 2.1050 lam + 2.0865 lam^3 - 1.7068 lam^5
    + 0.72603 lam^6)`` (Haberman & Sayre 1958; Stokes flow, accurate to lam ~ 0.6). The
    ``2/3 lam^2`` is Faxen's curvature term of the parabolic profile.
    """
    if not 0 <= lam < 1:
        raise ValueError(f"lam = d/D must be in [0, 1), got {lam!r}")
    return (1 - 2 / 3 * lam**2 - 0.20217 * lam**5) / _hs_denominator(lam)


def haberman_sayre_moving(lam: float) -> float:
    """Wall factor of a sphere moving along the axis of a tube of quiescent fluid.

    ``K = (1 - 0.75857 lam^5)/(1 - 2.1050 lam + 2.0865 lam^3 - 1.7068 lam^5 + 0.72603 lam^6)``
    (Haberman & Sayre 1958).
    """
    if not 0 <= lam < 1:
        raise ValueError(f"lam = d/D must be in [0, 1), got {lam!r}")
    return (1 - 0.75857 * lam**5) / _hs_denominator(lam)


def stokes_cd(re: float) -> float:
    """Unbounded Stokes drag coefficient 24/Re."""
    if re <= 0:
        raise ValueError(f"Re must be positive, got {re!r}")
    return 24.0 / re


def confined_stokes_cd(re: float, lam: float) -> float:
    """Drag coefficient of a sphere fixed in Poiseuille flow (Re and Cd on ``V0``, creeping flow)."""
    return stokes_cd(re) * haberman_sayre_fixed(lam)


#: ``Cd = 24/Re (1 + 0.15 Re^0.687)`` (Schiller & Naumann 1933), Re < 1000
schiller_naumann = schiller_naumann_cd


def clift_grace_weber(re: float) -> float:
    """Standard drag curve of a rigid sphere (Clift, Grace & Weber 1978, Table 5.2), Re <= 1.2e4."""
    if not 0 < re <= 1.2e4:
        raise ValueError(f"Re must be in (0, 1.2e4], got {re!r}")
    w = math.log10(re)
    if re < 0.01:
        return 3 / 16 + 24 / re
    if re <= 20:
        return 24 / re * (1 + 10 ** (-0.881 + 0.82 * w - 0.05 * w * w))
    if re <= 260:
        return 24 / re * (1 + 10 ** (-0.7133 + 0.6305 * w))
    if re <= 1500:
        return 10 ** (1.6435 - 1.1242 * w + 0.1558 * w * w)
    return 10 ** (-2.4571 + 2.5558 * w - 0.9295 * w * w + 0.1049 * w**3)


def poiseuille(r: np.ndarray, radius: float, u0: float) -> np.ndarray:
    """Axial velocity ``u0 (1 - r^2/R^2)`` of pipe flow with centreline velocity ``u0``."""
    r = np.asarray(r, float)
    return u0 * np.clip(1 - (r / radius) ** 2, 0.0, None)


# --- measured forces --------------------------------------------------------------------------

def drag_coefficient(force: float | np.ndarray, rho: float, u0: float, d: float) -> float | np.ndarray:
    """``F / (1/2 rho u0^2 pi d^2/4)``."""
    return np.asarray(force, float) / (0.5 * rho * u0**2 * math.pi * d**2 / 4)


def exchange_force(K: np.ndarray, U: np.ndarray, V: np.ndarray, rho: float,
                   Us: np.ndarray | None = None) -> np.ndarray:
    """Force of the fluid on the particles through the implicit drag: ``sum rho V K (U - Us)``.

    ``K`` is vansDemFoam's ``Ksl`` [1/s] (per unit fluid mass), ``U`` the cell velocities (n, 3),
    ``V`` the cell volumes, ``Us`` the cells' particle velocity (zero for frozen particles). This
    is what the fluid's momentum equation loses, whatever drag law produced ``K``.
    """
    K, V = np.asarray(K, float), np.asarray(V, float)
    U = np.asarray(U, float).reshape(-1, 3)
    slip = U if Us is None else U - np.asarray(Us, float).reshape(-1, 3)
    if not (len(K) == len(V) == len(slip)):
        raise ValueError(f"K, U, V lengths differ: {len(K)}, {len(slip)}, {len(V)}")
    return rho * (V * K) @ slip


def time_mean(t: Sequence[float], f: np.ndarray, t_from: float | None = None) -> np.ndarray:
    """Mean of samples ``f`` at times ``t >= t_from`` (trapezoidal over time; one sample: itself)."""
    t = np.asarray(t, float)
    f = np.asarray(f, float)
    keep = t >= (t_from if t_from is not None else -np.inf)
    if not keep.any():
        raise ValueError(f"no samples at t >= {t_from}")
    t, f = t[keep], f[keep]
    if len(t) == 1:
        return f[0]
    return np.trapezoid(f, t, axis=0) / (t[-1] - t[0])


_NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def read_forces_dat(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Times and total forces (n, 3) from a ``forces`` function object's ``force.dat``.

    OpenFOAM v1912 writes ``time (total) (pressure) (viscous)`` per line (brackets optional);
    the first three numbers after the time are the total force [N] (``rho rhoInf``).
    """
    t, F = [], []
    for line in Path(path).read_text().splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        nums = [float(x) for x in _NUM.findall(line)]
        if len(nums) < 4:
            continue
        t.append(nums[0])
        F.append(nums[1:4])
    if not t:
        raise ValueError(f"{path}: no force samples")
    return np.array(t), np.array(F)


# --- case helpers (need the OpenFOAM environment) ---------------------------------------------

def _times(case: Path) -> list[str]:
    out = []
    for p in case.iterdir():
        try:
            float(p.name)
        except ValueError:
            continue
        if p.is_dir() and (p / "U").exists():
            out.append(p.name)
    return sorted(out, key=float)


def represented_forces(case: Path, rho: float, t_from: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Exchange force of every written time of a vansDemFoam case (t >= t_from, t > 0)."""
    from foamlib import FoamFieldFile

    case = Path(case)
    times = [t for t in _times(case) if float(t) > 0 and (t_from is None or float(t) >= t_from - 1e-12)]
    if not times:
        raise ValueError(f"{case}: no written time with U at t >= {t_from}")
    if not (case / times[0] / "V").exists():
        subprocess.run(["postProcess", "-func", "writeCellVolumes", "-time", ",".join(times)],
                       cwd=case, check=True, capture_output=True)
    F = []
    for t in times:
        K = np.asarray(FoamFieldFile(case / t / "Ksl").internal_field, float)
        U = np.asarray(FoamFieldFile(case / t / "U").internal_field, float)
        V = np.asarray(FoamFieldFile(case / t / "V").internal_field, float)
        K = np.broadcast_to(K, V.shape) if K.ndim == 0 else K
        F.append(exchange_force(K, np.broadcast_to(U, (len(V), 3)), V, rho))
    return np.array([float(t) for t in times]), np.array(F)


def face_area_vectors(points: np.ndarray, faces: Sequence[Sequence[int]]) -> np.ndarray:
    """Area vectors of polygonal faces (triangles about the vertex mean, as OpenFOAM does)."""
    points = np.asarray(points, float)
    S = np.zeros((len(faces), 3))
    for i, f in enumerate(faces):
        v = points[np.asarray(f, int)]
        mid = v.mean(axis=0)
        S[i] = 0.5 * np.cross(v - mid, np.roll(v, -1, axis=0) - mid).sum(axis=0)
    return S


def momentum_balance(case: Path, time: str, wall: str = "pipeWall", axis: int = 2,
                     rho: float = 1000.0) -> dict[str, float]:
    """The obstacle force implied by the momentum balance of the whole domain at ``time``.

    ``F = rho (-sum_b p S - sum_b phi U + sum_wall tau_w |S|)`` along ``axis``, over every
    boundary face b (outward S; kinematic p, phi, and OpenFOAM's ``wallShearStress``, the
    wall's stress on the fluid, which must have been written for ``wall``). Steady flow, viscous
    stress on inlet and outlet neglected. Returns the terms [N] and ``force``.
    """
    from foamlib import FoamFieldFile, FoamFile

    case = Path(case)
    poly = case / "constant" / "polyMesh"
    points = np.asarray(FoamFile(poly / "points")[None], float)
    faces = FoamFile(poly / "faces")[None]
    boundary = {n: dict(d) for n, d in FoamFile(poly / "boundary")[None]}
    p_b = FoamFieldFile(case / time / "p").boundary_field
    U_b = FoamFieldFile(case / time / "U").boundary_field
    phi_b = FoamFieldFile(case / time / "phi").boundary_field
    tau_b = FoamFieldFile(case / time / "wallShearStress").boundary_field
    pressure = flux = shear = 0.0
    for name, d in boundary.items():
        start, n = int(d["startFace"]), int(d["nFaces"])
        if n == 0 or d.get("type") == "empty":
            continue
        S = face_area_vectors(points, faces[start:start + n])

        def values(bf, width, name=name, n=n):
            e = bf[name]
            v = np.asarray(e.get("value", np.zeros(width) if width > 1 else 0.0), float)
            return np.broadcast_to(v, (n, width) if width > 1 else (n,))
        pressure -= float(values(p_b, 1) @ S[:, axis])
        flux -= float(values(phi_b, 1) @ values(U_b, 3)[:, axis])
        if name == wall:
            shear += float(values(tau_b, 3)[:, axis] @ np.linalg.norm(S, axis=1))
    return {"pressure": rho * pressure, "momentum_flux": rho * flux, "wall_shear": rho * shear,
            "force": rho * (pressure + flux + shear)}


def write_inlet(case: Path, u0: float, radius: float, profile: str = "poiseuille",
                patch: str = "inlet", axis: int = 2) -> None:
    """Set ``0/U`` on ``patch`` to a Poiseuille profile (centreline ``u0``) or uniform ``u0``."""
    from foamlib import FoamFieldFile

    case = Path(case)
    if profile == "uniform":
        value: object = np.eye(3)[axis] * u0
    elif profile == "poiseuille":
        subprocess.run(["postProcess", "-func", "writeCellCentres", "-time", "0"],
                       cwd=case, check=True, capture_output=True)
        c = np.asarray(FoamFieldFile(case / "0" / "C").boundary_field[patch]["value"], float)
        r = np.hypot(*[c[:, i] for i in range(3) if i != axis])
        value = np.outer(poiseuille(r, radius, u0), np.eye(3)[axis])
        for f in ("C", "Cx", "Cy", "Cz"):
            (case / "0" / f).unlink(missing_ok=True)
    else:
        raise ValueError(f"profile must be poiseuille or uniform, got {profile!r}")
    FoamFieldFile(case / "0" / "U").boundary_field[patch]["value"] = value


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.dragcoefficient", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=("represented", "resolved", "inlet"))
    ap.add_argument("case", type=Path)
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--u0", type=float, required=True, help="reference (centreline) velocity")
    ap.add_argument("--d", type=float, default=0.01, help="obstacle diameter")
    ap.add_argument("--from", dest="t_from", type=float,
                    help="average from this time (default: the last sample only)")
    ap.add_argument("--axis", type=int, default=2, help="flow direction (0, 1, 2)")
    ap.add_argument("--radius", type=float, help="inlet: pipe radius")
    ap.add_argument("--profile", default="poiseuille", help="inlet: poiseuille or uniform")
    a = ap.parse_args(argv)
    if a.what == "inlet":
        write_inlet(a.case, a.u0, a.radius if a.radius else 0.0, a.profile, axis=a.axis)
        return 0
    if a.what == "represented":
        t, F = represented_forces(a.case, a.rho, a.t_from)
    else:
        dat = sorted(Path(a.case).glob("postProcessing/forces/*/force.dat"))
        if not dat:
            print(f"{a.case}: no postProcessing/forces/*/force.dat", file=sys.stderr)
            return 1
        t, F = read_forces_dat(dat[-1])
    cd = drag_coefficient(F[:, a.axis], a.rho, a.u0, a.d)
    if a.t_from is None:
        a.t_from = float(t[-1])
    mean = float(time_mean(t, cd, a.t_from))
    last = int(np.argmax(t >= (a.t_from if a.t_from is not None else -np.inf)))
    spread = float(np.ptp(cd[last:])) if len(cd[last:]) > 1 else 0.0
    print(f"samples {len(t)} from t = {t[last]:g} to {t[-1]:g}, Cd last {cd[-1]:.6g}, "
          f"range {spread:.3g}")
    print(f"Cd {mean:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
