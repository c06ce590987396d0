"""Steady-state detection from time series (particle count, mass flux), not a fixed start time.

Method (per series ``y(t)``):

1. smooth with a trailing moving average over ``window`` samples;
2. reference level = mean of the raw series over its last ``tail`` fraction;
3. tolerance band = ``max(rel_tol * |ref|, nsigma * sigma / sqrt(window))``, sigma the scatter
   of the tail about a straight-line fit (the noise, without any trend);
4. the series is steady from the first sample after which the smoothed series stays inside the
   band up to the end;
5. the tail must not drift: if a straight-line fit over the tail changes by more than the band
   over the tail's duration, and its slope is significant (> nsigma standard errors), the
   series is reported as *not steady*.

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
    yt, tt = y[-ntail:], t[-ntail:]
    ref = float(np.mean(yt))
    drift, significant, noise = 0.0, False, float(np.std(yt))
    if np.ptp(tt) > 0:
        x = tt - tt.mean()
        slope = float(np.sum(x * (yt - ref)) / np.sum(x * x))
        resid = yt - ref - slope * x
        noise = float(np.sqrt(np.sum(resid ** 2) / max(ntail - 2, 1)))
        se = noise / float(np.sqrt(np.sum(x * x)))
        drift = abs(slope) * float(np.ptp(tt))
        significant = abs(slope) > nsigma * se      # a trend, not the noise of the fit
    # the smoothed series fluctuates by noise/sqrt(window) about a steady level
    band = max(rel_tol * abs(ref), nsigma * noise / np.sqrt(window), 1e-300)
    outside = np.nonzero(np.abs(ys - ref) > band)[0]
    first = 0 if outside.size == 0 else int(outside[-1]) + 1
    if (drift > band and significant) or first >= y.size - ntail // 2:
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
