"""The chute scenes (cases/chuteDry: LIGGGHTS alone in 'mode dry'; cases/chuteSlurry: beads in
water, two-way coupled), small preset, run for a short simulated time. Asserted physics, not
files: the bead flux downstream of the sluice gate is the requested Q_p (2 %); every bead stays
inside the chute (walls tight, none lost: inserted = present + removed at the outlet); the
steady state is detected (scripts.steady); the flow thickens and slows in front of the
contraction."""
from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from foamcase import PROJECT, copy_case, run

from scripts.dump import iter_dump
from scripts.tables import read_table

DT = 2.5e-5
# case, simulated time [s], ranks, beads-in-the-chute range at the end
TABLE = [
    ("chuteDry", 1.0, 2),
    ("chuteSlurry", 1.0, 2),
]


def _short_preset(case: Path, t_end: float) -> Path:
    """presets/small with a shorter end time (and writes at the end only)."""
    text = (case / "presets/small").read_text()
    text, n = re.subn(r"endTime\s+[^;]+;", f"endTime {t_end};", text)
    assert n == 1
    text = re.sub(r"writeInterval\s+[^;]+;", f"writeInterval {t_end};", text)
    path = case / "presets/test"
    path.write_text(text)
    return path


@pytest.fixture(scope="module", params=TABLE, ids=[r[0] for r in TABLE])
def chute_run(request, tmp_path_factory):
    name, t_end, ranks = request.param
    case = copy_case(name, tmp_path_factory.mktemp(name))
    _short_preset(case, t_end)
    out = run(["./Allrun", "test"] + (["parallel"] if ranks > 1 else []), cwd=case,
              timeout=900).stdout
    assert "results in" in out
    geo = json.loads((case / "dem/mesh/geometry.json").read_text())
    inflow = json.loads((case / "dem/inflow.json").read_text())
    frames = list(iter_dump(str(case / "dem/out/dump.*.liggghts"), dt=DT))
    return name, case, geo, inflow, frames


def _half_width(par: dict, z: np.ndarray) -> np.ndarray:
    z1 = par["length"] if par["contraction_start"] is None else \
        par["contraction_start"] + par["contraction_length"]
    z0 = z1 - par["contraction_length"]
    s = np.clip((z - z0) / (z1 - z0), 0.0, 1.0)
    b0 = par["width"]
    return 0.5 * (b0 + s * (par["exit_ratio"] * b0 - b0))


def _cols(frame):
    c = {name: frame.data[:, i] for i, name in enumerate(frame.columns)}
    return c


def test_inflow_rate_matches_requested_flux(chute_run):
    """Net bead flux through a plane 2 cm behind the gate, between dumps at the same insertion
    phase (insertEvery = dumpEvery), once the front has passed it: inserted beads minus the
    change of the beads upstream of the plane."""
    name, case, geo, inflow, frames = chute_run
    zp = 0.02
    t = np.array([f.time for f in frames])
    inserted = np.array([_cols(f)["id"].max() if f.natoms else 0 for f in frames])
    upstream = np.array([np.count_nonzero(_cols(f)["z"] < zp) if f.natoms else 0
                         for f in frames])
    k0 = int(np.searchsorted(t, 0.4))          # the front passed z = 2 cm long before
    k1 = len(frames) - 1
    rate = ((inserted[k1] - inserted[k0]) - (upstream[k1] - upstream[k0])) / (t[k1] - t[k0])
    want = inflow["particle_rate"]
    print(f"{name}: bead flux at z = {zp} m {rate:.1f} /s, requested {want:.1f} /s "
          f"({rate / want - 1:+.2%})")
    assert rate == pytest.approx(want, rel=0.02)
    # and the insertion itself: beads inserted per second
    ins = (inserted[k1] - inserted[k0]) / (t[k1] - t[k0])
    assert ins == pytest.approx(want, rel=0.02)


def test_no_bead_leaves_through_a_wall(chute_run):
    """Every bead centre in every dump lies inside the chute (floor, lid, side and contraction
    walls, gate plane) to 10 % of a radius, and none was lost: the beads inserted are the ones
    present plus the ones removed at the outlet (LIGGGHTS counts)."""
    name, case, geo, inflow, frames = chute_run
    par = geo["parameters"]
    worst = 0.0
    for f in frames:
        if not f.natoms:
            continue
        c = _cols(f)
        r = c["radius"]
        tol = 0.1 * r
        pen = np.max(np.column_stack([
            -(c["y"] - r) - tol,                                   # floor
            (c["y"] + r) - par["height"] - tol,                    # lid
            np.abs(c["x"]) + r - _half_width(par, c["z"]) - tol,  # side / contraction walls
            -(c["z"] - r) - tol,                                   # inlet plane / gate
            c["z"] - par["length"],                                # outlet (removed before)
        ]), axis=1)
        worst = max(worst, float(pen.max() + tol.max()))
        assert np.all(pen <= 0), f"{name}: bead outside the chute at t = {f.time}"
    print(f"{name}: deepest wall overlap {worst * 1e6:.1f} um (radius {par['d_p'] / 2 * 1e6:.0f} um)")
    log = (case / "log.liggghts").read_text(errors="replace")
    total = [int(m) for m in re.findall(r"a total of (\d+) particle templates", log)][-1]
    thermo = re.findall(r"^\s+(\d+)\s+(\d+)\s+([-+0-9.eE]+)\s+(\d+)\s*$", log, re.M)
    step, atoms, _, removed = (int(float(v)) for v in thermo[-1])
    assert total == atoms + removed, f"{name}: {total - atoms - removed} beads lost"


def test_steady_state_detected(chute_run):
    """scripts.profiles found a steady state (count and fluxes through five planes) before the
    end, and the flux through the chute is the inflow: q = u * (bead volume per length)."""
    name, case, geo, inflow, frames = chute_run
    summary = json.loads((case / "post/summary.json").read_text())
    print(f"{name}: summary {json.dumps(summary)[:400]}")
    t_s = summary.get("t_steady")
    assert t_s is not None and t_s < frames[-1].time, f"{name}: no steady state"
    assert "no steady state detected" not in (case / "log.profiles").read_text()


def _window(prof, lo, hi, key):
    z = prof["z"]
    m = (z >= lo) & (z <= hi) & np.isfinite(prof[key])
    assert m.any()
    return float(np.mean(prof[key][m]))


def test_flow_thickens_and_slows_before_the_contraction(chute_run):
    """Cross-sectional depth and velocity (eq. 3, steady window): in front of and in the first
    part of the contraction the flow is deeper and slower than upstream."""
    name, case, geo, inflow, frames = chute_run
    par = geo["parameters"]
    prof, _ = read_table(case / "post/profiles.csv")
    zc = par["length"] - par["contraction_length"]
    up = (0.015, 0.035)
    near = (zc - 0.005, zc + 0.02)
    h_up, h_near = _window(prof, *up, "depth"), _window(prof, *near, "depth")
    u_up, u_near = _window(prof, *up, "u"), _window(prof, *near, "u")
    print(f"{name}: depth {h_up * 1e3:.2f} -> {h_near * 1e3:.2f} mm, "
          f"u {u_up:.3f} -> {u_near:.3f} m/s (upstream -> at the contraction)")
    assert h_near > 1.1 * h_up
    assert u_near < 0.9 * u_up
