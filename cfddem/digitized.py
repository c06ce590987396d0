"""Two-column digitizer files (x, y) -> a reference CSV in the :mod:`cfddem.compare` schema.

A digitizer (WebPlotDigitizer, Engauge, g3data, ...) exports the points read off a figure as
two columns, in the figure's units and in the order they were clicked. This command scales
them to the run's units, sorts them along the abscissa and writes (or appends) the rows
``quantity,coordinate,position,value,uncertainty,source``::

    python -m cfddem.digitized fig3b.csv --quantity depth --coordinate z \\
        --x-scale 0.01 --y-scale 0.001 --source "Vreman2007 Fig. 3b" \\
        -o cases/chuteDry/reference/vreman2007.csv

* ``position = x * x_scale + x_offset``, ``value = y * y_scale + y_offset`` (e.g. cm -> m:
  ``--x-scale 0.01``; a figure whose stream origin is elsewhere: ``--x-offset``);
* input: one point per line, separated by a comma, semicolon, tab or blanks; lines starting
  with ``#`` and one header line (words) before the first point are skipped; a decimal comma
  is accepted when the separator is not a comma (``0,5;1,2`` or ``0,5 1,2``);
* points with the same position (a digitizer's double click) are averaged, with a note;
* ``--uncertainty`` gives every point the same standard deviation (units of the value);
* ``--append`` adds the series to an existing reference file (its header and rows kept);
  a series (source, quantity, coordinate) already in it is an error, as is any malformed line
  of the input (``file:line: what is wrong``, exit status 2).

The result is read back with :func:`cfddem.compare.read_reference` before the command returns.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .compare import ReferenceError, Series, read_reference, write_reference


class DigitizerError(ValueError):
    """A malformed digitizer file; the message is ``file:line: what is wrong``."""


def _cells(line: str) -> list[str]:
    """Split a line: ``;`` or tab separated, or two comma-separated cells, or blank separated;
    in the first and the last case a comma is a decimal comma."""
    if ";" in line or "\t" in line:
        return [c.strip().replace(",", ".") for c in re.split(r"[;\t]+", line) if c.strip()]
    if "," in line:
        parts = [c.strip() for c in line.split(",")]
        if len(parts) == 2 and not any(len(c.split()) > 1 for c in parts):
            return parts
    return [c.replace(",", ".") for c in line.split()]


def read_points(path: str | Path) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """The (x, y) points of a two-column digitizer file and their line numbers, file order."""
    xs, ys, lines = [], [], []
    seen_data = seen_header = False
    with open(path, newline="") as f:
        for lineno, line in enumerate(f, 1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            cells = _cells(s)
            try:
                vals = [float(c) for c in cells]
            except ValueError:
                if not seen_data and not seen_header:   # one header line before the data
                    seen_header = True
                    continue
                raise DigitizerError(f"{path}:{lineno}: not two numbers: {s!r}") from None
            if len(vals) != 2:
                raise DigitizerError(f"{path}:{lineno}: {len(vals)} values, expected 2 (x, y): "
                                     f"{s!r}")
            if not all(np.isfinite(vals)):
                raise DigitizerError(f"{path}:{lineno}: not finite: {s!r}")
            seen_data = True
            xs.append(vals[0])
            ys.append(vals[1])
            lines.append(lineno)
    if not xs:
        raise DigitizerError(f"{path}:1: no points (two numbers per line)")
    return np.array(xs), np.array(ys), lines


def convert(path: str | Path, quantity: str, coordinate: str, source: str,
            x_scale: float = 1.0, y_scale: float = 1.0, x_offset: float = 0.0,
            y_offset: float = 0.0, uncertainty: float | None = None
            ) -> tuple[Series, list[str]]:
    """A digitizer file as one reference :class:`~cfddem.compare.Series` (sorted, scaled,
    duplicates averaged) and notes on what was changed."""
    if not quantity or not coordinate:
        raise DigitizerError("give the quantity and the coordinate")
    if x_scale == 0 or y_scale == 0:
        raise DigitizerError("a scale of 0 would collapse the points")
    if uncertainty is not None and not (np.isfinite(uncertainty) and uncertainty >= 0):
        raise DigitizerError(f"uncertainty must be >= 0, got {uncertainty}")
    x, y, _ = read_points(path)
    pos = x * x_scale + x_offset
    val = y * y_scale + y_offset
    notes = []
    order = np.argsort(pos, kind="stable")
    if np.any(np.diff(order) < 0):
        notes.append(f"{path}: points sorted by position")
    pos, val = pos[order], val[order]
    upos, inv, cnt = np.unique(pos, return_inverse=True, return_counts=True)
    if upos.size < pos.size:
        val = np.bincount(inv, weights=val) / cnt
        notes.append(f"{path}: {pos.size - upos.size} point(s) at a repeated position averaged")
        pos = upos
    unc = None if uncertainty is None else np.full(pos.size, float(uncertainty))
    return Series(source, quantity, coordinate, pos, val, unc, 0, str(path)), notes


def write(series: Series, out: str | Path, append: bool = False) -> list[Series]:
    """Write (or append) the series; returns the whole file's series as read back."""
    out = Path(out)
    old: list[Series] = []
    if append and out.exists():
        old = read_reference(out, allow_empty=True)
        key = (series.source, series.quantity, series.coordinate)
        if any((s.source, s.quantity, s.coordinate) == key for s in old):
            raise DigitizerError(f"{out}: already has the series {series.quantity} vs "
                                 f"{series.coordinate} ({series.source}): give another --source "
                                 "or write a new file")
        comments = [ln for ln in out.read_text().splitlines() if ln.startswith("#")]
    else:
        comments = []
    write_reference(out, old + [series])
    if comments:
        out.write_text("\n".join(comments) + "\n" + out.read_text())
    return read_reference(out)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.digitized", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("points", help="two-column digitizer file (x, y)")
    p.add_argument("--quantity", required=True, help="profile column: alpha, depth, u, Fr, ...")
    p.add_argument("--coordinate", required=True, help="abscissa column of the profiles: z or "
                   "x/L")
    p.add_argument("--source", required=True, help="label of the series (figure, paper)")
    p.add_argument("--x-scale", type=float, default=1.0, help="position = x * scale + offset")
    p.add_argument("--y-scale", type=float, default=1.0, help="value = y * scale + offset")
    p.add_argument("--x-offset", type=float, default=0.0)
    p.add_argument("--y-offset", type=float, default=0.0)
    p.add_argument("--uncertainty", type=float, help="one standard deviation for every point "
                   "(units of the value)")
    p.add_argument("-o", "--out", required=True, help="reference CSV to write")
    p.add_argument("--append", action="store_true", help="add to an existing reference CSV")
    a = p.parse_args(argv)
    try:
        s, notes = convert(a.points, a.quantity, a.coordinate, a.source, a.x_scale, a.y_scale,
                           a.x_offset, a.y_offset, a.uncertainty)
        allser = write(s, a.out, a.append)
    except (DigitizerError, ReferenceError, FileNotFoundError) as exc:
        print(f"digitized: error: {exc}", file=sys.stderr)
        return 2
    for n in notes:
        print(f"digitized: {n}", file=sys.stderr)
    print(f"{a.out}: {s.position.size} points of {s.quantity} vs {s.coordinate} ({s.source}), "
          f"{s.position[0]:g} .. {s.position[-1]:g}; {len(allser)} series in the file")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
