"""Smoothing of the exchanged fields (couplingProperties `smoothing { model diffusion;
bandwidth b; }`, coupling/smoothing): the particles' volume, their deposits and the fluid
fields they sample spread over b particle diameters, whatever the cells.

- The settling sphere (cases/verification/settlingSphere, one-way, formulation B: the drag
  is divided by the sampled eps) against the Schiller-Naumann ODE (cfddem/settling.py) at
  0.5, 1 and 2 cells per diameter, serial and on 2 ranks (the sphere falls across the
  processor boundary, so the diffusion runs across it); without smoothing the particle's
  own cell holds its volume and the velocity is 4 % (0.5 cells/d) to 50 % (2 cells/d) off.
- Particle volume: sum pi d^3/6 = sum (1 - eps) V to 1e-12 with smoothing on (smokeBox's
  300 beads falling through prescribed fluid), from the log and independently from the
  written field, serial and on 2 ranks.
- Momentum: coupled smokeBox (its 2 mm cells; formulation A, drag and pressure gradient):
  what the particles receive equals what the fluid loses with smoothing on, serial and on
  2 ranks.
- The fluidized bed's frictional pressure drop against the bed's buoyant weight, and its
  eps against the unsmoothed run's.
- Bad input: a clear error naming the file and the key."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest
from foamlib import FoamFieldFile

from cfddem import diagnostics
from cfddem.foamcase import copy_case, run, set_entry
from cfddem.settling import schiller_naumann_ode

CP = "constant/couplingProperties"


def smoothing(bandwidth: float) -> str:
    return f"{{ model diffusion; bandwidth {bandwidth}; }}"


def set_top(case, file: str, values: dict) -> None:
    """Top-level `name value;` entries of a blockMeshDict that others use as $name."""
    path = case / file
    text = path.read_text()
    for name, value in values.items():
        text, n = re.subn(rf"(?m)^{re.escape(name)}\s+[^;]*;", f"{name} {value};", text)
        assert n == 1, f"{path}: no single top-level entry '{name}'"
    path.write_text(text)


# ---------------------------------------------------------------------------
# settling sphere: 1 mm glass in water, column 1 x 1 x 4 cm, 0.15 s

D, RHO_P, RHO_F, NU, T_END = 1e-3, 2500.0, 1000.0, 1e-6, 0.15
W = 0.01

# name, cells across the 1 cm column (cells per diameter = n/10), void-fraction model,
# bandwidth [d_p] (None: no smoothing), ranks, largest terminal and history errors
SETTLING = [
    ("0.5-centre", 5, "centre", 3, 1, 0.01, 0.01),
    ("1-bigParticle", 10, "bigParticle", 3, 1, 0.01, 0.01),
    ("1-bigParticle-2ranks", 10, "bigParticle", 3, 2, 0.01, 0.01),
    ("2-bigParticle", 20, "bigParticle", 3, 1, 0.01, 0.01),
    # the same mesh without smoothing: the error the smoothing removes (measured 38 %)
    ("1-bigParticle-off", 10, "bigParticle", None, 1, None, None),
]


@pytest.mark.parametrize("row", SETTLING, ids=[r[0] for r in SETTLING])
def test_settling_sphere_with_smoothing(tmp_path, row):
    name, n, model, bandwidth, ranks, tol_terminal, tol_history = row
    case = copy_case("verification/settlingSphere", tmp_path)
    bm = case / "system/blockMeshDict"
    text = bm.read_text()
    assert "(2 2 8)" in text
    bm.write_text(text.replace("(2 2 8)", f"({n} {n} {4 * n})"))
    set_entry(case, CP, "voidFractionModel", model)
    if bandwidth is not None:
        set_entry(case, CP, "smoothing", smoothing(bandwidth))
    set_entry(case, "system/controlDict", "endTime", T_END)
    set_entry(case, "system/controlDict", "writeInterval", T_END)
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case, timeout=600)

    log = (case / "log.vansDemFoam").read_text()
    steps = diagnostics.table(case)
    assert steps["particles"][-1] == 1, "the sphere left the mesh"
    assert ("Coupling: smoothing diffusion" in log) == (bandwidth is not None)
    assert max(steps["volumeError"]) < 1e-12
    data = np.loadtxt(case / "dem/out/particle.txt")
    t_sim, v_sim = data[:, 0], -data[:, 1]
    t, v, ut = schiller_naumann_ode(D, RHO_P, RHO_F, NU, T_END)
    terminal = abs(v_sim[-1] - ut) / ut
    history = np.max(np.abs(v_sim - np.interp(t_sim, t, v))) / ut
    print(f"{name}: {n / (W / D):.1f} cells/d, u_t sim {v_sim[-1]:.5f} ODE {ut:.5f} m/s, "
          f"terminal error {terminal:.2%}, history error {history:.2%}")
    if bandwidth is None:
        assert terminal > 0.1, "the unsmoothed error this test relies on has gone"
        return
    assert terminal < tol_terminal
    assert history < tol_history
    if ranks > 1:
        z = data[:, 2]
        assert z.max() > 0.02 > z.min(), "the sphere did not cross the processor boundary"


# ---------------------------------------------------------------------------
# particle volume and momentum, smokeBox (300 beads of 1 mm, 1 x 1 x 2 cm, 1 mm cells)

BOX = 0.01 * 0.01 * 0.02

# void-fraction model, cells across, cells along, ranks
VOLUME = [
    ("divided", 10, 20, 1),
    ("divided", 10, 20, 2),
    ("centre", 20, 40, 2),
]


@pytest.mark.parametrize("row", VOLUME, ids=[f"{r[0]}-{r[1]}-np{r[3]}" for r in VOLUME])
def test_particle_volume_conserved_with_smoothing(tmp_path, row):
    model, nx, nz, ranks = row
    case = copy_case("smokeBox", tmp_path)
    set_top(case, "system/blockMeshDict", {"nx": nx, "nz": nz})
    set_entry(case, CP, "voidFractionModel", model)
    set_entry(case, CP, "mode", "prescribedFluid")
    set_entry(case, CP, "voidFractionFloor", 1e-9)
    set_entry(case, CP, "forceModels", "{}")
    set_entry(case, CP, "smoothing", smoothing(3))
    set_entry(case, "system/controlDict", "writePrecision", 17)
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case)

    log = (case / "log.vansDemFoam").read_text()
    assert "Coupling: smoothing diffusion" in log
    steps = diagnostics.table(case)
    assert max(steps["volumeError"]) < 1e-12
    assert steps["flooredCells"][-1] == 0
    n = steps["particles"][-1]
    assert n == steps["demAtoms"][-1]

    eps = np.asarray(FoamFieldFile(case / "0.001/voidfraction").internal_field, float)
    v_particles = n * math.pi / 6 * D**3
    v_solid = np.sum(1 - eps) * BOX / eps.size
    err = abs(v_solid - v_particles) / v_particles
    # spread over the whole box (diffusion has no edge), not only the cells the beads touch
    reached = np.mean(eps < 1 - 1e-9)
    print(f"{model} {nx}x{nx}x{nz} np{ranks}: {int(n)} particles, relative volume error "
          f"{err:.2e}, min eps {eps.min():.4f}, cells holding solid {reached:.1%}")
    assert err < 1e-12
    assert reached > 0.95


@pytest.mark.parametrize("ranks", [1, 2])
def test_momentum_exchanged_with_smoothing(tmp_path, ranks):
    """Coupled smokeBox: the deposits (Ksl, Ksl Us) are smoothed and the particles sample
    the smoothed U and grad p, the adjoint: the momentum check stays at the solver's
    tolerance (1e-10) instead of round-off, far below the force itself."""
    case = copy_case("smokeBox", tmp_path)
    set_entry(case, CP, "smoothing", smoothing(3))
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case)

    log = (case / "log.vansDemFoam").read_text()
    assert "Coupling: smoothing diffusion" in log
    errors = diagnostics.table(case)["momentumError"]
    assert len(errors) >= 10
    print(f"np{ranks}: largest momentum error {max(errors):.2e}")
    assert max(errors) < 1e-8      # regression check: measured 1.2e-9 serial, 9e-10 on 2 ranks
    assert "smoothing (part of void fraction and forces)" in log
    assert diagnostics.timing(case)["smoothing"]["seconds"] > 0


# ---------------------------------------------------------------------------
# fluidized bed (cases/verification/fluidizedBed: 2,025 beads of 1 mm, coupled, formulation B)

BED = dict(n=2025, d=1e-3, rho_p=2500.0, rho_f=1000.0, nu=1e-6, width=0.01, length=0.06,
           U=0.03, dt_dem=1e-5)
# the bed's mean eps without smoothing at 0.5 cells/d (bench/RESULTS.md, DiFelice): 0.582
EPS_UNSMOOTHED = 0.582

# name, cells across the 1 cm column, bandwidth, largest dP error, largest eps change, run limit [s]
FLUIDBED = [
    ("0.5-cells-per-d", 5, 3, 0.03, 0.02, 600),
    ("1-cell-per-d", 10, 3, 0.03, 0.02, 1200),
    ("2-cells-per-d", 20, 3, 0.03, 0.02, 10800),    # 6,332 s beside a 2-rank run
]


@pytest.mark.parametrize("row", FLUIDBED, ids=[r[0] for r in FLUIDBED])
def test_fluidized_bed_with_smoothing(tmp_path, row):
    """The frictional pressure drop equals the buoyant weight per area (exact at steady
    fluidization) and the bed's eps stays what it is without smoothing; no bead lost."""
    from cfddem.fluidbed import evaluate

    name, nx, bandwidth, tol_dp, tol_eps, limit = row
    t_end, t_from = 0.4, 0.15
    case = copy_case("verification/fluidizedBed", tmp_path)
    set_top(case, "system/blockMeshDict", {"nx": nx, "nz": 6 * nx})
    set_entry(case, CP, "forceModels/drag", "{ type DiFelice; }")
    set_entry(case, CP, "smoothing", smoothing(bandwidth))
    set_entry(case, "system/controlDict", "endTime", t_end)
    set_entry(case, "system/controlDict", "writeInterval", t_end)
    run(["./Allrun"], cwd=case, timeout=limit)

    log = (case / "log.vansDemFoam").read_text()
    assert "Coupling: smoothing diffusion" in log
    steps = diagnostics.table(case)
    assert set(steps["particles"][1:]) == {BED["n"]}
    assert max(steps["volumeError"]) < 1e-12
    assert max(steps["momentumError"]) < 1e-8
    r = evaluate(case, t_from=t_from, **BED)
    eps_change = abs(r["eps_bed"] - EPS_UNSMOOTHED) / EPS_UNSMOOTHED
    print(f"{name}: dP_fr {r['dp_fr']:.2f} Pa vs {r['dp_theory']:.2f} Pa (error "
          f"{100 * r['dp_error']:.2f} %), eps {r['eps_bed']:.4f} ({100 * eps_change:.2f} % "
          f"from the unsmoothed {EPS_UNSMOOTHED})")
    assert r["dp_error"] < tol_dp
    assert eps_change < tol_eps


# ---------------------------------------------------------------------------
# bad input (the settling case; same contract as test_bad_input.py)

BAD = [
    ("negative-bandwidth", smoothing(-1), ["bandwidth", "-1", "must be positive", "couplingProperties"]),
    ("zero-bandwidth", smoothing(0), ["bandwidth", "must be positive", "couplingProperties"]),
    ("missing-bandwidth", "{ model diffusion; }", ["bandwidth", "couplingProperties"]),
    ("unknown-model", "{ model blur; bandwidth 3; }",
     ["Unknown smoothing model", "blur", "diffusion", "none", "couplingProperties"]),
    ("missing-model", "{ bandwidth 3; }", ["model", "couplingProperties"]),
    ("zero-steps", "{ model diffusion; bandwidth 3; steps 0; }", ["steps", "at least 1"]),
    ("not-a-dictionary", "diffusion", ["smoothing must be a dictionary", "couplingProperties"]),
]


@pytest.mark.parametrize("row", BAD, ids=[r[0] for r in BAD])
def test_bad_smoothing_input_is_a_clear_error(tmp_path, row):
    _, value, fragments = row
    case = copy_case("verification/settlingSphere", tmp_path)
    (case / "dem/out").mkdir(parents=True, exist_ok=True)
    run(["blockMesh"], cwd=case)
    set_entry(case, CP, "smoothing", value)
    proc = run(["vansDemFoam"], cwd=case, check=False, timeout=120)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0, text[-2000:]
    assert proc.returncode not in (-11, 139, -6, 134), "crashed"
    for f in fragments:
        assert f in text, f"missing {f!r} in:\n{text[-2500:]}"


def test_default_is_no_smoothing(tmp_path):
    """No `smoothing` entry: none, and the log says so."""
    case = copy_case("verification/settlingSphere", tmp_path)
    set_entry(case, "system/controlDict", "endTime", 0.001)
    run(["./Allrun"], cwd=case)
    log = (case / "log.vansDemFoam").read_text()
    assert "Coupling: smoothing none" in log
    assert "smoothing (part of" not in log
    assert "smoothing" not in diagnostics.timing(case)
