"""Compare a run's profiles with a reference dataset: error norms (CSV, JSON) and overlay PNGs.

Reference CSV schema (long format, one value per row; ``#`` lines are comments)::

    quantity,coordinate,position,value,uncertainty,source
    depth,z,0.10,0.0081,0.0005,Vreman2007 experiment
    depth,z,0.20,0.0090,,Vreman2007 experiment
    alpha,x/L,0.0,0.55,,shallow-flow theory

* ``quantity``   -- a column of the run's profile CSV (``alpha``, ``depth``, ``u``, ``Fr``, ...);
* ``coordinate`` -- the name of the profile column used as abscissa (``z``, ``x/L``, ...);
* ``position``   -- the abscissa value (SI units for dimensional coordinates);
* ``value``      -- the reference value (SI units, same as the run's column);
* ``uncertainty``-- optional (column or cell may be empty), one standard deviation;
* ``source``     -- optional label (default: the file's name).

Rows of one (source, quantity, coordinate) series must have strictly increasing positions.

Norms, per series, of ``e_i = run(position_i) - value_i`` where ``run`` is the profile linearly
interpolated at the reference positions (points outside the run's range, or where the run has
no value, are left out and counted in ``n_outside``):
``L1 = mean |e|``, ``L2 = sqrt(mean e^2)``, ``max = max |e|``, the relative versions divided by
``mean |value|``, and, with uncertainties, ``chi2 = mean (e/sigma)^2`` and the fraction of points
within one sigma.

Command::

    python -m cfddem.compare run/post/profiles.csv reference.csv --out run/post/compare

``--reference-dir DIR`` adds every ``DIR/*.csv`` (files with a header but no data rows, such as
a scene's ``reference/template.csv``, are skipped with a note). ``--ratio B`` (b_c/b_0) adds the
1-D shallow-flow theory's regime (:func:`cfddem.theory.predict`) for each upstream Froude
number at hand -- the run's, and every reference series of ``Fr``/``Fr_gcos`` with a point at
the contraction entrance -- in ``regime.json`` (the regime is a word, not a value of the schema).
The theory's Froude number is ``u/sqrt(g cos(phi) h)``: a reference's ``Fr`` is converted with
the run's inclination (``angle_deg`` of the profile CSV, or ``--angle``).
"""

from __future__ import annotations

import argparse
import csv
import sys
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .tables import TableError, read_table, write_json

REQUIRED = ("quantity", "coordinate", "position", "value")
OPTIONAL = ("uncertainty", "source")


class ReferenceError(TableError):
    """A malformed reference file; the message is ``file:line: what is wrong``."""


@dataclass
class Series:
    """One reference series (rows of the same source, quantity and coordinate)."""

    source: str
    quantity: str
    coordinate: str
    position: np.ndarray
    value: np.ndarray
    uncertainty: np.ndarray | None
    first_line: int
    file: str = ""


def read_reference(path: str | Path, allow_empty: bool = False) -> list[Series]:
    """Parse and validate a reference CSV (see the module docstring for the schema).

    ``allow_empty``: a file with a header but no data rows (a template) gives ``[]``.

    Raises:
        ReferenceError: missing columns, non-numeric cells, unsorted or repeated positions,
            wrong number of cells -- naming the file and the line.
    """
    path = str(path)
    default_source = Path(path).stem
    header: list[str] | None = None
    groups: dict[tuple[str, str, str], dict] = {}
    with open(path, newline="") as f:
        for lineno, line in enumerate(f, 1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            cells = [c.strip() for c in next(csv.reader([s]))]
            if header is None:
                header = [c.lower() for c in cells]
                missing = [c for c in REQUIRED if c not in header]
                if missing:
                    raise ReferenceError(f"{path}:{lineno}: header lacks required column(s) "
                                         f"{', '.join(missing)} (header: {', '.join(cells)}; "
                                         f"required: {', '.join(REQUIRED)})")
                unknown = [c for c in header if c not in REQUIRED + OPTIONAL]
                if unknown:
                    raise ReferenceError(f"{path}:{lineno}: unknown column(s) "
                                         f"{', '.join(unknown)}")
                continue
            if len(cells) != len(header):
                raise ReferenceError(f"{path}:{lineno}: {len(cells)} cells but the header has "
                                     f"{len(header)} columns")
            row = dict(zip(header, cells))
            for c in ("quantity", "coordinate"):
                if not row[c]:
                    raise ReferenceError(f"{path}:{lineno}: empty '{c}'")
            num = {}
            for c in ("position", "value", "uncertainty"):
                if c not in row or (c == "uncertainty" and row[c] == ""):
                    num[c] = np.nan
                    continue
                try:
                    num[c] = float(row[c])
                except ValueError:
                    raise ReferenceError(f"{path}:{lineno}: column '{c}' is not a number: "
                                         f"{row[c]!r}") from None
                if not np.isfinite(num[c]):
                    raise ReferenceError(f"{path}:{lineno}: column '{c}' is not finite: "
                                         f"{row[c]!r}")
            if np.isfinite(num["uncertainty"]) and num["uncertainty"] < 0:
                raise ReferenceError(f"{path}:{lineno}: negative uncertainty")
            key = (row.get("source") or default_source, row["quantity"], row["coordinate"])
            g = groups.setdefault(key, {"pos": [], "val": [], "unc": [], "line": lineno})
            if g["pos"] and num["position"] <= g["pos"][-1]:
                raise ReferenceError(
                    f"{path}:{lineno}: position {num['position']:g} of series {key[1]} vs "
                    f"{key[2]} ({key[0]}) is not greater than the previous one "
                    f"({g['pos'][-1]:g}): positions must be sorted, increasing, no repeats")
            g["pos"].append(num["position"])
            g["val"].append(num["value"])
            g["unc"].append(num["uncertainty"])
    if header is None:
        raise ReferenceError(f"{path}:1: empty reference file (no header)")
    if not groups:
        if allow_empty:
            return []
        raise ReferenceError(f"{path}: no data rows")
    out = []
    for (src, q, c), g in groups.items():
        unc = np.array(g["unc"])
        out.append(Series(src, q, c, np.array(g["pos"]), np.array(g["val"]),
                          None if np.all(np.isnan(unc)) else unc, g["line"], path))
    return out


def write_reference(path: str | Path, series: Sequence[Series]) -> None:
    """Write series in the reference schema (used by :mod:`cfddem.theory` and tests)."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(REQUIRED + OPTIONAL)
        for s in series:
            unc = s.uncertainty if s.uncertainty is not None else [np.nan] * len(s.position)
            for x, v, u in zip(s.position, s.value, unc):
                w.writerow([s.quantity, s.coordinate, f"{x:.10g}", f"{v:.10g}",
                            "" if not np.isfinite(u) else f"{u:.10g}", s.source])


def interpolate(x: np.ndarray, y: np.ndarray, xq: np.ndarray) -> np.ndarray:
    """Linear interpolation of ``y(x)`` at ``xq``; NaN outside the finite part of the data."""
    x, y, xq = (np.asarray(a, float) for a in (x, y, xq))
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if x.size == 0:
        return np.full(xq.shape, np.nan)
    order = np.argsort(x)
    x, y = x[order], y[order]
    out = np.interp(xq, x, y)
    out[(xq < x[0]) | (xq > x[-1])] = np.nan
    return out


def error_norms(run: np.ndarray, ref: np.ndarray, sigma: np.ndarray | None = None) -> dict:
    """L1 (mean abs), L2 (RMS), max abs of ``run - ref`` over the points where both are finite."""
    run, ref = np.asarray(run, float), np.asarray(ref, float)
    ok = np.isfinite(run) & np.isfinite(ref)
    e = run[ok] - ref[ok]
    n = int(ok.sum())
    res: dict = {"n": n, "n_outside": int(run.size - n)}
    if n == 0:
        res.update(L1=np.nan, L2=np.nan, max=np.nan, L1_rel=np.nan, L2_rel=np.nan,
                   max_rel=np.nan)
        return res
    scale = float(np.mean(np.abs(ref[ok])))
    res.update(L1=float(np.mean(np.abs(e))), L2=float(np.sqrt(np.mean(e ** 2))),
               max=float(np.max(np.abs(e))))
    for k in ("L1", "L2", "max"):
        res[k + "_rel"] = res[k] / scale if scale > 0 else np.nan
    if sigma is not None:
        s = np.asarray(sigma, float)[ok]
        good = np.isfinite(s) & (s > 0)
        if good.any():
            z = e[good] / s[good]
            res["chi2"] = float(np.mean(z ** 2))
            res["within_1sigma"] = float(np.mean(np.abs(z) <= 1.0))
    return res


def compare(profile: dict[str, np.ndarray], reference: Sequence[Series],
            profile_name: str = "run") -> list[dict]:
    """Norms of every reference series against the profile (columns dict).

    Series whose quantity or coordinate the profile lacks are skipped with a warning (a
    reference may carry series in several coordinates); if none is left, it is an error.
    """
    rows, skipped = [], []
    for s in reference:
        missing = [c for c in (s.quantity, s.coordinate) if c not in profile]
        if missing:
            skipped.append(f"{s.file or 'reference'}:{s.first_line}: series {s.quantity} vs "
                           f"{s.coordinate} ({s.source}): the run's profile ({profile_name}) has "
                           f"no column '{missing[0]}'")
            continue
        run_at = interpolate(profile[s.coordinate], profile[s.quantity], s.position)
        n = error_norms(run_at, s.value, s.uncertainty)
        rows.append({"source": s.source, "quantity": s.quantity, "coordinate": s.coordinate, **n})
    if not rows:
        raise ReferenceError("; ".join(skipped) + f" (profile columns: {', '.join(profile)})")
    for msg in skipped:
        warnings.warn(msg + " -- skipped", stacklevel=2)
    return rows


def reference_files(folder: str | Path) -> list[Path]:
    """The ``*.csv`` files of a reference folder, sorted by name."""
    d = Path(folder)
    if not d.is_dir():
        raise FileNotFoundError(f"no reference folder {d}")
    return sorted(d.glob("*.csv"))


def load_references(files: Sequence[str | Path], folders: Sequence[str | Path] = ()
                    ) -> tuple[list[Series], list[str]]:
    """Series of the given files (which must have data) and of every ``*.csv`` in ``folders``
    (templates without data rows are skipped) -> (series, notes on skipped files)."""
    series: list[Series] = []
    notes: list[str] = []
    for f in files:
        series += read_reference(f)
    for d in folders:
        for f in reference_files(d):
            got = read_reference(f, allow_empty=True)
            if not got:
                notes.append(f"{f}: no data rows (a template): skipped")
            series += got
    return series, notes


def upstream_value(x: np.ndarray, y: np.ndarray, at: float) -> float:
    """``y`` at ``x = at`` (linear interpolation), NaN where it is not covered."""
    return float(interpolate(x, y, np.array([at]))[0])


def regimes(profile: dict[str, np.ndarray], reference: Sequence[Series], ratio: float,
            angle_deg: float = 0.0, at: float = 0.0, coordinate: str = "x/L") -> list[dict]:
    """The shallow-flow theory's regime (:func:`cfddem.theory.predict`) for the upstream Froude
    number of the run and of each ``Fr``/``Fr_gcos`` reference series, taken at ``coordinate =
    at`` (default: the contraction entrance, x/L = 0), through ``b_c/b_0 = ratio``.

    The theory's Froude number is ``Fr_gcos = u/sqrt(g cos(phi) h) = Fr / sqrt(cos phi)``.
    """
    from .theory import predict
    cosf = float(np.cos(np.radians(angle_deg)))
    cands: list[tuple[str, float, float]] = []          # (source, Fr, Fr_gcos)
    if coordinate in profile:
        x = profile[coordinate]
        fr = upstream_value(x, profile["Fr"], at) if "Fr" in profile else np.nan
        fg = (upstream_value(x, profile["Fr_gcos"], at) if "Fr_gcos" in profile
              else fr / np.sqrt(cosf))
        if np.isfinite(fg):
            cands.append(("run", fr if np.isfinite(fr) else fg * np.sqrt(cosf), fg))
    for s in reference:
        if s.coordinate != coordinate or s.quantity not in ("Fr", "Fr_gcos"):
            continue
        hit = np.flatnonzero(np.isclose(s.position, at, rtol=0, atol=1e-9))
        if not hit.size:
            continue
        v = float(s.value[hit[0]])
        fr, fg = (v, v / np.sqrt(cosf)) if s.quantity == "Fr" else (v * np.sqrt(cosf), v)
        cands.append((s.source, fr, fg))
    out = []
    for src, fr, fg in cands:
        p = predict(fg, ratio)
        out.append({"source": src, "at": {coordinate: at}, "Fr_upstream": fr,
                    "Fr_gcos_upstream": fg, "angle_deg": angle_deg, **vars(p)})
    return out


NORM_KEYS = ["source", "quantity", "coordinate", "n", "n_outside", "L1", "L2", "max",
             "L1_rel", "L2_rel", "max_rel", "chi2", "within_1sigma"]


def write_norms(rows: list[dict], csv_path: str | Path, json_path: str | Path | None) -> None:
    Path(csv_path).parent.mkdir(parents=True, exist_ok=True)
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(NORM_KEYS)
        for r in rows:
            w.writerow(["" if r.get(k) is None else r.get(k, "") for k in NORM_KEYS])
    if json_path is not None:
        write_json(json_path, rows)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.compare", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("profile", help="the run's profile CSV (cfddem.profiles output)")
    p.add_argument("reference", nargs="*", help="reference CSV file(s) in the schema above")
    p.add_argument("--reference-dir", action="append", default=[], metavar="DIR",
                   help="also every DIR/*.csv (templates without data rows are skipped)")
    p.add_argument("--ratio", type=float, help="b_c/b_0: write regime.json (shallow-flow theory "
                   "for the upstream Froude numbers)")
    p.add_argument("--angle", type=float, help="inclination [deg] for Fr -> Fr_gcos (default: "
                   "the profile CSV's angle_deg)")
    p.add_argument("--upstream-at", type=float, default=0.0, help="x/L of the upstream Froude "
                   "number for the theory (default: %(default)s, the contraction entrance)")
    p.add_argument("--out", default="compare", help="output directory (default: %(default)s)")
    p.add_argument("--label", default="run", help="legend label of the run")
    p.add_argument("--no-plots", action="store_true")
    a = p.parse_args(argv)
    if not a.reference and not a.reference_dir:
        p.error("give reference CSV file(s) or --reference-dir")
    try:
        prof, meta = read_table(a.profile)
        refs, notes = load_references(a.reference, a.reference_dir)
        for n in notes:
            print(f"compare: {n}", file=sys.stderr)
        if not refs:
            # folders holding only templates: nothing to compare, not an error
            print("compare: no reference data in " + ", ".join(map(str, a.reference_dir))
                  + ": nothing compared", file=sys.stderr)
            return 0
        rows = compare(prof, refs, a.profile)
    except (TableError, FileNotFoundError) as exc:
        print(f"compare: error: {exc}", file=sys.stderr)
        return 2
    out = Path(a.out)
    write_norms(rows, out / "norms.csv", out / "norms.json")
    print(out / "norms.csv")
    print(out / "norms.json")
    if not a.no_plots:
        from .plots import contraction_marks, plot_overlay
        keys = sorted({(s.quantity, s.coordinate) for s in refs
                       if s.quantity in prof and s.coordinate in prof})
        for q, c in keys:
            ser = [vars(s) for s in refs if (s.quantity, s.coordinate) == (q, c)]
            safe = f"overlay_{q}_{c}".replace("/", "_over_")
            print(plot_overlay(prof[c], prof[q], ser, out / f"{safe}.png", q, c, a.label,
                               contraction_marks(meta, c)))
    for r in rows:
        print(f"{r['source']:>24s} {r['quantity']:>8s} vs {r['coordinate']:<4s} n={r['n']:<4d} "
              f"L1={r['L1']:.4g} L2={r['L2']:.4g} max={r['max']:.4g}")
    if a.ratio is not None:
        angle = a.angle
        if angle is None:
            try:
                angle = float(meta.get("angle_deg", 0.0))
            except ValueError:
                angle = 0.0
        reg = regimes(prof, refs, a.ratio, angle, a.upstream_at)
        write_json(out / "regime.json", {"ratio": a.ratio, "theory": "cfddem.theory (1-D "
                                         "shallow flow, Fr = u/sqrt(g cos(phi) h))",
                                         "regimes": reg})
        print(out / "regime.json")
        for r in reg:
            print(f"{r['source']:>24s} Fr_gcos(x/L={a.upstream_at:g}) = "
                  f"{r['Fr_gcos_upstream']:.3g}, b_c/b_0 = {a.ratio:g} (B_crit "
                  f"{r['b_crit']:.3g}): {r['regime']}")
    return 0

if __name__ == "__main__":
    raise SystemExit(main())
