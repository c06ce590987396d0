"""The chute's dense inflow (dem.variables ``latticeInflow 1``: cases/chuteShared/inflow.lattice):
the solid flux delivered 2 cm below the sluice gate is the requested one within 2 %, at inflow
solid fractions 0.12, 0.25 and Table 1's 0.49 (random insertion jams near 0.3), serial and on 2
ranks. DEM alone (chuteDry, mode dry) in a short chute, 15 d_p wide, tilted to 30 deg so that the
dense stream drains (at 19 deg in so narrow a box it backs up to the gate, and the chute, not the
inflow, sets the flux). The flux is measured by the beads' ids, not from the insertion's own
bookkeeping: solid mass rho_p V_p of the beads that cross the plane between two dumps."""
from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest
from foamlib import FoamFile

from cfddem.dump import iter_dump
from cfddem.foamcase import copy_case, run

DT = 2.5e-5
U_IN = 0.17
D_P = 1e-3
LAT_GAP = 0.05              # cases/chuteShared/inflow.lattice: latGap
T_END = 0.3
WINDOW = (0.2, T_END)       # the stream is steady 2 cm below the gate from about 0.18 s
Z_PLANE = 0.02
PRESET = """FoamFile { version 2.0; format ascii; class dictionary; object test; }
mesh { length 0.05; width 0.015; height 0.018; contraction_length 0.01; exit_ratio 0.99;
       gate_height 0.011; inclination 30; d_p 0.001; }
"system/controlDict" { endTime %(t)s; writeInterval %(t)s; }
"constant/couplingProperties" { dem { variables { alphaIn %(alpha)s; dumpEvery %(dump)d;
    latticeInflow 1; } } }
"""
# inflow solid fraction, ranks
TABLE = [(0.12, 1), (0.25, 1), (0.49, 1), (0.12, 2), (0.25, 2), (0.49, 2)]


def layer_period() -> int:
    """Steps between lattice layers: one layer spacing (1 + latGap) d_p / sqrt 2 at U_in."""
    return math.ceil((1 + LAT_GAP) * D_P / math.sqrt(2) / (U_IN * DT))


@pytest.fixture(scope="module", params=TABLE, ids=[f"alpha{a}-np{n}" for a, n in TABLE])
def inflow_run(request, tmp_path_factory):
    alpha, ranks = request.param
    case = copy_case("chuteDry", tmp_path_factory.mktemp(f"lattice{alpha}-{ranks}"))
    # dumps at the same insertion phase, three layers apart
    (case / "presets/test").write_text(PRESET % {"t": T_END, "alpha": alpha,
                                                 "dump": 3 * layer_period()})
    out = run(["./Allrun", "test"] + (["parallel"] if ranks > 1 else []), cwd=case,
              timeout=600).stdout
    assert "results in" in out
    inflow = json.loads((case / "dem/inflow.json").read_text())
    rhop = float(FoamFile(case / "constant/couplingProperties")["dem"]["variables"]["rhop"])
    frames = list(iter_dump(str(case / "dem/out/dump.*.liggghts"), dt=DT))
    return alpha, ranks, case, inflow, rhop, frames


def crossed_mass(frames, rhop: float, zp: float) -> tuple[np.ndarray, np.ndarray]:
    """Times and the cumulative solid mass (rho_p V_p, V_p from the dumped radius) that crossed
    z = zp downstream: beads upstream at one dump and downstream or gone (removed at the
    outlet) at the next, beads new since the last dump and downstream, less those back."""
    t, cum = [frames[0].time], [0.0]
    for a, b in zip(frames, frames[1:]):
        ida, idb = a["id"].astype(np.int64), b["id"].astype(np.int64)
        mb = rhop * 4.0 / 3.0 * np.pi * b["radius"] ** 3
        ma = rhop * 4.0 / 3.0 * np.pi * a["radius"] ** 3
        up_a = ida[a["z"] < zp]
        up_b = idb[b["z"] < zp]
        left = ~np.isin(up_a, up_b)                      # were upstream, are not any more
        down = float(ma[a["z"] < zp][left].sum())
        new = ~np.isin(idb, ida)
        down += float(mb[new & (b["z"] >= zp)].sum())
        back = np.isin(idb, ida[a["z"] >= zp]) & (b["z"] < zp)
        down -= float(mb[back].sum())
        t.append(b.time)
        cum.append(cum[-1] + down)
    return np.array(t), np.array(cum)


def test_layer_period_is_the_dems(inflow_run):
    """The test's dumps are at one insertion phase only if its layer period is the DEM's."""
    alpha, ranks, case, inflow, rhop, frames = inflow_run
    log = (case / "log.vansDemFoam").read_text(errors="replace")
    m = re.search(r"inflow\.lattice\.layer\"? every (\d+) steps", log)
    assert m, "the solver did not report the lattice inflow's period"
    assert int(m.group(1)) == layer_period()


def test_delivered_flux_is_the_request(inflow_run):
    """Least-squares slope of the mass crossed 2 cm below the gate over the steady window,
    against Q_p rho_p = alphaIn U_in b_0 h_gate rho_p; the stream is steady there (the solid
    mass upstream of the plane drifts by less than 2 % over the window)."""
    alpha, ranks, case, inflow, rhop, frames = inflow_run
    t, cum = crossed_mass(frames, rhop, Z_PLANE)
    w = (t >= WINDOW[0] - 1e-9) & (t <= WINDOW[1] + 1e-9)
    assert np.count_nonzero(w) >= 6
    flux = np.polyfit(t[w], cum[w], 1)[0]
    want = inflow["mass_rate"]
    upstream = [rhop * 4.0 / 3.0 * np.pi * float(np.sum(f["radius"][f["z"] < Z_PLANE] ** 3))
                for f in frames]
    up = np.array(upstream)[w]
    print(f"alpha_in {alpha}, {ranks} rank(s): solid flux at z = {Z_PLANE} m over "
          f"{t[w][0]:.3f}-{t[w][-1]:.3f} s {flux:.5f} kg/s, requested {want:.5f} kg/s "
          f"({flux / want - 1:+.2%}); delivered solid fraction {alpha * flux / want:.4f}; "
          f"mass upstream {up.min():.4g}-{up.max():.4g} kg")
    assert flux == pytest.approx(want, rel=0.02)
    # steady: no drift of the mass upstream over the window (least-squares slope times the
    # window); its scatter is bead-count noise, +-13 beads of about 480 at alpha 0.12
    drift = np.polyfit(t[w], up, 1)[0] * (t[w][-1] - t[w][0])
    assert abs(drift) < 0.02 * up.mean(), f"the window is not steady: drift {drift:.3g} kg"


def test_every_layer_is_laid_in_full(inflow_run):
    """No site was taken by a bead of the stream (no WARNING), and the beads laid per layer add
    up to the requested count: the running count per layer floor(n (j+1) + 1/2) - ..."""
    alpha, ranks, case, inflow, rhop, frames = inflow_run
    log = (case / "log.liggghts").read_text(errors="replace")
    assert "inflow: WARNING" not in log
    laid = [int(k) for k in re.findall(r"^inflow: layer \d+: (\d+) beads on", log, re.M)]
    n_layer = inflow["particle_rate"] * layer_period() * DT
    assert laid and sum(laid) == math.floor(n_layer * len(laid) + 0.5)


def test_an_inflow_denser_than_the_lattice_is_an_error(tmp_path):
    """alphaIn above what the lattice holds in the gate opening stops the run at its start,
    naming the file and the key (not a silently thinner inflow, as insert/stream gives)."""
    case = copy_case("chuteDry", tmp_path)
    (case / "presets/test").write_text(PRESET % {"t": 0.01, "alpha": 0.7, "dump": 1000})
    proc = run(["./Allrun", "test"], cwd=case, timeout=300, check=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert re.search(r"constant/couplingProperties: dem/variables/alphaIn 0\.7 is above the "
                     r"lattice inflow capacity 0\.5\d+", text), text[-2000:]


def test_a_continued_run_is_bit_identical(tmp_path):
    """0.1 s in one run against 0.05 s and a second ./Allrun that continues from the 0.05 s
    checkpoint, on 2 ranks: the same dumps, byte for byte (the layers' beads and velocities come
    from hashes of the atom ids, the held layer is held again at once)."""
    dumps = {}
    for name, first in (("whole", 0.1), ("continued", 0.05)):
        case = copy_case("chuteDry", tmp_path / name)
        (case / "presets/test").write_text(
            (PRESET % {"t": first, "alpha": 0.25, "dump": 3 * layer_period()})
            .replace(f"writeInterval {first};", "writeInterval 0.05;"))
        run(["./Allrun", "test", "parallel"], cwd=case, timeout=300)
        if first < 0.1:
            # the user's way to run on: a later endTime in the preset, taken up by the continuation
            preset = case / "presets/test"
            preset.write_text(preset.read_text().replace("endTime 0.05;", "endTime 0.1;"))
            out = run(["./Allrun", "test", "parallel"], cwd=case, timeout=300).stdout
            assert "continuing the 'test' run from time 0.05" in out
            assert "endTime 0.1;" in (case / "system/controlDict.preset").read_text()
        dumps[name] = {p.name: p.read_bytes() for p in (case / "dem/out").glob("dump.*.liggghts")}
    after = [n for n in dumps["whole"] if int(n.split(".")[1]) * DT > 0.05 + 1e-9]
    assert after
    for n in after:
        assert dumps["continued"].get(n) == dumps["whole"][n], f"{n} differs after the restart"


def test_the_lattice_inflow_beside_particle_walls(tmp_path):
    """Table 1's combination: the contraction walls as fixed particles (type 2, read with the
    box) and the lattice inflow, which lays no bead before the first layer. LIGGGHTS checks at
    every mesh wall it reads that the atom types start at 1; without the beads' particle
    template (inflow.lattice) the run stopped at the outlet's STL. On 2 ranks: the run ends,
    and layers of beads are laid beside the wall particles."""
    case = copy_case("chuteDry", tmp_path)
    preset = (PRESET % {"t": 0.01, "alpha": 0.49, "dump": 100}).replace(
        "exit_ratio 0.99", "exit_ratio 0.5").replace(
        "contraction_length 0.01", "contraction_length 0.02").replace(
        "latticeInflow 1;", "latticeInflow 1; wallParticles 1; floorParticles 0;")
    (case / "presets/test").write_text(preset)
    proc = run(["./Allrun", "test", "parallel"], cwd=case, timeout=300, check=False)
    log = (case / "log.liggghts").read_text(errors="replace")
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-2000:]
    assert "Atom types must start from 1" not in log
    assert re.search(r"^inflow: layer \d+: \d+ beads on", log, re.M)
    walls = re.search(r"^\s*(\d+) atoms in group wallp", log, re.M)
    assert walls and int(walls.group(1)) > 0
    last = list(iter_dump(str(case / "dem/out/dump.*.liggghts"), dt=DT))[-1]
    assert np.count_nonzero(last["type"] == 1) > 0
