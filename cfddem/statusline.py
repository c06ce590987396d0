"""One status line on a stream (stderr by default), for progress shown while something runs.

On a terminal the line is rewritten in place (cut to the terminal's width, so it never wraps);
anywhere else (a file, a pipe, a batch job's output) a new line is written at most every
``every`` seconds, so a log is not flooded. The last state always shows on ``close``.
"""

from __future__ import annotations

import shutil
import sys
import time
from collections.abc import Callable
from typing import TextIO

MIN_COLUMNS = 20     # a line is never cut shorter than this, however narrow the terminal says it is


class StatusLine:
    def __init__(self, stream: TextIO | None = None, every: float = 10.0,
                 clock: Callable[[], float] = time.monotonic):
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.every, self.clock = every, clock
        self._written: str | None = None      # the last text written
        self._latest: str | None = None       # the last text shown (maybe held back)
        self._at: float | None = None         # clock of the last line written (not a tty)
        self._width = 0

    def show(self, text: str) -> None:
        self._latest = text
        if self.tty:
            text = text[:max(MIN_COLUMNS, shutil.get_terminal_size().columns - 1)]
            self.stream.write("\r" + text + " " * max(0, self._width - len(text)))
            self._width = len(text)
            self._written = text
        else:
            now = self.clock()
            if self._at is not None and now - self._at < self.every:
                return
            self.stream.write(text + "\n")
            self._at, self._written = now, text
        self.stream.flush()

    def close(self, text: str | None = None) -> None:
        """Show ``text`` (or the last state held back) and end the line."""
        final = text if text is not None else self._latest
        if self.tty:
            if final is not None:
                self.show(final)
            if self._written is not None:
                self.stream.write("\n")
        elif final is not None and final != self._written:
            self.stream.write(final + "\n")
            self._written = final
        self.stream.flush()
