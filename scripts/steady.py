"""Steady-state detection from time series (particle count, mass flux), not a fixed start time.

Method (per series ``y(t)``):

1. smooth with a trailing moving average over ``window`` samples;
2. reference level = mean of the raw series over its last ``tail`` fraction;
3. tolerance band = ``max(rel_tol * |ref|, nsigma * std(smoothed tail))``;
4. the series is steady from the first sample after which the smoothed series stays inside the
   band up to the end;
5. the tail must not drift: a straight-line fit over the tail may change by at most the band
   over the tail's duration, else the series is reported as *not steady*.

The steady time of several series is the latest of theirs (:func:`detect_many`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class SteadyResult:
    """Outcome of a detection: ``t_steady`` is None when the series never settles."""

    t_steady: float | None
    reference: float
    band: float
    drift: float
    name: str = ""

    @property
    def steady(self) -> bool:
        return self.t_steady is not None


def moving_average(y: np.ndarray, window: int) -> np.ndarray:
    """Trailing moving average; the first ``window-1`` samples average what is available."""
    y = np.asarray(y, float)
    c = np.cumsum(np.insert(y, 0, 0.0))
    n = np.arange(1, y.size + 1)
    lo = np.maximum(0, n - window)
    return (c[n] - c[lo]) / (n - lo)


def detect_steady(t: np.ndarray, y: np.ndarray, rel_tol: float = 0.05, window: int = 5,
                  tail: float = 0.3, nsigma: float = 3.0, name: str = "") -> SteadyResult:
    """Detect the start of the steady state of one series (see the module docstring)."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    if t.size != y.size or t.size < 3:
        raise ValueError(f"steady-state detection of {name or 'series'} needs >= 3 samples "
                         f"(got {y.size})")
    window = max(1, min(window, y.size // 3))
    ntail = max(3, int(round(tail * y.size)))
    ys = moving_average(y, window)
    ref = float(np.mean(y[-ntail:]))
    band = max(rel_tol * abs(ref), nsigma * float(np.std(ys[-ntail:])), 1e-300)
    tt = t[-ntail:]
    slope = np.polyfit(tt - tt.mean(), y[-ntail:], 1)[0] if np.ptp(tt) > 0 else 0.0
    drift = float(abs(slope) * np.ptp(tt))
    outside = np.nonzero(np.abs(ys - ref) > band)[0]
    first = 0 if outside.size == 0 else int(outside[-1]) + 1
    if drift > band or first >= y.size - ntail // 2:
        return SteadyResult(None, ref, band, drift, name)
    # the moving average lags by about half a window: report the start of the window
    start = max(0, first - (window - 1))
    return SteadyResult(float(t[start]), ref, band, drift, name)


def detect_many(t: np.ndarray, series: dict[str, np.ndarray], **kw) -> tuple[float | None,
                                                                             list[SteadyResult]]:
    """Steady time of several series: the latest of their steady times (None if any fails)."""
    res = [detect_steady(t, y, name=k, **kw) for k, y in series.items()]
    if any(not r.steady for r in res):
        return None, res
    return max(r.t_steady for r in res), res  # type: ignore[type-var]


def slab_flux(pos_s: np.ndarray, vel_s: np.ndarray, mass: np.ndarray, planes: np.ndarray,
              half_width: float) -> np.ndarray:
    """Instantaneous mass flux through planes ``s = planes[k]`` estimated from a slab.

    ``Q_k = sum_{|s_i - s_k| < half_width} m_i v_i / (2 half_width)`` [kg/s], which needs no
    particle tracking between frames.
    """
    d = pos_s[None, :] - np.asarray(planes)[:, None]
    inside = np.abs(d) < half_width
    return (inside * (mass * vel_s)[None, :]).sum(axis=1) / (2.0 * half_width)
