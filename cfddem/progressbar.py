"""A progress bar with a total for long commands (on stderr): count, share done and the time
left as h:mm:ss from the recent rate.

The rate is taken over the last 5 % of the wall time so far (at least the last 30 s), as the
solver's own progress line does: the cost per item changes during a run (dumps grow as a bed
fills), so a whole-run average lags behind it. ``track(items, label)`` wraps an iterable.
"""

from __future__ import annotations

import collections
import math
import time
from collections.abc import Callable, Iterable, Iterator
from typing import TextIO, TypeVar

from .statusline import StatusLine

T = TypeVar("T")

WINDOW_FRACTION = 0.05
MIN_WINDOW = 30.0       # [s]
REDRAW = 0.2            # [s] between redraws on a terminal: at most 5 a second


def hms(seconds: float | None) -> str:
    """Seconds as h:mm:ss; '-:--:--' when unknown."""
    if seconds is None or not math.isfinite(seconds) or seconds < 0 or seconds > 1e12:
        return "-:--:--"
    s = int(round(seconds))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


class ProgressBar:
    def __init__(self, total: int, label: str, stream: TextIO | None = None,
                 every: float = 10.0, clock: Callable[[], float] = time.monotonic,
                 width: int = 24):
        self.total, self.label, self.width, self.clock = max(0, int(total)), label, width, clock
        self.n = 0
        self.t0 = clock()
        self._samples: collections.deque[tuple[float, int]] = collections.deque([(self.t0, 0)])
        self._line = StatusLine(stream, every, clock)
        self._shown_at: float | None = None

    def seconds_left(self) -> float | None:
        """The wall seconds left at the recent rate; None while unknown."""
        if self.n >= self.total:
            return 0.0
        t, n = self._samples[-1]
        t_old, n_old = self._samples[0]
        if t <= t_old or n <= n_old:
            return None
        return (self.total - self.n) * (t - t_old) / (n - n_old)

    def text(self) -> str:
        share = self.n / self.total if self.total else 1.0
        filled = int(round(self.width * min(share, 1.0)))
        return (f"{self.label} [{'#' * filled}{'.' * (self.width - filled)}] "
                f"{self.n}/{self.total} {100 * share:3.0f} %, "
                f"elapsed {hms(self.clock() - self.t0)}, ETA {hms(self.seconds_left())}")

    def update(self, n: int = 1) -> None:
        self.to(self.n + n)

    def to(self, n: int) -> None:
        """``n`` items done (a count that may jump, as files skipped in a pass)."""
        self.n = n
        now = self.clock()
        self._samples.append((now, self.n))
        window = max(MIN_WINDOW, WINDOW_FRACTION * (now - self.t0))
        # keep the newest sample that is still at least one window old
        while len(self._samples) > 2 and now - self._samples[1][0] >= window:
            self._samples.popleft()
        # a terminal is redrawn at most every REDRAW s (StatusLine spaces the other lines)
        if self._shown_at is None or now - self._shown_at >= REDRAW or self.n >= self.total:
            self._shown_at = now
            self._line.show(self.text())

    def close(self) -> None:
        self._line.close(self.text())

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def track(items: Iterable[T], label: str, total: int | None = None, enabled: bool = True,
          **kw) -> Iterator[T]:
    """Yield from ``items`` with a progress bar (``total`` defaults to ``len(items)``)."""
    if not enabled:
        yield from items
        return
    n = total if total is not None else len(items)  # type: ignore[arg-type]
    with ProgressBar(n, label, **kw) as bar:
        for item in items:
            yield item
            bar.update()
