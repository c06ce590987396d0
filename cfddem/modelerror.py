"""Speed against error of the chute's model levels, each against the DEM run of the same set-up.

``python -m cfddem.modelerror --dem PROFILES.csv [--dem-cost SECONDS] --ratio B | --geometry CASE
--model LABEL=DIR ... --out TABLE.csv``

``--geometry``: the DEM case's ``dem/mesh/geometry.json`` (or the case folder), whose b_c/b_0
and inclination stand in for ``--ratio`` and ``--angle``.

Levels: the inviscid 1-D theory (:func:`cfddem.theory.predict`, fed the DEM's own Froude
number u/sqrt(g cos(phi) h) at the contraction's entrance), and every ``--model LABEL=DIR``, a
folder written by ``python -m cfddem.shallow`` (``summary.json``, ``profile_<law>.csv``; one
row per law in it). For each: the regime, Fr = u/sqrt(g h) (the paper's) at the contraction's
entrance and end (the windows of :mod:`cfddem.chuteresults`), their differences from the
DEM's, the mean relative errors (L1 over the DEM's points in x/L in [-0.5, 0.98]) of depth, u
and Fr, and the cost (CPU seconds of the steady profile; the DEM's from ``--dem-cost``).
The DEM's depth is the top bead's (cfddem.profiles), the model's the layer's at its own solid
fraction (alphaBulk), so the depth error holds that difference of definition too.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from cfddem import theory
from cfddem.chuteresults import END, ENTRANCE, window_mean
from cfddem.compare import error_norms, interpolate
from cfddem.shallow import FR_BAND, find_jumps, read_chute
from cfddem.tables import read_table

FIELDS = ["level", "regime", "Fr_entrance", "Fr_end", "dFr_entrance", "dFr_end",
          "L1_rel_depth", "L1_rel_u", "L1_rel_Fr", "cost_s", "cost_note"]
SPAN = (-0.5, 0.98)
ANGLE = 19.0         # the chute paper's inclination [deg], without --angle or --geometry


def dem_regime(xl: np.ndarray, fr: np.ndarray) -> str:
    """The DEM profile's regime by the model's own jump criterion (Fr crossing 1 +- FR_BAND)."""
    ok = np.isfinite(fr) & (xl >= SPAN[0]) & (xl <= SPAN[1])
    jumps = find_jumps(xl[ok], fr[ok])
    if not jumps:
        return "supercritical" if np.all(fr[ok] >= 1 - FR_BAND) else "subcritical"
    return "jump-contraction" if jumps[0] >= 0 else "jump-upstream"


def row(level: str, regime: str, prof: dict | None, dem: dict, cost: float, note: str) -> dict:
    xd = dem["x/L"]
    out = {"level": level, "regime": regime, "cost_s": cost, "cost_note": note}
    fe_d, fn_d = window_mean(xd, dem["Fr"], *ENTRANCE), window_mean(xd, dem["Fr"], *END)
    if prof is None:
        out.update({k: "" for k in FIELDS if k not in out})
        return out
    xm = prof["x/L"]
    fe, fn = window_mean(xm, prof["Fr"], *ENTRANCE), window_mean(xm, prof["Fr"], *END)
    out.update({"Fr_entrance": fe, "Fr_end": fn, "dFr_entrance": fe - fe_d,
                "dFr_end": fn - fn_d})
    span = (xd >= SPAN[0]) & (xd <= SPAN[1])
    for q in ("depth", "u", "Fr"):
        ok = span & np.isfinite(dem[q])
        model = interpolate(xm, prof[q], xd[ok])
        good = np.isfinite(model)
        out[f"L1_rel_{q}"] = error_norms(model[good], dem[q][ok][good])["L1_rel"]
    return out


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.modelerror", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dem", type=Path, required=True, help="the DEM run's profiles CSV")
    ap.add_argument("--dem-cost", type=float, help="the DEM run's cost [core seconds]")
    ap.add_argument("--dem-note", default="", help="what the DEM cost is (ranks, wall time)")
    ap.add_argument("--ratio", type=float, help="b_c/b_0 (default: the --geometry's)")
    ap.add_argument("--angle", type=float, help=f"inclination [deg] (default: the --geometry's, "
                    f"else {ANGLE:g})")
    ap.add_argument("--geometry", metavar="PATH", help="the DEM case's dem/mesh/geometry.json "
                    "(or the case folder): b_c/b_0 and inclination")
    ap.add_argument("--model", action="append", default=[], metavar="LABEL=DIR")
    ap.add_argument("--out", type=Path, required=True)
    a = ap.parse_args(argv)
    try:
        if a.geometry is not None:
            chute = read_chute(a.geometry)[0]
            a.ratio = chute.exit_ratio if a.ratio is None else a.ratio
            a.angle = chute.inclination if a.angle is None else a.angle
        if a.ratio is None:
            raise ValueError("give --ratio or --geometry (b_c/b_0)")
        a.angle = ANGLE if a.angle is None else a.angle
        dem, _ = read_table(a.dem)
        for k in ("x/L", "depth", "u", "Fr"):
            if k not in dem:
                raise ValueError(f"{a.dem}: no column {k!r}")
        models = []
        for spec in a.model:
            label, sep, folder = spec.rpartition("=")
            if not sep:
                raise ValueError(f"--model {spec!r}: expected LABEL=DIR")
            summary = json.loads((Path(folder) / "summary.json").read_text())
            for law, res in summary["results"].items():
                prof, _ = read_table(Path(folder) / f"profile_{law}.csv")
                models.append((f"{label} ({law})", res, prof))
    except (OSError, ValueError, KeyError) as exc:
        print(f"modelerror: error: {exc}", file=sys.stderr)
        return 2
    xd = dem["x/L"]
    rows = [row("DEM", dem_regime(xd, dem["Fr"]), dem, dem, a.dem_cost or float("nan"),
                a.dem_note)]
    fr_in = window_mean(xd, dem["Fr"], *ENTRANCE) / math.sqrt(math.cos(math.radians(a.angle)))
    t0 = time.process_time()
    pred = theory.predict(fr_in, a.ratio)
    cost = time.process_time() - t0
    rows.append(row("inviscid theory", pred.regime, None, dem, cost,
                    f"fed the DEM's entrance Fr_gcos {fr_in:.3g}"))
    for label, res, prof in models:
        st = res.get("steady", {})
        rows.append(row(label, res["regime"], prof, dem, float(st.get("cpu_s", float("nan"))),
                        "steady profile, CPU"))
    a.out.parent.mkdir(parents=True, exist_ok=True)
    with a.out.open("w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in r.items()})
    for r in rows:
        vals = " ".join(f"{k}={r[k]:.3g}" if isinstance(r[k], float) else f"{k}={r[k]}"
                        for k in FIELDS[1:] if r[k] != "")
        print(f"{r['level']}: {vals}")
    print(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
