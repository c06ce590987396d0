"""1-D shallow (granular) flow through a channel contraction: the project's own reference.

Model and assumptions (Vreman et al. 2007, J. Fluid Mech. 578; Akers & Bokhove 2008, Phys.
Fluids 20):

* steady, width- and depth-averaged flow, hydrostatic pressure ``g_n h^2 / 2`` with the normal
  gravity ``g_n = g cos(phi)``; the Froude number here is ``Fr = u / sqrt(g_n h)``
  (``Fr_gcos`` of :mod:`cfddem.averaging`);
* the slope's gravity is balanced by basal friction (the flow is uniform without the
  contraction), so smooth flow conserves mass ``Q = b h u`` and energy ``E = h + u^2 / (2 g_n)``;
* jumps conserve mass and momentum: ``h1/h0 = (sqrt(1 + 8 Fr^2) - 1) / 2``;
* the contraction narrows from ``b_0`` to ``b_c`` (linearly over length L for positions) and
  the flow leaves freely at its end (critical control where it is choked).

Regimes for an upstream Froude number ``F`` and ratio ``B = b_c / b_0``:

* ``F > 1`` and ``B >= B_jump(F) = B_crit(F_1(F))`` (``F_1``: Froude number behind a jump
  standing at the entrance): **smooth supercritical** flow only;
* ``B_crit(F) <= B < B_jump(F)``: smooth supercritical flow *or* a **steady jump** in the
  contraction (multiple steady states; which is reached depends on the history -- a jump is
  there if the chute started blocked/filled); :func:`jump_position` gives where it stands;
* ``B < B_crit(F) = F (3 / (2 + F^2))^(3/2)``: the flow is choked, a bore runs upstream and a
  **reservoir** (subcritical flow, critical at the throat) fills the chute upstream;
* ``F < 1``: smooth **subcritical** flow if ``B >= B_crit(F)``, else a reservoir.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .closures import G

BISECTIONS = 80      # halvings of a bracket: 2^-80 of it, below double round-off
ROUND_OFF = 1e-12    # relative: the lowest supercritical depth tried, and the slack of E >= 1.5 h_c


def critical_ratio(fr: np.ndarray | float) -> np.ndarray | float:
    """``B_crit(F) = F (3/(2+F^2))^(3/2)``: smallest b_c/b_0 passed by smooth flow of Froude F."""
    fr = np.asarray(fr, float)
    return fr * (3.0 / (2.0 + fr ** 2)) ** 1.5


def jump_depth_ratio(fr: np.ndarray | float) -> np.ndarray | float:
    """Depth ratio of a (steady) jump ``h1/h0 = (sqrt(1+8 Fr^2) - 1)/2``."""
    return 0.5 * (np.sqrt(1.0 + 8.0 * np.asarray(fr, float) ** 2) - 1.0)


def froude_after_jump(fr: np.ndarray | float) -> np.ndarray | float:
    """Froude number behind a steady jump: ``F1 = F (h0/h1)^(3/2)`` (mass conservation)."""
    return np.asarray(fr, float) * jump_depth_ratio(fr) ** -1.5


def jump_ratio_boundary(fr: np.ndarray | float) -> np.ndarray | float:
    """``B_jump(F)``: above it no steady jump can stand in the contraction (for F > 1)."""
    return critical_ratio(froude_after_jump(fr))


def smooth_depth(q: np.ndarray | float, b: np.ndarray | float, energy: np.ndarray | float,
                 branch: str) -> np.ndarray:
    """Depth of smooth flow with flux ``q`` (= b h u) at width ``b`` and energy ``E``.

    Solves ``h + q^2/(2 b^2 h^2) = E`` (units: g_n = 1) on the ``"super"`` (h < h_c) or
    ``"sub"`` (h > h_c) branch by bisection; NaN where ``E < 1.5 h_c`` (no smooth solution).
    """
    q, b, e = np.broadcast_arrays(*(np.asarray(v, float) for v in (q, b, energy)))
    hc = (q / b) ** (2.0 / 3.0)
    f = lambda h: h + q ** 2 / (2.0 * b ** 2 * h ** 2) - e  # noqa: E731
    if branch == "super":
        lo, hi = np.full(hc.shape, ROUND_OFF) * hc, hc.copy()
    elif branch == "sub":
        lo, hi = hc.copy(), np.maximum(e, hc)
    else:
        raise ValueError("branch must be 'super' or 'sub'")
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        pos = f(mid) > 0
        # on the supercritical branch f decreases with h, on the subcritical it increases
        if branch == "super":
            lo, hi = np.where(pos, mid, lo), np.where(pos, hi, mid)
        else:
            lo, hi = np.where(pos, lo, mid), np.where(pos, mid, hi)
    h = 0.5 * (lo + hi)
    return np.where(e >= 1.5 * hc * (1 - ROUND_OFF), h, np.nan)


@dataclass
class Prediction:
    """Regime and characteristic numbers (depths in units of the upstream depth h0)."""

    regime: str                   # "supercritical", "jump", "reservoir", "subcritical"
    fr: float
    ratio: float
    b_crit: float
    b_jump: float | None
    multiple_states: bool         # smooth supercritical flow is also possible (jump regime)
    jump_width: float | None = None      # b_j / b_0
    jump_position: float | None = None   # x_j / L in a linear contraction
    jump_fr_upstream: float | None = None
    jump_depth_ratio: float | None = None
    reservoir_depth: float | None = None  # h_r / h0 of the final steady reservoir


def jump_position(fr: float, ratio: float) -> tuple[float, float, float, float] | None:
    """Where a steady jump stands in the contraction, if it can.

    Returns ``(b_j/b_0, x_j/L, F_upstream_of_jump, h1/h_a)`` or None when
    ``B`` is outside ``[B_crit(F), B_jump(F))``. The jump stands where the energy it dissipates
    leaves the subcritical flow behind it exactly critical at the throat:
    ``E1(b_j) = 1.5 (Q / b_c)^(2/3)`` (unique: the loss grows with the upstream Froude number,
    which grows with b along the supercritical branch).
    """
    if fr <= 1.0 or not (critical_ratio(fr) <= ratio < jump_ratio_boundary(fr)):
        return None
    q, e0 = fr, 1.0 + 0.5 * fr ** 2          # h0 = 1, b0 = 1, g_n = 1
    e_req = 1.5 * (q / ratio) ** (2.0 / 3.0)

    def e1(b: float) -> float:
        ha = float(smooth_depth(q, b, e0, "super"))
        fa = q / (b * ha ** 1.5)
        h1 = ha * float(jump_depth_ratio(fa))
        return h1 + q ** 2 / (2.0 * b ** 2 * h1 ** 2)

    lo, hi = ratio, 1.0                       # e1(lo) >= e_req >= e1(hi)
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if e1(mid) > e_req else (lo, mid)
    bj = 0.5 * (lo + hi)
    ha = float(smooth_depth(q, bj, e0, "super"))
    fa = q / (bj * ha ** 1.5)
    return bj, (1.0 - bj) / (1.0 - ratio), fa, float(jump_depth_ratio(fa))


def predict(fr: float, ratio: float) -> Prediction:
    """The regime of flow with upstream Froude number ``fr`` through ``b_c/b_0 = ratio``."""
    if not (fr > 0 and 0 < ratio <= 1):
        raise ValueError(f"need Fr > 0 and 0 < b_c/b_0 <= 1, got Fr={fr}, ratio={ratio}")
    bc = float(critical_ratio(fr))
    if fr <= 1.0:
        if ratio >= bc:
            return Prediction("subcritical", fr, ratio, bc, None, False)
        return Prediction("reservoir", fr, ratio, bc, None, False,
                          reservoir_depth=_reservoir_depth(fr, ratio))
    bj = float(jump_ratio_boundary(fr))
    if ratio >= bj:
        return Prediction("supercritical", fr, ratio, bc, bj, False)
    if ratio >= bc:
        j = jump_position(fr, ratio)
        assert j is not None
        return Prediction("jump", fr, ratio, bc, bj, True, j[0], j[1], j[2], j[3])
    return Prediction("reservoir", fr, ratio, bc, bj, False,
                      reservoir_depth=_reservoir_depth(fr, ratio))


def _reservoir_depth(fr: float, ratio: float) -> float:
    """Upstream depth of subcritical flow of the inflow's flux that is critical at the throat."""
    q = fr
    return float(smooth_depth(q, 1.0, 1.5 * (q / ratio) ** (2.0 / 3.0), "sub"))


def profile(fr: float, ratio: float, n: int = 101, state: str | None = None) -> dict[str, np.ndarray]:
    """Steady profile along a linear contraction, ``x/L`` in [0, 1].

    Returns ``x/L``, ``b/b0``, ``h/h0``, ``u/u0`` and ``Fr``. ``state`` forces
    ``"supercritical"`` in the multiple-states range (default: the :func:`predict` regime).
    """
    p = predict(fr, ratio)
    regime = state or p.regime
    s = np.linspace(0.0, 1.0, n)
    b = 1.0 - (1.0 - ratio) * s
    q, e0 = fr, 1.0 + 0.5 * fr ** 2
    if regime in ("supercritical", "subcritical"):
        h = smooth_depth(q, b, e0, "super" if fr > 1 else "sub")
    elif regime == "jump":
        e1 = 1.5 * (q / ratio) ** (2.0 / 3.0)
        h = np.where(s < p.jump_position, smooth_depth(q, b, e0, "super"),
                     smooth_depth(q, b, e1, "sub"))
        h[-1] = (q / ratio) ** (2.0 / 3.0)
    elif regime == "reservoir":
        e1 = 1.5 * (q / ratio) ** (2.0 / 3.0)
        h = smooth_depth(q, b, e1, "sub")
        h[-1] = (q / ratio) ** (2.0 / 3.0)
    else:
        raise ValueError(f"unknown state {regime}")
    u = q / (b * h)
    return {"x/L": s, "b/b0": b, "h/h0": h, "u/u0": u / fr, "Fr": u / np.sqrt(h)}


def plot_regime_map(path: str | Path, fr_max: float = 6.0,
                    points: Sequence[tuple[float, float, str]] = ()) -> Path:
    """Regime diagram in the (Fr, b_c/b_0) plane with the two boundaries."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    f = np.linspace(0.05, fr_max, 400)
    fs = f[f > 1]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(f, critical_ratio(f), "k-", label=r"$B_{crit}=Fr(3/(2+Fr^2))^{3/2}$")
    ax.plot(fs, jump_ratio_boundary(fs), "k--", label=r"$B_{jump}=B_{crit}(Fr_1)$")
    for fr, b, lab in points:
        ax.plot(fr, b, "o", label=lab)
    ax.text(3.5, 0.9, "supercritical", ha="center")
    ax.text(3.5, 0.15, "reservoir (choked)", ha="center")
    ax.text(0.5, 0.9, "subcritical", ha="center")
    ax.set_xlabel(r"upstream Fr = $u/\sqrt{g h\cos\phi}$")
    ax.set_ylabel(r"$b_c/b_0$")
    ax.set_ylim(0, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return Path(path)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.theory", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fr", type=float, required=True, help="upstream Froude number "
                   "u/sqrt(g cos(phi) h)")
    p.add_argument("--ratio", type=float, required=True, help="b_c/b_0")
    p.add_argument("--state", choices=["supercritical", "jump"], help="force a state in the "
                   "multiple-states range")
    p.add_argument("--h0", type=float, help="upstream depth [m]: write dimensional depth/u")
    p.add_argument("--g", type=float, default=G)
    p.add_argument("--angle", type=float, default=0.0, help="inclination [deg]")
    p.add_argument("--origin", type=float, help="stream position of the contraction start [m]: "
                   "adds a dimensional coordinate")
    p.add_argument("--length", type=float, help="contraction length L [m]")
    p.add_argument("--coord", default="z", help="name of the dimensional coordinate")
    p.add_argument("--csv", help="write the profile as a reference CSV (cfddem.compare schema)")
    p.add_argument("--map", help="write the regime diagram PNG")
    p.add_argument("-n", type=int, default=101)
    a = p.parse_args(argv)
    pr = predict(a.fr, a.ratio)
    for k, v in vars(pr).items():
        print(f"{k:>18s}: {v}")
    if a.csv:
        from .compare import Series, write_reference
        prof = profile(a.fr, a.ratio, a.n, a.state)
        src = f"shallow-flow theory Fr={a.fr:g} B={a.ratio:g}"
        coords = [("x/L", prof["x/L"])]
        if a.origin is not None and a.length:
            coords.append((a.coord, a.origin + a.length * prof["x/L"]))
        ser = []
        for cname, x in coords:
            ser.append(Series(src, "Fr_gcos", cname, x, prof["Fr"], None, 0))
            if a.h0:
                gn = a.g * np.cos(np.radians(a.angle))
                u0 = a.fr * np.sqrt(gn * a.h0)
                ser.append(Series(src, "depth", cname, x, prof["h/h0"] * a.h0, None, 0))
                ser.append(Series(src, "u", cname, x, prof["u/u0"] * u0, None, 0))
            else:
                ser.append(Series(src, "h/h0", cname, x, prof["h/h0"], None, 0))
                ser.append(Series(src, "u/u0", cname, x, prof["u/u0"], None, 0))
        write_reference(a.csv, ser)
        print(a.csv)
    if a.map:
        print(plot_regime_map(a.map, points=[(a.fr, a.ratio, "this case")]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
