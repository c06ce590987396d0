"""CSV input/output shared by the commands (one place, no copy-paste).

Profile CSVs are "wide": a header row of column names, one row per stream position, numbers
with ``%.8g``, empty cells for NaN. Lines starting with ``#`` are comments (metadata such as
the averaging window are written there as ``# key: value``).
"""

from __future__ import annotations

import csv
import json
from collections.abc import Mapping
from pathlib import Path

import numpy as np


class TableError(ValueError):
    """A CSV file is malformed; the message names the file and the line."""


def write_table(path: str | Path, columns: Mapping[str, np.ndarray],
                meta: Mapping[str, object] | None = None) -> None:
    """Write equal-length 1-D arrays as a wide CSV, with optional ``# key: value`` lines."""
    names = list(columns)
    arrs = [np.asarray(columns[n], float).ravel() for n in names]
    n = {a.size for a in arrs}
    if len(n) > 1:
        raise ValueError(f"columns of unequal length: { {k: a.size for k, a in zip(names, arrs)} }")
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        for k, v in (meta or {}).items():
            f.write(f"# {k}: {v}\n")
        w = csv.writer(f)
        w.writerow(names)
        for row in zip(*arrs):
            w.writerow(["" if not np.isfinite(v) else f"{v:.8g}" for v in row])


def read_table(path: str | Path) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    """Read a wide numeric CSV written by :func:`write_table` -> (columns, meta)."""
    meta: dict[str, str] = {}
    header: list[str] | None = None
    rows: list[list[float]] = []
    with open(path, newline="") as f:
        for lineno, line in enumerate(f, 1):
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                if ":" in s:
                    k, v = s[1:].split(":", 1)
                    meta[k.strip()] = v.strip()
                continue
            cells = next(csv.reader([s]))
            if header is None:
                header = [c.strip() for c in cells]
                continue
            if len(cells) != len(header):
                raise TableError(f"{path}:{lineno}: {len(cells)} values, header has "
                                 f"{len(header)} columns")
            try:
                rows.append([float(c) if c.strip() else np.nan for c in cells])
            except ValueError:
                raise TableError(f"{path}:{lineno}: non-numeric value in {cells}") from None
    if header is None:
        raise TableError(f"{path}: empty file (no header)")
    data = np.array(rows, float).reshape(-1, len(header))
    return {h: data[:, i] for i, h in enumerate(header)}, meta


def write_json(path: str | Path, obj: object) -> None:
    """Write JSON with NaN/inf turned into null."""
    def clean(o):
        if isinstance(o, float) and not np.isfinite(o):
            return None
        if isinstance(o, (np.floating, np.integer)):
            return clean(o.item())
        if isinstance(o, dict):
            return {k: clean(v) for k, v in o.items()}
        if isinstance(o, (list, tuple)):
            return [clean(v) for v in o]
        if isinstance(o, np.ndarray):
            return clean(o.tolist())
        return o
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(json.dumps(clean(obj), indent=2) + "\n")
