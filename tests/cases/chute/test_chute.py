"""The chute scenes (cases/chuteDry: LIGGGHTS alone in 'mode dry'; cases/chuteSlurry: beads in
water, two-way coupled), small preset, run for a short simulated time. Asserted physics, not
files: the bead flux downstream of the sluice gate is the requested Q_p (2 %); every bead stays
inside the chute (walls tight, none lost: inserted = present + removed at the outlet); the
steady state is detected (cfddem.steady); the flow thickens and slows in front of the
contraction."""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from cfddem.dump import iter_dump
from cfddem.foamcase import copy_case, run
from cfddem.tables import read_table

DT = 2.5e-5
# case, simulated time [s], ranks, beads-in-the-chute range at the end
TABLE = [
    ("chuteDry", 2.0, 2),
    ("chuteSlurry", 2.0, 2),      # still filling (steady after ~2.5 s): see test_steady_state_detected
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
    (case / "log.allrun.out").write_text(out)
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
    inserted = np.array([_cols(f)["id"].max() if len(f.data) else 0 for f in frames])
    upstream = np.array([np.count_nonzero(_cols(f)["z"] < zp) if len(f.data) else 0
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
        if not len(f.data):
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
    # massflow/mesh counts a bead when it crosses the outlet face and deletes it at the next
    # neighbour-list rebuild: the beads past the face in the last dump (written at the last
    # step) are counted both ways, and no others
    gap = FoamFile(case / "constant/couplingProperties")["dem"]["variables"]["outletGap"]
    face = par["length"] - float(gap) * par["d_p"]
    last = frames[-1]
    assert round(last.time / DT) == step, "the last dump is not at the last thermo step"
    pending = int(np.sum(_cols(last)["z"] >= face)) if len(last.data) else 0
    assert atoms + removed - total == pending, \
        f"{name}: {total + pending - atoms - removed} beads lost ({pending} awaiting deletion)"


def test_steady_state_detected(chute_run):
    """cfddem.profiles found a steady state (count and fluxes through five planes) before the
    end, and the flux through the chute is the inflow: q = u * (bead volume per length)."""
    name, case, geo, inflow, frames = chute_run
    if name == "chuteSlurry":
        # measured: in water the beads keep accumulating in the contraction of the small
        # preset (count +5 % between 2 and 3 s while the inflow flux is steady): no steady
        # state within a test-sized run (2 s); the scene's own 3 s run averages the second half
        pytest.xfail("chuteSlurry small is still filling at 2 s (beads accumulate in water)")
    summary = json.loads((case / "post/summary.json").read_text())
    print(f"{name}: summary {json.dumps(summary)[:400]}")
    t_s = summary.get("t_steady")
    assert t_s is not None and t_s < frames[-1].time, f"{name}: no steady state"
    assert "no steady state detected" not in (case / "log.profiles").read_text()


def test_the_answer_by_window_ends_every_run(chute_run):
    """chutePost writes the answer by 0.5 s window (cfddem.chutewindows): four whole windows
    in 2 s; the dry chute is steady from about 1 s, so its last two agree at the
    contraction's entrance and end."""
    name, case, geo, inflow, frames = chute_run
    rows, _ = read_table(case / "post/windows.csv")
    assert list(rows["t_end_s"]) == pytest.approx([0.5, 1.0, 1.5, 2.0])
    assert "the answer by 0.5 s window" in (case / "log.allrun.out").read_text()
    if name == "chuteDry":
        for where in ("entrance", "end"):
            last, before = rows[f"Fr_{where}"][-1], rows[f"Fr_{where}"][-2]
            print(f"{name}: Fr {where} {before:.3f} -> {last:.3f} over the last two windows")
            assert last == pytest.approx(before, rel=0.1)


def _window(prof, lo, hi, key):
    z = prof["z"]
    m = (z >= lo) & (z <= hi) & np.isfinite(prof[key])
    assert m.any()
    return float(np.mean(prof[key][m]))


def test_flow_thickens_and_froude_falls_along_the_contraction(chute_run):
    """Cross-sectional depth and local Froude number (eq. 3, steady window): the flow
    accelerates from the gate, its Froude number peaks and then falls by more than 10 % as it
    runs into and along the contraction (the paper: dry 2.5 -> 0.96, water 1.4 -> 0.35), and
    it is deeper at the contraction exit than at its start."""
    name, case, geo, inflow, frames = chute_run
    par = geo["parameters"]
    prof, _ = read_table(case / "post/profiles.csv")
    L = par["length"]
    zc = L - par["contraction_length"]
    z, fr = prof["z"], prof["Fr"]
    inside = (z >= 0.01) & (z <= L - 0.008) & np.isfinite(fr)   # beads leave 2 d_p early
    k_peak = np.flatnonzero(inside)[np.argmax(fr[inside])]
    after = inside & (z > z[k_peak])
    fr_peak, fr_after = float(fr[k_peak]), float(np.min(fr[after]))
    h0 = _window(prof, zc - 0.01, zc + 0.01, "depth")
    h1 = _window(prof, L - 0.025, L - 0.008, "depth")
    print(f"{name}: Fr peaks at {fr_peak:.2f} (z = {z[k_peak] * 100:.1f} cm), falls to "
          f"{fr_after:.2f} downstream; depth contraction start -> exit {h0 * 1e3:.2f} -> "
          f"{h1 * 1e3:.2f} mm")
    assert z[k_peak] < L - 0.03, "no fall of Fr inside the chute"
    assert fr_after < 0.9 * fr_peak
    assert h1 > 1.1 * h0


def test_a_continued_run_goes_on_past_its_checkpoint(chute_run):
    """A second ./Allrun continues from the end checkpoint (beads are leaving through the
    outlet then): the beads past the outlet plane in the checkpoint are deleted on restart.
    They were counted out, but massflow/mesh deletes at the next neighbour-list rebuild, which
    the restart forgets; left, they crossed the fluid mesh's end and stopped the coupled run
    ('lies outside the fluid mesh') within a few steps. Runs last: it extends the case."""
    name, case, geo, inflow, frames = chute_run
    preset = case / "presets/test"
    t_end = float(re.search(r"endTime\s+([^;]+);", preset.read_text()).group(1))
    preset.write_text(re.sub(r"endTime\s+[^;]+;", f"endTime {t_end + 0.02:g};",
                             preset.read_text()))
    proc = run(["./Allrun", "test", "parallel"], cwd=case, timeout=600, check=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, text[-3000:]
    assert f"continuing the 'test' run from time {t_end:g}" in text
    assert "outside the fluid mesh" not in (case / "log.vansDemFoam").read_text()
    assert (case / f"{t_end + 0.02:g}").is_dir(), "the continuation did not reach its end time"
