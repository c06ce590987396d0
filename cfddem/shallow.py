"""Width-averaged shallow granular flow along the contraction chute (1-D finite volumes, numpy).

Model (chute-aligned: ``z`` along the floor, depth ``h`` normal to it, channel width ``b(z)``;
Savage--Hutter / Vreman et al. 2007 depth averaging, then averaged across the width)::

    d(b h)/dt + d(b h u)/dz = 0
    d(b h u)/dt + d(b (h u^2 + g_n h^2/2))/dz = g_n h^2/2 db/dz + b h (g sin(phi) - mu g_n sgn(u))

with ``g_n = g cos(phi)`` (hydrostatic normal stress), the driving ``g sin(phi)`` and a basal
friction coefficient ``mu``: ``none``; ``coulomb`` (constant ``mu``, default ``tan(phi)``: the
natural slope, friction balancing gravity as :mod:`cfddem.theory` assumes); ``pouliquen``
(Pouliquen 1999, Pouliquen & Forterre 2002: ``tan(theta_stop(h)) = tan d1 + (tan d2 - tan d1) /
(1 + h/(A d))``, flowing rule ``Fr = beta h/h_stop - gamma``, so ``mu(h, Fr) = tan d1 + (tan d2 -
tan d1) / (1 + beta h / (A d (Fr + gamma)))`` with ``Fr = u/sqrt(g_n h)``; below ``Fr + gamma =
beta`` it is ``mu_stop(h)``, i.e. ``mu_start = mu_stop``). Friction is Coulomb-like: applied
implicitly, it stops a cell but never reverses it, so material at rest stays at rest while the
net force is below ``mu g_n h`` (bores arrest, deposits hold).

Numerics: cell averages of ``h`` and ``q = h u`` per unit width, conserved as ``b_i h_i`` and
``b_i q_i`` (``b_i`` the exact cell mean of the piecewise-linear ``b``); MUSCL-Hancock: MC-limited
slopes of the surface ``eta = h + B`` (``B = -z tan(phi)``, the slope written as a virtual bed)
and of ``u``, a half-step predictor with all sources and the friction, HLL fluxes (two-rarefaction
wave speeds, dry fronts ``u -/+ 2c``) times the face width, and the width and slope sources
discretised so that the pressure fluxes balance them exactly for a lake at rest (``u = 0``,
``eta`` constant, any ``b(z)``): well-balanced; CFL 0.8. Friction is implicit (Pouliquen's by
Newton on the end-of-step ``mu``) and a face between two cells at rest whose surface step is
within the static friction carries no flux, so a deposit does not creep. Mass is conserved to
round-off: ``sum b_i h_i dz`` changes only by the boundary fluxes, which are accumulated.

Steady profiles (:meth:`Model.run_steady`): march in time from an initial state (``dry``: the
empty chute, as in the DEM; ``inflow``; ``filled``: blocked, at rest) until the residual (the
relative change per transit time) is below a tolerance; once the transient has passed and the
profile holds no jump, Newton on the step's fixed point skips the slow settling of a reservoir
(seconds of flow time) and marching confirms it.

Boundaries: inlet ``gate`` (the solid flux is imposed exactly; the gate state itself while the
flow inside is supercritical, or subcritical but shallower than the gate jet's conjugate depth
-- the jump is pushed downstream --; else the gate is drowned, a bore has reached it: the flux
and the outgoing Riemann invariant ``u - 2c``; at most critical depth when a subcritical gate
state meets accelerating flow), ``wall``, ``transmissive``; outlet ``free`` (transmissive when
supercritical, a free overfall -- critical depth from ``u + 2c`` -- when subcritical: the flow
leaves freely at the chute's end, with exit ``outlet`` the contraction's, as in the theory),
``wall``, ``transmissive``, ``depth`` (an imposed subcritical depth).

Exit wedges (:class:`Channel` ``exit="wedges"``): past the wedges' blunt back faces the width
jumps from ``b_c`` back to ``b_0``, a sudden widening, which a width-averaged model cannot
resolve (the jet leaving the throat spreads over a few widths; what fills the corners behind
the back faces is a 2-D question). The model's choice: the step sits on the cell face nearest
the contraction's end (within dz/2), that face has the throat's width, the cells past it
``b_0`` (the material fills the full width at once), and the back faces push on the flow with
the hydrostatic pressure ``g_n h_s^2/2 (b_0 - b_c)`` of the corners' level ``h_s``, the lower of
the throat's depth ``h_1`` and the wide side's ``h_2``. A subcritical flow deepens past the step,
so ``h_s = h_1``: Borda--Carnot's widening, ``b_c h_1 u_1^2 + b_0 g_n h_1^2/2 = b_0 (h_2 u_2^2 +
g_n h_2^2/2)``; a supercritical jet drops, so ``h_s = h_2``: ``b_c (h_1 u_1^2 + g_n h_1^2/2) +
(b_0 - b_c) g_n h_2^2/2 = b_0 (h_2 u_2^2 + g_n h_2^2/2)``. Either loses energy (Borda's level
would feed a supercritical jet energy), mass passes the step exactly, and a lake at rest stays
at rest (both levels are its own).

Regimes of a (steady) profile (:func:`classify`): ``supercritical`` (smooth, no jump),
``jump-contraction`` / ``jump-upstream`` / ``jump-downstream`` (a steady jump, Fr from above 1
to below 1, in the contraction, upstream of it or downstream of it), ``reservoir`` (choked: the
bore travelled to the inlet, which is subcritical and deeper than the gate state), and
``subcritical`` (subcritical without a raised inlet).

Inflow from the chute's sluice gate: a stream of depth ``h_gate``, velocity ``U_in`` and solid
fraction ``alpha_in`` carries the solid flux ``alpha_in U_in h_gate`` per width; the model's
layer has the solid fraction ``alphaBulk`` (constants file), so its volume flux is
``q = alpha_in U_in h_gate / alphaBulk``, at ``U_in`` (``keep velocity``, depth ``q/U_in``) or at
depth ``h_gate`` (``keep depth``).

The constants (friction laws, ``alphaBulk``) are read from ``cfddem/data/shallowProperties``
(OpenFOAM dictionary syntax, read with foamlib): **uncalibrated literature defaults**,
placeholders until calibrated from the project's DEM.

Command (defaults: the chute paper's Fig. 4 chute, all three friction laws; ``--geometry``: a
chute case's own, e.g. one set up with its paper preset, exit wedges)::

    python -m cfddem.shallow --out post/shallow
    python -m cfddem.shallow --preset chute-dry --friction coulomb --cells 400 --out dry
    python -m cfddem.shallow --geometry cases/chuteSlurry --friction pouliquen --out wet
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .closures import G

DATA = Path(__file__).resolve().parent / "data"
CONSTANTS = DATA / "shallowProperties"
LAWS = ("none", "coulomb", "pouliquen")
REGIMES = ("supercritical", "jump-contraction", "jump-upstream", "jump-downstream",
           "reservoir", "subcritical")
INLETS = ("gate", "wall", "transmissive")
OUTLETS = ("free", "wall", "transmissive", "depth")
LIMITERS = ("minmod", "mc", "none")
EXITS = ("outlet", "straight", "wedges")    # what follows the contraction (cfddem.meshes.chute.EXITS)
GEOMETRY = Path("dem/mesh/geometry.json")   # a chute case's geometry, written with its mesh
H_GATE = 0.011       # the chute paper's gate opening [m], the inflow depth without a geometry
ROUND_OFF = 1e-12    # relative: a position within this of the contraction's end is at it
DRY = 1e-10          # a cell shallower than this times the depth scale is dry (no velocity)
T_MAX_TRANSITS = 200.0   # run_steady's default give-up time, in transit times of the inflow
Q_FLOOR = 1e-3       # the flux scale is at least this times that of critical flow at the
                     # depth scale, so a chute at rest has a finite relative residual
FD_STEP = 1e-7       # relative finite-difference step of Newton's Jacobian (~ sqrt(round-off))
FR_BAND = 0.05       # |Fr - 1| below this is critical, neither side of 1 (jumps, regimes)
STENCIL = 5          # cells one step reaches (two either side): Jacobian columns this far
                     # apart do not interact, so they are perturbed together


# ---------------------------------------------------------------------------------- geometry
@dataclass(frozen=True)
class Channel:
    """The chute's plan: width ``b0`` up to ``contraction_start``, linear to ``ratio b0`` over
    ``contraction_length``, then ``exit`` to ``length`` (SI; ``phi`` in degrees), as
    :class:`cfddem.meshes.chute.Chute`: ``outlet`` (the contraction ends at the outlet), ``straight``
    (width ``ratio b0`` to the outlet) or ``wedges`` (the converging walls are wedges whose
    blunt back faces end the contraction: the width jumps back to ``b0`` there). None: ``outlet``
    when the contraction ends at ``length``, else ``straight``. How the model takes the wedges'
    step: the module docstring, "Exit wedges".
    """

    length: float
    b0: float
    ratio: float
    contraction_start: float
    contraction_length: float
    phi: float = 0.0
    exit: str | None = None

    def __post_init__(self) -> None:
        for k in ("length", "b0", "ratio", "contraction_length"):
            v = getattr(self, k)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{k}: must be > 0, got {v!r}")
        if self.ratio > 1:
            raise ValueError(f"ratio: b_c/b_0 must be <= 1, got {self.ratio!r}")
        if not (math.isfinite(self.contraction_start) and self.contraction_start >= 0):
            raise ValueError(f"contraction_start: must be >= 0, got {self.contraction_start!r}")
        if self.z_end > self.length * (1 + ROUND_OFF):
            raise ValueError(f"contraction_start: the contraction ends at z = {self.z_end:g} m, "
                             f"past the chute's end ({self.length:g} m)")
        if not (math.isfinite(self.phi) and 0 <= self.phi < 90):
            raise ValueError(f"phi: must be in [0, 90) degrees, got {self.phi!r}")
        at_outlet = self.length - self.z_end <= ROUND_OFF * self.length
        if self.exit is None:
            object.__setattr__(self, "exit", "outlet" if at_outlet else "straight")
        elif self.exit not in EXITS:
            raise ValueError(f"exit: must be one of {', '.join(EXITS)}, got {self.exit!r}")
        elif self.exit == "outlet" and not at_outlet:
            raise ValueError(f"exit: outlet ends the contraction at the chute's end "
                             f"({self.length:g} m), but it ends at z = {self.z_end:g} m")
        elif self.exit != "outlet" and at_outlet:
            raise ValueError(f"exit: {self.exit} needs a section past the contraction, which "
                             f"ends at the chute's end ({self.length:g} m)")

    @property
    def bc(self) -> float:
        return self.ratio * self.b0

    @property
    def z_start(self) -> float:
        return self.contraction_start

    @property
    def z_end(self) -> float:
        return self.contraction_start + self.contraction_length

    @property
    def b_after(self) -> float:
        """Width past the contraction's end: ``b0`` behind the wedges, else ``bc``."""
        return self.b0 if self.exit == "wedges" else self.bc

    def width(self, z: np.ndarray | float) -> np.ndarray:
        """b(z) [m] (the same law as :meth:`cfddem.meshes.chute.Chute.half_width` times two); at the
        wedges' back faces (to round-off) the throat's ``bc``."""
        z = np.asarray(z, float)
        s = np.clip((z - self.z_start) / self.contraction_length, 0.0, 1.0)
        b = self.b0 + s * (self.bc - self.b0)
        if self.exit == "wedges":
            b = np.where(z > self.z_end + ROUND_OFF * self.length, self.b0, b)
        return b

    def _integral(self, z: np.ndarray) -> np.ndarray:
        """int_0^z b dz (exact for the piecewise-linear b and the wedges' step)."""
        z = np.asarray(z, float)
        s = np.clip(z - self.z_start, 0.0, self.contraction_length)
        slope = (self.bc - self.b0) / self.contraction_length
        return (self.b0 * np.minimum(z, self.z_start) + self.b0 * s + 0.5 * slope * s ** 2
                + self.b_after * np.maximum(z - self.z_end, 0.0))

    def mean_width(self, z_lo: np.ndarray, z_hi: np.ndarray) -> np.ndarray:
        """Exact mean of b over [z_lo, z_hi] (cell widths across the kinks and the step)."""
        return (self._integral(z_hi) - self._integral(z_lo)) / (np.asarray(z_hi) - z_lo)

    @classmethod
    def from_chute(cls, chute: Any) -> Channel:
        """From a :class:`cfddem.meshes.chute.Chute` (its b_0, b_c/b_0, contraction, inclination and
        exit)."""
        return cls(float(chute.length), float(chute.width), float(chute.exit_ratio),
                   float(chute.z_contraction_start), float(chute.contraction_length),
                   float(chute.inclination), str(chute.exit_kind))

    @classmethod
    def preset(cls, name: str) -> Channel:
        """One of :data:`cfddem.meshes.chute.PRESETS` (``chute-wet`` = the paper's Fig. 4 box)."""
        from cfddem.meshes.chute import PRESETS, Chute
        if name not in PRESETS:
            raise ValueError(f"unknown chute preset {name!r} (have: {', '.join(PRESETS)})")
        return cls.from_chute(Chute(**PRESETS[name]))  # type: ignore[arg-type]

    @classmethod
    def from_geometry(cls, path: str | Path) -> Channel:
        """From the geometry a chute case's mesh was made of: ``dem/mesh/geometry.json``
        (:func:`cfddem.meshes.build.make`), or a case folder holding it."""
        return cls.from_chute(read_chute(path)[0])


def read_chute(path: str | Path) -> tuple[Any, Path]:
    """The :class:`cfddem.meshes.chute.Chute` of a ``geometry.json`` (or of a case folder's
    ``dem/mesh/geometry.json``) and the file read; errors name the file and the key."""
    from cfddem.meshes.chute import Chute
    p = Path(path)
    if p.is_dir():
        p = p / GEOMETRY
    if not p.is_file():
        raise FileNotFoundError(f"no chute geometry {p} (a case's {GEOMETRY}, written when its "
                                "mesh is made)")
    try:
        geo = json.loads(p.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{p}: not JSON ({exc})") from None
    if not isinstance(geo, dict) or not isinstance(geo.get("parameters"), dict):
        raise ValueError(f"{p}: parameters: missing (not a geometry file of cfddem.meshes.build)")
    if geo.get("family", "Chute") != "Chute":
        raise ValueError(f"{p}: family: {geo['family']!r} is not a chute")
    par = geo["parameters"]
    unknown = sorted(set(par) - {f.name for f in dataclasses.fields(Chute)})
    if unknown:
        raise ValueError(f"{p}: parameters: unknown key(s) {', '.join(unknown)}")
    try:
        return Chute(**par), p
    except ValueError as exc:
        raise ValueError(f"{p}: parameters/{exc}") from None


# ---------------------------------------------------------------------------------- friction
@dataclass(frozen=True)
class Friction:
    """Basal friction: ``none``, ``coulomb`` (constant ``mu``) or ``pouliquen`` (angles in deg)."""

    law: str = "none"
    mu: float = 0.0
    delta1: float = 20.9
    delta2: float = 32.76
    A: float = 1.3
    d_p: float = 1.0e-3
    beta: float = 0.136
    gamma: float = 0.0

    def __post_init__(self) -> None:
        if self.law not in LAWS:
            raise ValueError(f"friction law must be one of {', '.join(LAWS)}, got {self.law!r}")
        if self.law == "coulomb" and not (math.isfinite(self.mu) and self.mu >= 0):
            raise ValueError(f"mu: must be >= 0, got {self.mu!r}")
        if self.law == "pouliquen":
            if not 0 < self.delta1 < self.delta2 < 90:
                raise ValueError(f"need 0 < delta1 < delta2 < 90 deg, got {self.delta1!r}, "
                                 f"{self.delta2!r}")
            for k in ("A", "d_p", "beta"):
                if not (getattr(self, k) > 0):
                    raise ValueError(f"{k}: must be > 0, got {getattr(self, k)!r}")
            if not self.gamma >= 0:
                raise ValueError(f"gamma: must be >= 0, got {self.gamma!r}")

    @property
    def tan1(self) -> float:
        return math.tan(math.radians(self.delta1))

    @property
    def tan2(self) -> float:
        return math.tan(math.radians(self.delta2))

    def mu_stop(self, h: np.ndarray | float) -> np.ndarray:
        """tan(theta_stop(h)) = tan d1 + (tan d2 - tan d1)/(1 + h/(A d))."""
        return self.tan1 + (self.tan2 - self.tan1) / (1.0 + np.asarray(h, float)
                                                      / (self.A * self.d_p))

    def h_stop(self, phi: float) -> float:
        """Deposit depth on a slope phi [deg] (inf below delta1, 0 above delta2)."""
        t = math.tan(math.radians(phi))
        if t <= self.tan1:
            return math.inf
        if t >= self.tan2:
            return 0.0
        return self.A * self.d_p * (self.tan2 - t) / (t - self.tan1)

    def coefficient(self, h: np.ndarray, fr: np.ndarray) -> np.ndarray | float:
        """mu(h, Fr), Fr = |u|/sqrt(g_n h)."""
        if self.law == "none":
            return 0.0
        if self.law == "coulomb":
            return self.mu
        x = np.maximum(np.asarray(fr, float) + self.gamma, self.beta)
        return self.tan1 + (self.tan2 - self.tan1) / (
            1.0 + self.beta * np.asarray(h, float) / (self.A * self.d_p * x))

    def implicit(self, qs: np.ndarray, h: np.ndarray, dt: float, gn: float,
                 iterations: int = 2, offset: np.ndarray | float = 0.0) -> np.ndarray:
        """|q| after the friction of a step, implicitly: the root x in [0, qs] of
        ``x + dt g_n h mu(h, x / (h sqrt(g_n h))) = qs``, or 0 where the static ``mu(h, 0)``
        holds the cell. mu grows with Fr and is concave in it, so the root is unique and
        Newton from the explicit guess ``qs - dt g_n h mu(qs)`` (left of it) converges
        monotonically (two iterations: round-off for steps of the CFL size). Evaluating mu at
        the end of the step matters: an explicit mu misses a steady uniform state by
        O(dt g sin(phi) / u), which is not small. ``offset`` is a friction coefficient added
        to the law's (the side walls' ``mu_w h/b``), constant over the step."""
        t1, d, beta, gamma = self.tan1 + offset, self.tan2 - self.tan1, self.beta, self.gamma
        k = (dt * gn) * h
        ihc = 1.0 / (h * np.sqrt(gn * h))
        a = (beta / (self.A * self.d_p)) * h
        g0 = max(gamma, beta)
        moving = qs > k * (t1 + d * g0 / (g0 + a))
        X = np.maximum(qs * ihc + gamma, beta)
        x = np.maximum(qs - k * (t1 + d * X / (X + a)), 0.0)
        for _ in range(iterations):
            fr = x * ihc + gamma
            X = np.maximum(fr, beta)
            Xa = X + a
            slope = (fr > beta) * (d * a * ihc) / (Xa * Xa)
            x = np.minimum(np.maximum(x - (x + k * (t1 + d * X / Xa) - qs) / (1.0 + k * slope),
                                      0.0), qs)
        return np.where(moving, x, 0.0)

    def describe(self) -> str:
        if self.law == "none":
            return "frictionless"
        if self.law == "coulomb":
            return f"Coulomb mu={self.mu:.4g}"
        return (f"Pouliquen d1={self.delta1:g} d2={self.delta2:g} A={self.A:g} "
                f"d={self.d_p:g} beta={self.beta:g} gamma={self.gamma:g}")


# ---------------------------------------------------------------------------------- constants
def load_constants(path: str | Path | None = None) -> dict[str, Any]:
    """The model's constants dictionary (OpenFOAM syntax, via foamlib) as plain Python."""
    p = Path(path) if path is not None else CONSTANTS
    if not p.is_file():
        raise FileNotFoundError(f"no constants dictionary {p}")
    from foamlib import FoamFile
    d = FoamFile(p).as_dict()
    d.pop("FoamFile", None)
    return d


def friction_from_constants(law: str, constants: Mapping[str, Any], phi: float,
                            **override: float | None) -> Friction:
    """A :class:`Friction` of ``law`` from the dictionary, entries overridden by non-None args.
    The Coulomb ``mu`` defaults to ``tan(phi)`` (the natural slope) when the dictionary says
    ``mu natural;`` or gives none."""
    kw: dict[str, float] = {}
    if law == "coulomb":
        mu = constants.get("coulomb", {}).get("mu", "natural")
        kw["mu"] = math.tan(math.radians(phi)) if str(mu) == "natural" else float(mu)
    elif law == "pouliquen":
        c = constants.get("pouliquen", {})
        for k in ("delta1", "delta2", "A", "d_p", "beta", "gamma"):
            if k in c:
                kw[k] = float(c[k])
    for k, v in override.items():
        if v is not None and (law == "coulomb" and k == "mu"
                              or law == "pouliquen" and k != "mu"):
            kw[k] = float(v)
    return Friction(law, **kw)


def gate_inflow(h_gate: float, u_in: float, alpha_in: float, alpha_bulk: float,
                keep: str = "velocity") -> tuple[float, float]:
    """(h, q) of the model's layer fed by the gate stream: q = alpha_in u_in h_gate/alpha_bulk."""
    if not (h_gate > 0 and u_in > 0 and 0 < alpha_in <= 1 and 0 < alpha_bulk <= 1):
        raise ValueError(f"need h_gate, u_in > 0 and solid fractions in (0, 1], got "
                         f"h={h_gate!r}, u={u_in!r}, alpha_in={alpha_in!r}, "
                         f"alpha_bulk={alpha_bulk!r}")
    q = alpha_in * u_in * h_gate / alpha_bulk
    if keep == "velocity":
        return q / u_in, q
    if keep == "depth":
        return h_gate, q
    raise ValueError(f"keep must be 'velocity' or 'depth', got {keep!r}")


# ---------------------------------------------------------------------------------- the model
def _minmod(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return 0.5 * (np.sign(a) + np.sign(b)) * np.minimum(np.abs(a), np.abs(b))


def _mc(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return 0.5 * (np.sign(a) + np.sign(b)) * np.minimum(np.minimum(2 * np.abs(a), 2 * np.abs(b)),
                                                        0.5 * np.abs(a + b))


@dataclass
class Steady:
    """Outcome of :meth:`Model.run_steady`."""

    converged: bool
    t: float
    steps: int
    residual: float
    wall_s: float
    stopped_by: str = ""
    newton_calls: int = 0
    cpu_s: float = 0.0


class Model:
    """1-D width-averaged shallow granular flow on ``n`` equal cells of a :class:`Channel`.

    ``inflow = (h, q)`` per unit width at the gate (``inlet="gate"``); ``h_out`` for
    ``outlet="depth"``. State: :attr:`h`, :attr:`q` (per unit width), :attr:`t`.
    """

    def __init__(self, channel: Channel, n: int = 300, friction: Friction = Friction(),
                 inlet: str = "gate", outlet: str = "free",
                 inflow: tuple[float, float] | None = None, h_out: float | None = None,
                 g: float = G, cfl: float = 0.8, limiter: str = "mc",
                 h_scale: float | None = None, wall_mu: float = 0.0) -> None:
        if n < 4:
            raise ValueError(f"need at least 4 cells, got {n}")
        if inlet not in INLETS:
            raise ValueError(f"inlet must be one of {', '.join(INLETS)}, got {inlet!r}")
        if outlet not in OUTLETS:
            raise ValueError(f"outlet must be one of {', '.join(OUTLETS)}, got {outlet!r}")
        if limiter not in LIMITERS:
            raise ValueError(f"limiter must be one of {', '.join(LIMITERS)}, got {limiter!r}")
        if inlet == "gate":
            if inflow is None or not (inflow[0] > 0 and inflow[1] > 0):
                raise ValueError(f"a gate inlet needs inflow (h > 0, q > 0), got {inflow!r}")
        if outlet == "depth" and not (h_out is not None and h_out > 0):
            raise ValueError(f"outlet 'depth' needs h_out > 0, got {h_out!r}")
        if not 0 < cfl <= 1.0:
            raise ValueError(f"cfl must be in (0, 1], got {cfl!r}")
        if not (math.isfinite(wall_mu) and wall_mu >= 0):
            raise ValueError(f"wall_mu: must be >= 0, got {wall_mu!r}")
        self.channel, self.n, self.friction = channel, int(n), friction
        self.inlet, self.outlet, self.limiter = inlet, outlet, limiter
        self.inflow = (float(inflow[0]), float(inflow[1])) if inflow is not None else None
        self.h_out = h_out
        self.g, self.cfl = float(g), float(cfl)
        phi = math.radians(channel.phi)
        self.gn, self.tanphi = self.g * math.cos(phi), math.tan(phi)
        self.zf = np.linspace(0.0, channel.length, self.n + 1)
        self.z = 0.5 * (self.zf[1:] + self.zf[:-1])
        self.dz = channel.length / self.n
        self.bf = channel.width(self.zf)
        self.b = channel.mean_width(self.zf[:-1], self.zf[1:])
        self.step_cell = self._place_step() if channel.exit == "wedges" else None
        self.dbf = self.bf[1:] - self.bf[:-1]
        self.sbf = self.bf[1:] + self.bf[:-1]
        self.area_dz = self.b * self.dz
        self._h_conj = math.inf
        self._gate_speed = 0.0
        if self.inflow is not None:
            self._gate_speed = self.inflow[1] / self.inflow[0] + math.sqrt(self.gn * self.inflow[0])
            f_in = self.inflow[1] / self.inflow[0] / math.sqrt(self.gn * self.inflow[0])
            self._h_conj = self.inflow[0] * 0.5 * (math.sqrt(1.0 + 8.0 * f_in ** 2) - 1.0)
        scale = h_scale or (self.inflow[0] if self.inflow else None) or h_out or 1.0
        self.h_dry = DRY * scale
        self.h = np.zeros(self.n)
        self.q = np.zeros(self.n)
        self.t = 0.0
        self.steps = 0
        self.volume_in = 0.0      # integral of the inlet face's volume flux b F_h dt [m^3]
        self.volume_out = 0.0
        self.volume_clipped = 0.0  # volume added by clipping negative depths (dry fronts)
        self.flux_in = self.flux_out = 0.0  # face volume fluxes b F_h [m^3/s] of the last stage
        self._slope = {"minmod": _minmod, "mc": _mc, "none": None}[limiter]
        # work arrays and constants of the step
        self._W = np.zeros((2, self.n + 2))
        self._hL, self._uL = np.zeros(self.n + 1), np.zeros(self.n + 1)
        self._hR, self._uR = np.zeros(self.n + 1), np.zeros(self.n + 1)
        self._db_b = self.dbf / self.b                   # (db/dz) dz / b
        self._sbf_tdz = 0.25 * self.sbf * self.tanphi * self.dz
        if self.step_cell is not None:
            # the cell past the wedges' step is b0 wide throughout: no widening inside it for
            # the predictor, and its slope source at its own width (with the step's push below,
            # the pressure flux difference of a lake at rest is then balanced exactly)
            self._db_b[self.step_cell] = 0.0
            self._sbf_tdz[self.step_cell] = 0.5 * channel.b0 * self.tanphi * self.dz
        self._inv_area = 1.0 / self.area_dz
        # side walls: Coulomb friction mu_w on the hydrostatic lateral pressure (K = 1) of both
        # walls, mu_w rho g_n h^2 per unit length, i.e. a basal coefficient mu_w h / b
        self.wall_mu = float(wall_mu)
        self._wall = self.wall_mu / self.b
        self._mu_static = None
        if friction.law == "coulomb" and friction.mu > 0:
            self._mu_static = lambda h: friction.mu
        elif friction.law == "pouliquen":
            self._mu_static = lambda h: np.minimum(friction.coefficient(h[:-1], 0.0),
                                                   friction.coefficient(h[1:], 0.0))
        if self.wall_mu > 0:
            basal = self._mu_static or (lambda h: 0.0)
            wall = self._wall
            self._mu_static = lambda h: basal(h) + np.minimum(wall[:-1] * h[:-1],
                                                              wall[1:] * h[1:])

    def _place_step(self) -> int:
        """Put the wedges' step on the face nearest the contraction's end (within dz/2): the
        cells before it take the contraction's widths (a straight throat where the face lies
        past the end), those after it b0. Returns the index of the first cell past the step."""
        ch = self.channel
        k = min(max(round(ch.z_end / self.dz), 1), self.n - 2)
        throat = dataclasses.replace(ch, exit="straight")
        self.bf[:k + 1] = throat.width(self.zf[:k + 1])
        self.bf[k + 1:] = ch.b0
        self.b[:k] = throat.mean_width(self.zf[:k], self.zf[1:k + 1])
        self.b[k:] = ch.b0
        return k

    # ------------------------------------------------------------------ state
    def set_state(self, h: np.ndarray | float, u: np.ndarray | float = 0.0) -> Model:
        h = np.broadcast_to(np.asarray(h, float), (self.n,)).copy()
        if np.any(h < 0) or not np.all(np.isfinite(h)):
            raise ValueError("depths must be finite and >= 0")
        self.h = h
        self.q = h * np.broadcast_to(np.asarray(u, float), (self.n,))
        self.q[h <= self.h_dry] = 0.0
        return self

    def initial(self, kind: str, h_fill: float | None = None) -> Model:
        """``dry`` (empty chute), ``inflow`` (the gate state everywhere), ``filled`` (at rest at
        depth ``h_fill``, default the energy depth of critical flow of the inflow at the
        throat: the chute blocked, as before a jump forms)."""
        if kind == "dry":
            return self.set_state(0.0)
        if self.inflow is None:
            raise ValueError(f"initial '{kind}' needs an inflow")
        h_in, q_in = self.inflow
        if kind == "inflow":
            return self.set_state(h_in, q_in / h_in)
        if kind == "filled":
            if h_fill is None:
                qc = q_in * self.channel.b0 / self.channel.bc
                h_fill = 1.5 * (qc * qc / self.gn) ** (1 / 3)
            return self.set_state(h_fill)
        raise ValueError(f"initial must be dry, inflow or filled, got {kind!r}")

    @property
    def u(self) -> np.ndarray:
        return np.where(self.h > self.h_dry, self.q / np.maximum(self.h, self.h_dry), 0.0)

    def volume(self) -> float:
        """Material volume in the chute, sum b_i h_i dz [m^3]."""
        return float(np.sum(self.area_dz * self.h))

    # ------------------------------------------------------------------ boundaries
    def _gate_state(self, h0: float, u0: float) -> tuple[float, float]:
        h_in, q_in = self.inflow  # type: ignore[misc]
        gn = self.gn
        hc = (q_in * q_in / gn) ** (1.0 / 3.0)
        c0 = math.sqrt(gn * h0) if h0 > 0 else 0.0
        if h0 <= self.h_dry or u0 >= c0:
            hb = min(h_in, hc)
        elif h_in < hc and h0 <= self._h_conj:
            # a supercritical jet under the gate and tailwater below its conjugate depth: the
            # jump is pushed downstream, the jet state holds at the gate
            hb = h_in
        else:
            # drowned gate (subcritical inside, deeper than the jet's conjugate depth, or a
            # subcritical gate state): the flux q_in and the invariant u - 2c from inside
            r = u0 - 2.0 * c0
            hb = hc
            if q_in / hc - 2.0 * math.sqrt(gn * hc) > r:   # root above hc (Newton from below)
                for _ in range(50):
                    f = q_in / hb - 2.0 * math.sqrt(gn * hb) - r
                    step = f / (q_in / hb ** 2 + math.sqrt(gn / hb))
                    hb += step
                    if abs(step) <= 1e-13 * hb:
                        break
        return hb, q_in / hb

    def _outlet_state(self, h1: float, u1: float) -> tuple[float, float, bool]:
        """Ghost state beyond the outlet and whether the face takes its own flux (subcritical
        outflow through a free overfall or an imposed depth)."""
        kind = self.outlet
        if kind == "wall":
            return h1, -u1, False
        if kind == "transmissive" or h1 <= self.h_dry:
            return h1, u1, False
        c1 = math.sqrt(self.gn * h1)
        if u1 >= c1:
            return h1, u1, False
        if kind == "free":                      # critical state with the invariant u + 2c
            cb = max((u1 + 2.0 * c1) / 3.0, 0.0)
            return cb * cb / self.gn, cb, True
        hb = float(self.h_out)                  # imposed depth, invariant u + 2c
        return hb, u1 + 2.0 * c1 - 2.0 * math.sqrt(self.gn * hb), True

    # ------------------------------------------------------------------ fluxes
    def _hll(self, hL: np.ndarray, uL: np.ndarray, hR: np.ndarray, uR: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray]:
        """HLL fluxes per unit width (wave speeds of the two-rarefaction estimate, Toro 2001;
        a dry side takes the front speed u -/+ 2c)."""
        gn = self.gn
        cL, cR = np.sqrt(gn * hL), np.sqrt(gn * hR)
        us = 0.5 * (uL + uR) + (cL - cR)
        cs = 0.5 * (cL + cR) + 0.25 * (uL - uR)
        sL = np.minimum(uL - cL, us - cs)
        sR = np.maximum(uR + cR, us + cs)
        hd = self.h_dry
        if hL.min() <= hd or hR.min() <= hd:
            dryL, dryR = hL <= hd, hR <= hd
            sL = np.where(dryL, uR - 2.0 * cR, sL)
            sR = np.where(dryR, uL + 2.0 * cL, sR)
        sL = np.minimum(sL, 0.0)
        sR = np.maximum(sR, 0.0)
        qL, qR = hL * uL, hR * uR
        fL = qL * uL + 0.5 * gn * hL * hL
        fR = qR * uR + 0.5 * gn * hR * hR
        d = sR - sL
        inv = 1.0 / np.where(d > 0, d, 1.0)
        ss = sL * sR
        return ((sR * qL - sL * qR + ss * (hR - hL)) * inv,
                (sR * fL - sL * fR + ss * (qR - qL)) * inv)

    def _boundaries(self, h: np.ndarray, u: np.ndarray) -> tuple[float, float, float, float, bool]:
        """Ghost states beyond both ends. Walls and transmissive ends take h extrapolated
        linearly (the boundary cell's slope is then its neighbour's: a tilted lake or a static
        ramp against a wall stays exact) and u mirrored (wall) or extrapolated; the faces
        themselves mirror or copy the boundary cell's face state."""
        h0, u0, h1, u1 = float(h[0]), float(u[0]), float(h[-1]), float(u[-1])
        if self.inlet == "gate":
            hg0, ug0 = self._gate_state(h0, u0)
        else:
            hg0 = 2.0 * h0 - float(h[1])
            ug0 = -u0 if self.inlet == "wall" else 2.0 * u0 - float(u[1])
        hg1, ug1, direct_out = self._outlet_state(h1, u1)
        if self.outlet in ("wall", "transmissive"):
            hg1 = 2.0 * h1 - float(h[-2])
            ug1 = -u1 if self.outlet == "wall" else 2.0 * u1 - float(u[-2])
        return hg0, ug0, hg1, ug1, direct_out

    def time_step(self) -> float:
        h = self.h
        a = float(np.max(np.abs(self.q / np.maximum(h, self.h_dry)) + np.sqrt(self.gn * h)))
        if self.inlet == "gate":
            a = max(a, self._gate_speed)
        if a <= 0:
            raise RuntimeError("no motion and no inflow: the time step is unbounded")
        return self.cfl * self.dz / a

    def step(self, dt: float | None = None) -> float:
        """One MUSCL-Hancock step (``dt`` default from the CFL number); returns dt.

        Predictor: the reconstructed cell (slopes of eta and u) evolved by dt/2 with the
        quasi-linear equations and their sources; corrector: HLL fluxes and the well-balanced
        width/slope sources of the predicted face states; then the friction, implicitly.
        """
        hn, qn, fin, fout, clipped, dt = self._advance(self.h, self.q, dt)
        self.h, self.q = hn, qn
        self.volume_clipped += clipped
        self.flux_in, self.flux_out = fin, fout
        self.volume_in += dt * fin
        self.volume_out += dt * fout
        self.t += dt
        self.steps += 1
        return dt

    def _advance(self, h: np.ndarray, q: np.ndarray, dt: float | None
                 ) -> tuple[np.ndarray, np.ndarray, float, float, float, float]:
        """The step as a function: (h, q) -> (h, q) after dt, boundary volume fluxes, clipped
        volume, dt (from the CFL number when None)."""
        gn, dz, hd = self.gn, self.dz, self.h_dry
        u = q / np.maximum(h, hd)                  # q = 0 where dry
        if dt is None:
            a = float(np.max(np.abs(u) + np.sqrt(gn * h)))
            if self.inlet == "gate":
                a = max(a, self._gate_speed)
            if a <= 0:
                raise RuntimeError("no motion and no inflow: the time step is unbounded")
            dt = self.cfl * dz / a
        hg0, ug0, hg1, ug1, direct_out = self._boundaries(h, u)
        W = self._W
        W[0, 1:-1], W[1, 1:-1] = h, u
        W[0, 0], W[1, 0], W[0, -1], W[1, -1] = hg0, ug0, hg1, ug1
        hL, uL, hR, uR = self._hL, self._uL, self._hR, self._uR
        if self._slope is not None:
            tdz = self.tanphi * dz
            D = W[:, 1:] - W[:, :-1]
            D[0] -= tdz                             # differences of eta = h + B
            S = self._slope(D[:, :-1], D[:, 1:])
            dh = S[0] + tdz                         # increments of h and u across each cell
            du = S[1]
            k = 0.5 * dt / dz
            hs = h - k * (u * dh + h * du + h * u * self._db_b)
            us = u - k * (u * du + gn * (dh - tdz))
            fr = self.friction
            if fr.law != "none" or self.wall_mu > 0:  # the predictor feels the friction too
                mu = 0.0 if fr.law == "none" else fr.mu if fr.law == "coulomb" else \
                    fr.coefficient(h, np.abs(u) / np.sqrt(gn * np.maximum(h, hd)))
                mu = mu + self._wall * h
                us = np.sign(us) * np.maximum(np.abs(us) - (0.5 * dt * gn) * mu, 0.0)
            hm, hp = hs - 0.5 * dh, hs + 0.5 * dh
            um, up = us - 0.5 * du, us + 0.5 * du
            if hm.min() < 0.0 or hp.min() < 0.0:    # first order where a face would be negative
                bad = (hm < 0.0) | (hp < 0.0)
                hm, hp = np.where(bad, h, hm), np.where(bad, h, hp)
                um, up = np.where(bad, u, um), np.where(bad, u, up)
        else:
            hm = hp = h
            um = up = u
        hp0, hm0 = hp, hm                           # the cells' own faces, for the sources
        if self._mu_static is not None and not np.all(q):
            # faces between two cells at rest whose surface step is within the static friction
            # (|d eta| <= mu dz): held, no flux of mass (else HLL's diffusion makes a deposit
            # creep while its momentum stays clipped to zero)
            held = (q[:-1] == 0.0) & (q[1:] == 0.0) & (np.abs(np.diff(h) - self.tanphi * dz)
                                                      <= self._mu_static(h) * dz)
            if held.any():
                hbar = 0.5 * (hp[:-1] + hm[1:])
                hp, hm = hp.copy(), hm.copy()
                hp[:-1] = np.where(held, hbar, hp[:-1])
                hm[1:] = np.where(held, hbar, hm[1:])
                up, um = up.copy(), um.copy()
                up[:-1] = np.where(held, 0.0, up[:-1])
                um[1:] = np.where(held, 0.0, um[1:])
        hL[1:], uL[1:], hR[:-1], uR[:-1] = hp, up, hm, um
        hL[0], uL[0], hR[-1], uR[-1] = hg0, ug0, hg1, ug1
        # boundary faces: mirror (wall) or copy (transmissive) of the face state itself
        if self.inlet != "gate":
            hL[0], uL[0] = hm[0], (-um[0] if self.inlet == "wall" else um[0])
        if direct_out:      # subcritical outflow: the face carries the boundary state's flux
            hL[-1], uL[-1] = hg1, ug1
        hR[-1], uR[-1] = hL[-1], (-uL[-1] if self.outlet == "wall" else uL[-1])
        fh, fq = self._hll(hL, uL, hR, uR)
        if self.inlet == "gate":
            fh[0] = hg0 * ug0
            fq[0] = hg0 * ug0 * ug0 + 0.5 * gn * hg0 * hg0
        bf = self.bf
        bfh, bfq = bf * fh, bf * fq
        src = gn * (0.25 * self.dbf * (hp0 * hp0 + hm0 * hm0)
                    + self._sbf_tdz * (hp0 + hm0))
        if self.step_cell is not None:
            # the back faces' push: hydrostatic at the lower of the throat's level (its face
            # state at the step) and the wide side's (the second cell past the step: the first
            # holds the face's numerical layer)
            k = self.step_cell
            hs = min(hp0[k - 1], h[k + 1])
            src[k] += gn * self.dbf[k] * (0.5 * hs * hs - 0.25 * (hp0[k] ** 2 + hm0[k] ** 2))
        c = dt * self._inv_area
        hn = h - c * (bfh[1:] - bfh[:-1])
        qn = q + c * (src - (bfq[1:] - bfq[:-1]))
        clipped = 0.0
        if hn.min() < 0.0:
            neg = hn < 0.0
            clipped = -float(np.sum(hn[neg] * self.area_dz[neg]))
            hn[neg] = 0.0
        fr = self.friction
        wall = self._wall * hn if self.wall_mu > 0 else 0.0
        if fr.law == "pouliquen":
            qn = np.sign(qn) * fr.implicit(np.abs(qn), np.maximum(hn, hd), dt, gn,
                                           offset=wall)
        elif fr.law == "coulomb" or self.wall_mu > 0:
            mu = (fr.mu if fr.law == "coulomb" else 0.0) + wall
            qn = np.sign(qn) * np.maximum(np.abs(qn) - (dt * gn) * mu * hn, 0.0)
        if hn.min() <= hd:
            qn[hn <= hd] = 0.0
        return hn, qn, float(bfh[0]), float(bfh[-1]), clipped, dt

    def newton(self, iterations: int = 12, tol: float = 1e-12, dt: float | None = None
               ) -> tuple[bool, float]:
        """Polish a near-steady state: Newton on the fixed point of the step with dt frozen,
        ``G(U) = U``, the Jacobian by finite differences (5 colours: the step reaches two
        cells either side), a dense solve and a halving line search. Accepts only decreasing
        ``|G(U) - U|``; returns (converged, last relative defect). The fixed point is the
        marching's steady state (same scheme, same dt), so marching on from it stays put."""
        dt = self.time_step() if dt is None else dt
        n = self.n

        def defect(h: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            hn, qn = self._advance(h, q, dt)[:2]
            return hn - h, qn - q

        h, q = self.h.copy(), self.q.copy()
        fh, fq = defect(h, q)
        hs = max(float(h.max()), self.h_dry)
        qs = max(float(np.abs(q).max()), hs * math.sqrt(self.gn * hs) * Q_FLOOR)
        sc = np.concatenate((np.full(n, hs), np.full(n, qs)))
        norm = float(np.max(np.abs(np.concatenate((fh, fq)) / sc)))
        if norm == 0.0:
            return True, 0.0
        cols = np.arange(n)
        for _ in range(iterations):
            J = np.zeros((2 * n, 2 * n))
            for var, (_base, s0) in enumerate(((h, hs), (q, qs))):
                eps = FD_STEP * s0
                for colour in range(STENCIL):
                    sel = cols[colour::STENCIL]
                    hp, qp = h.copy(), q.copy()
                    (hp if var == 0 else qp)[sel] += eps
                    gh, gq = defect(hp, qp)
                    dgh, dgq = (gh - fh) / eps, (gq - fq) / eps
                    for j in sel:
                        lo, hi = max(j - 2, 0), min(j + 3, n)
                        J[lo:hi, var * n + j] = dgh[lo:hi]
                        J[n + lo:n + hi, var * n + j] = dgq[lo:hi]
            try:
                dx = np.linalg.solve(J, -np.concatenate((fh, fq)))
            except np.linalg.LinAlgError:
                break
            lam, improved = 1.0, False
            while lam > 1e-3:
                h2 = h + lam * dx[:n]
                q2 = q + lam * dx[n:]
                if h2.min() >= 0.0:
                    q2[h2 <= self.h_dry] = 0.0
                    gh, gq = defect(h2, q2)
                    new = float(np.max(np.abs(np.concatenate((gh, gq)) / sc)))
                    if new < norm:
                        h, q, fh, fq, norm, improved = h2, q2, gh, gq, new, True
                        break
                lam *= 0.5
            if not improved or norm < tol:
                break
        self.h, self.q = h, q
        return norm < tol, norm

    def run(self, t_end: float, callback: Callable[[Model], bool] | None = None) -> Model:
        """Advance to ``t_end`` exactly (``callback`` after each step; True stops)."""
        while self.t < t_end * (1 - 1e-14):
            dt = min(self.time_step(), t_end - self.t)
            self.step(dt)
            if callback is not None and callback(self):
                break
        return self

    def run_steady(self, tol: float = 1e-5, t_max: float | None = None, check_every: int = 25,
                   stop: Callable[[Model], str | None] | None = None,
                   polish_below: float | None = 0.1) -> Steady:
        """March to a steady state: stop when the residual -- the largest relative change of h
        and q per transit time L/max(|u|+c), over ``check_every`` steps -- is below ``tol``,
        or at ``t_max`` (default 200 transit times of the inflow), or when ``stop(model)``
        returns a reason.

        ``polish_below``: once the residual is below it (the transient has passed: the chute
        has filled, bores have settled), :meth:`newton` solves for the fixed point of the step
        directly and marching resumes from it to confirm the residual. This skips the slow
        approach of a reservoir to its level (time constant = its area over dQ/dh through the
        critical throat: seconds of flow time, ~10^4 steps); it changes the path, not the
        steady state. If Newton fails it is tried again only after the residual has fallen
        tenfold. Never while the profile holds a jump: Newton converges to unstable fixed
        points too (in a frictionless contraction the steady jump is one), marching does not.
        None: march only.
        """
        t0, c0 = time.perf_counter(), time.process_time()
        if t_max is None:
            if self.inflow is not None:
                h_in, q_in = self.inflow
                speed = q_in / h_in + math.sqrt(self.gn * h_in)
            else:
                speed = math.sqrt(self.gn * max(float(self.h.max()), self.h_dry))
            t_max = T_MAX_TRANSITS * self.channel.length / speed
        res, by = math.inf, "t_max"
        polish, newton_calls = polish_below, 0
        while self.t < t_max:
            h_old, q_old, t_old = self.h.copy(), self.q.copy(), self.t
            for _ in range(check_every):
                self.step()
            res = self.residual(h_old, q_old, self.t - t_old)
            if not math.isfinite(res):
                raise FloatingPointError(f"the solution blew up at t = {self.t:g} s")
            if res < tol:
                by = "residual"
                break
            if stop is not None:
                why = stop(self)
                if why:
                    by = why
                    break
            if polish is not None and res < polish and not self._has_jump():
                newton_calls += 1
                ok = False
                for _ in range(3):              # dt follows the state: make them consistent
                    dt = self.time_step()
                    ok, _ = self.newton(dt=dt)
                    if not ok or abs(self.time_step() - dt) <= 1e-12 * dt:
                        break
                polish = None if ok else polish * 0.1
        return Steady(by == "residual", self.t, self.steps, res, time.perf_counter() - t0, by,
                      newton_calls, time.process_time() - c0)

    def _has_jump(self) -> bool:
        fr = np.abs(self.u) / np.sqrt(self.gn * np.maximum(self.h, self.h_dry))
        return bool(find_jumps(self.z, np.where(self.h > self.h_dry, fr, np.nan)))

    def residual(self, h_old: np.ndarray, q_old: np.ndarray, dt: float) -> float:
        """Largest relative change of h and q from (h_old, q_old) over dt, per transit time."""
        hs = max(float(self.h.max()), self.h_dry)
        qs = max(float(np.abs(self.q).max()), hs * math.sqrt(self.gn * hs) * Q_FLOOR)
        speed = float(np.max(np.abs(self.u) + np.sqrt(self.gn * self.h)))
        t_ref = self.channel.length / max(speed, 1e-30)
        change = max(float(np.max(np.abs(self.h - h_old))) / hs,
                     float(np.max(np.abs(self.q - q_old))) / qs)
        return change / dt * t_ref

    # ------------------------------------------------------------------ output
    def profile(self, alpha_bulk: float | None = None) -> dict[str, np.ndarray]:
        """Cell-centre profile: z, x/L, b, depth (h), u, q (per width), Q (= b h u), Fr
        (u/sqrt(g h), the chute paper's), Fr_gcos (u/sqrt(g cos(phi) h)); with ``alpha_bulk``
        also the solid volume flux ``q_solid`` [m^3/s] (the ``q`` column of cfddem.profiles)."""
        h, u = self.h, self.u
        hs = np.where(h > self.h_dry, h, np.nan)
        ch = self.channel
        out = {"z": self.z.copy(), "x/L": (self.z - ch.z_start) / ch.contraction_length,
               "b": self.b.copy(), "depth": h.copy(), "u": np.where(h > self.h_dry, u, np.nan),
               "q_width": self.q.copy(), "Q": self.b * self.q,
               "Fr": np.abs(u) / np.sqrt(self.g * hs),
               "Fr_gcos": np.abs(u) / np.sqrt(self.gn * hs)}
        if alpha_bulk is not None:
            out["q_solid"] = alpha_bulk * self.b * self.q
        return out


# ---------------------------------------------------------------------------------- regimes
def find_jumps(z: np.ndarray, fr: np.ndarray, eps: float = FR_BAND) -> list[float]:
    """Positions where Fr drops from above ``1 + eps`` to below ``1 - eps`` going downstream
    (shocks), each at the interpolated Fr = 1 crossing."""
    out: list[float] = []
    last_super = None
    for i, f in enumerate(fr):
        if not np.isfinite(f):
            continue
        if f > 1 + eps:
            last_super = i
        elif f < 1 - eps and last_super is not None:
            k = last_super
            for j in range(last_super, i):
                if fr[j] >= 1 > fr[j + 1]:
                    k = j
            f0, f1 = fr[k], fr[k + 1]
            w = (f0 - 1) / (f0 - f1) if f0 != f1 else 0.5
            out.append(float(z[k] + w * (z[k + 1] - z[k])))
            last_super = None
    return out


@dataclass
class Result:
    """A steady (or final) profile and what it means."""

    regime: str
    jump_z: float | None
    jump_x_over_L: float | None
    steady: Steady
    profile: dict[str, np.ndarray] = field(repr=False)
    inflow_fr: float = math.nan
    inlet_depth_ratio: float = math.nan  # h(first cell) / gate depth
    mass_balance: float = math.nan       # Q_out / Q_in - 1 at the end
    max_depth: float = math.nan
    notes: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        d = {k: v for k, v in asdict(self).items() if k not in ("profile", "steady")}
        d["steady"] = asdict(self.steady)
        return d


def classify(model: Model, eps: float = FR_BAND, raised: float = 0.02) -> tuple[str, float | None]:
    """Regime of the model's current profile (see the module docstring) and the jump position."""
    p = model.profile()
    fr, h, z = p["Fr_gcos"], p["depth"], p["z"]
    ch = model.channel
    jumps = find_jumps(z, fr, eps)
    n_in = max(2, model.n // 100)
    inlet_sub = bool(np.nanmean(fr[:n_in]) < 1.0)
    h_gate = model.inflow[0] if model.inflow else float(h[0])
    if inlet_sub and h[0] > h_gate * (1 + raised):
        return "reservoir", None
    if jumps:
        zj = jumps[0]
        tol = 2 * model.dz
        if zj < ch.z_start - tol:
            return "jump-upstream", zj
        if zj <= ch.z_end + tol:
            return "jump-contraction", zj
        return "jump-downstream", zj
    inside = z >= ch.z_start
    if np.all(np.nan_to_num(fr[inside], nan=0.0) >= 1 - eps):
        return "supercritical", None
    return "subcritical", None


def solve(channel: Channel, inflow: tuple[float, float], friction: Friction = Friction(),
          n: int = 300, initial: str = "dry", tol: float = 1e-5, t_max: float | None = None,
          g: float = G, limiter: str = "mc", alpha_bulk: float | None = None,
          lid: float | None = None, stop_on_reservoir: bool = False,
          h_fill: float | None = None, **kw: Any) -> Result:
    """Steady profile of the chute fed by ``inflow = (h, q)`` from an ``initial`` state.

    ``stop_on_reservoir`` ends the march once the inlet is choked (subcritical and raised),
    for regime maps where only the regime matters.
    """
    m = Model(channel, n, friction, "gate", kw.pop("outlet", "free"), inflow, g=g,
              limiter=limiter, **kw)
    m.initial(initial, h_fill)
    stop = None
    if stop_on_reservoir:
        def stop(mm: Model) -> str | None:
            return "reservoir" if classify(mm)[0] == "reservoir" else None
    st = m.run_steady(tol, t_max, stop=stop)
    regime, zj = classify(m)
    prof = m.profile(alpha_bulk)
    h_in, q_in = inflow
    qin = q_in * channel.b0
    notes = []
    if not st.converged and st.stopped_by == "t_max":
        notes.append(f"not steady at t = {st.t:.3g} s (residual {st.residual:.2g})")
    if lid is not None and float(np.max(m.h)) > lid:
        notes.append(f"depth {np.max(m.h) * 1e3:.3g} mm exceeds the lid at {lid * 1e3:.3g} mm "
                     "(the closed channel is full there; the model ignores the lid)")
    return Result(regime, zj, None if zj is None else (zj - channel.z_start) /
                  channel.contraction_length, st, prof,
                  inflow_fr=q_in / h_in / math.sqrt(m.gn * h_in),
                  inlet_depth_ratio=float(m.h[0] / h_in),
                  mass_balance=m.flux_out / qin - 1.0,
                  max_depth=float(np.max(m.h)), notes=notes)


# ---------------------------------------------------------------------------------- output
def reference_series(res: Result, channel: Channel, label: str, phi: float) -> list:
    """The profile as :mod:`cfddem.compare` reference series (depth, u, Fr, Fr_gcos and the
    solid flux q vs z and x/L)."""
    from .compare import Series
    p = res.profile
    out = []
    for coord in ("z", "x/L"):
        x = p[coord]
        for qty, col in (("depth", "depth"), ("u", "u"), ("Fr", "Fr"), ("Fr_gcos", "Fr_gcos"),
                         ("q", "q_solid")):
            if col not in p:
                continue
            v = p[col]
            ok = np.isfinite(v)
            out.append(Series(label, qty, coord, x[ok], v[ok], None, 0))
    return out


def profile_figure(results: Sequence[tuple[Result, str]], channel: Channel, title: str = "",
                   lid: float | None = None):
    """Depth, velocity, Froude number and width along z; contraction start/end marked."""
    from matplotlib.figure import Figure
    fig = Figure(figsize=(6.4, 8.0))
    axs = fig.subplots(4, 1, sharex=True)
    for k, (res, lab) in enumerate(results):
        p = res.profile
        ls = ["-", "--", ":", "-."][k % 4]
        axs[0].plot(p["z"], p["depth"] * 1e3, ls, color=f"C{k}", label=f"{lab}: {res.regime}")
        axs[1].plot(p["z"], p["u"], ls, color=f"C{k}")
        axs[2].plot(p["z"], p["Fr_gcos"], ls, color=f"C{k}")
        if res.jump_z is not None:
            for ax in axs[:3]:
                ax.axvline(res.jump_z, color=f"C{k}", lw=0.8, alpha=0.6)
    p = results[0][0].profile
    axs[3].plot(p["z"], p["b"] * 1e2, "k-")
    if lid is not None:
        axs[0].axhline(lid * 1e3, color="0.5", lw=0.8, ls="-.", label="lid (closed channel)")
    axs[0].set_ylabel("depth h [mm]")
    axs[1].set_ylabel("velocity u [m/s]")
    axs[2].set_ylabel(r"Fr = u/$\sqrt{g h\cos\phi}$ [-]")
    axs[2].axhline(1.0, color="0.6", lw=0.8)
    axs[3].set_ylabel("width b [cm]")
    axs[3].set_xlabel("stream position z [m]")
    for ax in axs:
        ax.axvline(channel.z_start, color="0.35", ls="--", lw=1.0, gid="contraction start",
                   label="contraction start" if ax is axs[0] else None)
        ax.axvline(channel.z_end, color="0.35", ls=":", lw=1.0, gid="contraction end",
                   label="contraction end" if ax is axs[0] else None)
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=7)
    if title:
        axs[0].set_title(title, fontsize=8)
    fig.tight_layout()
    return fig


def write_outputs(out: Path, results: Sequence[tuple[Result, str]], channel: Channel,
                  meta: Mapping[str, Any], phi: float, plot: bool = True) -> list[Path]:
    from .compare import write_reference
    from .tables import write_json, write_table
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    marks = {"contraction_start": channel.z_start, "contraction_end": channel.z_end,
             "exit": channel.exit, "stream_axis": "z"}
    for res, lab in results:
        m = {**marks, **{k: v for k, v in meta.items() if not isinstance(v, dict)},
             "friction": lab, "regime": res.regime, "jump_z": res.jump_z,
             "steady": res.steady.converged}
        p = out / f"profile_{lab}.csv"
        write_table(p, res.profile, m)
        r = out / f"reference_{lab}.csv"
        walls = f", walls mu_w {meta['wall_mu']:g}" if meta.get("wall_mu") else ""
        write_reference(r, reference_series(res, channel, f"shallow model ({lab}{walls})", phi))
        paths += [p, r]
    if plot:
        fig = profile_figure(results, channel, meta.get("title", ""), meta.get("lid"))
        png = out / "profiles.png"
        fig.savefig(png, dpi=130)
        paths.append(png)
    js = out / "summary.json"
    write_json(js, {"inputs": dict(meta), "results": {lab: res.summary() for res, lab in results}})
    paths.append(js)
    return paths


# ---------------------------------------------------------------------------------- command
def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cfddem.shallow", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    g = p.add_argument_group("chute (default: the chute-wet preset, the paper's Fig. 4 box)")
    g.add_argument("--preset", default="chute-wet",
                   help="cfddem.meshes.chute preset for the defaults (default: %(default)s)")
    g.add_argument("--geometry", metavar="PATH",
                   help=f"a chute case's {GEOMETRY} (or the case folder): its chute instead of "
                        "the preset's, exit and gate included")
    g.add_argument("--exit", choices=EXITS, help="what follows the contraction (default: the "
                   "preset's or geometry's; none given: outlet when the contraction ends at the "
                   "chute's end, else straight)")
    g.add_argument("--phi", type=float, help="inclination [deg]")
    g.add_argument("--b0", type=float, help="channel width b_0 [m]")
    g.add_argument("--ratio", type=float, help="b_c/b_0")
    g.add_argument("--L", type=float, dest="L", help="contraction length L [m]")
    g.add_argument("--contraction-start", type=float, help="z where the walls start to "
                   "converge [m] (default: the geometry's, else chute length - L)")
    g.add_argument("--length", type=float, help="chute length [m]")
    g.add_argument("--lid", type=float, help="lid height [m], only to flag a full channel "
                   "(default: the preset's height)")
    f = p.add_argument_group("inflow at the gate")
    f.add_argument("--h-in", type=float, help=f"gate opening / stream depth [m] (default: "
                   f"the --geometry's gate height, else {H_GATE})")
    f.add_argument("--u-in", type=float, default=0.17, help="inflow velocity [m/s] "
                   "(default: %(default)s)")
    f.add_argument("--alpha-in", type=float, default=0.25, help="solid fraction of the inflow "
                   "stream (default: %(default)s)")
    f.add_argument("--alpha-bulk", type=float, help="solid fraction of the model's layer "
                   "(default: the constants file's alphaBulk)")
    f.add_argument("--keep", choices=["velocity", "depth"], default="velocity",
                   help="the model's inflow keeps U_in (depth = flux/U_in) or the gate depth")
    r = p.add_argument_group("friction (constants: the dictionary, overridden by these)")
    r.add_argument("--friction", nargs="+", choices=LAWS, default=list(LAWS),
                   help="law(s) to run (default: all)")
    r.add_argument("--constants", help=f"constants dictionary (default: {CONSTANTS})")
    r.add_argument("--mu", type=float, help="Coulomb mu (default: tan(phi), the natural slope)")
    r.add_argument("--wall-mu", type=float, default=0.0,
                   help="side-wall friction coefficient mu_w: a basal term mu_w h/b, the walls "
                        "carrying the hydrostatic pressure (default: 0, frictionless walls)")
    for k, h in (("delta1", "deg"), ("delta2", "deg"), ("A", "h_stop length / d_p"),
                 ("d-p", "particle diameter [m]"), ("beta", ""), ("gamma", "")):
        r.add_argument(f"--{k}", type=float, help=f"Pouliquen {k} {h}")
    n = p.add_argument_group("numerics and output")
    n.add_argument("--cells", type=int, default=300, help="finite volumes (default: %(default)s)")
    n.add_argument("--initial", choices=["dry", "inflow", "filled"], default="dry",
                   help="initial state (default: %(default)s, the empty chute as in the DEM)")
    n.add_argument("--tol", type=float, default=1e-5, help="steady residual (default: %(default)s)")
    n.add_argument("--t-max", type=float, help="give up after this time [s]")
    n.add_argument("--limiter", choices=LIMITERS, default="mc")
    n.add_argument("--g", type=float, default=G)
    n.add_argument("--out", default="shallow", help="output folder (default: %(default)s)")
    n.add_argument("--no-plot", action="store_true", help="CSV and JSON only, no PNG")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    try:
        from cfddem.meshes.chute import PRESETS
        h_gate = H_GATE
        if a.geometry is not None:
            chute = read_chute(a.geometry)[0]
            base = dataclasses.asdict(chute)
            if chute.has_gate:
                h_gate = float(chute.gate_height)
        elif a.preset in PRESETS:
            base = dict(PRESETS[a.preset])
        else:
            raise ValueError(f"unknown preset {a.preset!r} (have: {', '.join(PRESETS)})")
        length = a.length if a.length is not None else float(base["length"])
        L = a.L if a.L is not None else float(base["contraction_length"])
        start = a.contraction_start
        if start is None:
            start = base.get("contraction_start")
            start = length - L if start is None else float(start)
        phi = a.phi if a.phi is not None else float(base["inclination"])
        ch = Channel(length, a.b0 if a.b0 is not None else float(base["width"]),
                     a.ratio if a.ratio is not None else float(base["exit_ratio"]), start, L, phi,
                     a.exit if a.exit is not None else base.get("exit"))
        lid = a.lid
        if lid is None and base.get("lid", True):
            lid = float(base["height"])
        h_in = a.h_in if a.h_in is not None else h_gate
        const = load_constants(a.constants)
        alpha_bulk = a.alpha_bulk if a.alpha_bulk is not None else float(const["alphaBulk"])
        inflow = gate_inflow(h_in, a.u_in, a.alpha_in, alpha_bulk, a.keep)
        results = []
        for law in a.friction:
            fr = friction_from_constants(law, const, phi, mu=a.mu, delta1=a.delta1,
                                         delta2=a.delta2, A=a.A, d_p=a.d_p, beta=a.beta,
                                         gamma=a.gamma)
            res = solve(ch, inflow, fr, a.cells, a.initial, a.tol, a.t_max, a.g, a.limiter,
                        alpha_bulk, lid, wall_mu=a.wall_mu)
            results.append((res, law))
            print(f"{law:>10s} ({fr.describe()}, walls mu_w={a.wall_mu:g}): {res.regime}"
                  + (f", jump at z = {res.jump_z:.4f} m (x/L = {res.jump_x_over_L:.3f})"
                     if res.jump_z is not None else "")
                  + f"; {'steady' if res.steady.converged else 'NOT steady'} at t = "
                  f"{res.steady.t:.3g} s, {res.steady.steps} steps, {res.steady.cpu_s:.3f} s CPU "
                  f"({res.steady.wall_s:.3f} s wall)" + "".join(f"; {n}" for n in res.notes))
    except (ValueError, FileNotFoundError, KeyError) as exc:
        print(f"shallow: error: {exc}", file=sys.stderr)
        return 2
    meta = {"title": f"shallow model: phi={phi:g} deg, b0={ch.b0:g} m, b_c/b_0={ch.ratio:g}, "
                     f"L={ch.contraction_length:g} m, exit {ch.exit}, "
                     f"h_in={inflow[0] * 1e3:.3g} mm, u_in={inflow[1] / inflow[0]:.3g} m/s",
            "phi": phi, "b0": ch.b0, "ratio": ch.ratio, "L": ch.contraction_length,
            "contraction_start": ch.z_start, "length": ch.length, "exit": ch.exit,
            "geometry": str(a.geometry or ""), "h_gate": h_in,
            "u_in": a.u_in, "alpha_in": a.alpha_in, "alpha_bulk": alpha_bulk,
            "model_h_in": inflow[0], "model_q_in": inflow[1], "cells": a.cells,
            "initial": a.initial, "lid": lid, "wall_mu": a.wall_mu,
            "constants": str(a.constants or CONSTANTS),
            "constants_status": str(const.get("status", ""))}
    for p in write_outputs(Path(a.out), results, ch, meta, phi, plot=not a.no_plot):
        print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
