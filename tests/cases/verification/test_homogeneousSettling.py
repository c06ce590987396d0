"""Hindered settling of a homogeneous suspension in a fully periodic box
(cases/verification/homogeneousSettling: 512 beads of 1 mm on a simple-cubic lattice, Di Felice
drag, formulation B, meanPressureGradient mixtureWeight), at solid fractions 0.1 ... 0.4 and an
isolated bead's terminal Reynolds number Re_t of 0.5 and 100 (cfddem/homogeneous.py):

- the exact check: the run's mean slip equals the slip at which the drag law's force on a bead
  of a homogeneous suspension is its buoyant weight, within TOL_DRAG. The lattice spans two
  sites per cell along each axis, so eps is uniform and the fluid's mean flow is uniform: the
  coupled run must solve the same force balance. What separates the two is the output (the
  particles' mean velocity is written with 6 significant digits, 5e-6), the linear solvers'
  tolerance (1e-10) and what is left of the transient (asserted separately, TOL_STEADY):
  TOL_DRAG = 1e-4 is 20 times the first. Serial (`divided` kernels) and on 2 ranks cut normal to
  gravity, with `divided` (its parts beyond the processor and processorCyclic faces go to the
  other rank's cells: folded back, they made eps non-uniform next to the cuts and the slip 1.5 %
  low) and `centre`;
- the drive: the mean pressure gradient the uniform fluid force stands for is the mixture's
  weight, (eps rho_f + phi rho_p) g, at steady state (exact, whatever the drag law); one row
  prescribes that gradient instead (`fixed`): the same slip;
- a random suspension (the same 512 beads placed at random, cfddem.homogeneous.random_suspension)
  with the diffusion smoothing over 3 d: within TOL_RANDOM of the force balance, a regression
  check (marker `regression`: measured -0.31 % and -0.22 %, -0.22 % on 2 ranks; without
  smoothing the cells' eps scatter 0.63 ... 0.96 and the slip is +2.6 % / -0.75 % off, in the
  case's README);
- the physics comparison, Richardson-Zaki with Garside & Al-Dibouni's exponent, is printed with
  the drag law (Di Felice is not Richardson-Zaki: its deviation, +8 ... +31 %, is the law's own,
  in the case's README), not asserted.
"""
from __future__ import annotations

import re

import pytest

from cfddem import caselayer, diagnostics
from cfddem.closures import G
from cfddem.foamcase import copy_case, run, set_entry
from cfddem.homogeneous import evaluate, random_suspension

CP = "constant/couplingProperties"
TOL_DRAG = 1e-4
TOL_STEADY = 1e-4
TOL_DRIVE = 1e-6
TOL_RANDOM = 0.01
N_PARTICLES = 512

# id, solid-fraction preset, Reynolds-number preset, void-fraction model, ranks, drive
# (mixtureWeight, or fixed: the mixture's weight prescribed as the mean pressure gradient)
TABLE = [(f"phi{phi}-{regime}", f"phi{phi}", regime, "divided", 1, "mixtureWeight")
         for regime in ("stokes", "inertial") for phi in (0.1, 0.2, 0.3, 0.4)]
TABLE += [("phi0.4-inertial-centre-2ranks", "phi0.4", "inertial", "centre", 2, "mixtureWeight"),
          ("phi0.4-inertial-divided-2ranks", "phi0.4", "inertial", "divided", 2, "mixtureWeight"),
          ("phi0.3-inertial-fixed", "phi0.3", "inertial", "divided", 1, "fixed")]
RHO_P, RHO_F = 2500.0, 1000.0           # the case's beads and liquid


def _mean_pressure_gradient(case) -> float:
    """z component of the last 'Mean pressure gradient: (x y z) Pa/m' line of the log."""
    lines = re.findall(r"Mean pressure gradient: \(([^)]*)\)", (case / "log.vansDemFoam").read_text())
    return float(lines[-1].split()[2])


@pytest.mark.parametrize("row", TABLE, ids=[r[0] for r in TABLE])
def test_slip_is_the_drag_law_force_balance(tmp_path, row):
    name, phi, regime, model, ranks, drive = row
    case = copy_case("verification/homogeneousSettling", tmp_path)
    # the presets first (applying them cleans the layer), then this row's model over them
    caselayer.clean(case)
    run(["python", "-m", "cfddem.caselayer", "preset", "--case", ".", phi, regime], cwd=case)
    set_entry(case, CP, "voidFractionModel", model)
    if drive == "fixed":
        f = float(phi[3:])
        kinematic = ((1 - f) * RHO_F + f * RHO_P) * G / RHO_F
        set_entry(case, CP, "meanPressureGradient",
                  f"{{ type fixed; gradient (0 0 {-kinematic!r}); }}")
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case, timeout=600)
    r = evaluate(case)
    print(f"{name}: phi {r['phi']:.3f} Re_t {r['Re_t']:.3g} Re_p {r['Re_p']:.3g} slip "
          f"{r['slip_run']:.6g} m/s, {r['drag']} {r['slip_drag']:.6g} m/s "
          f"({100 * r['error_drag']:+.4f} %), Richardson-Zaki/Garside-Al-Dibouni "
          f"{r['slip_rz']:.6g} m/s (n {r['n']:.3f}, {100 * r['error_rz']:+.2f} %), ranks "
          f"{r['ranks']}, wall {r['wall_s']:.1f} s")
    # every bead located at every coupling step, across the periodic faces they keep crossing
    assert set(diagnostics.table(case)["particles"]) == {N_PARTICLES}
    assert r["ranks"] == ranks
    assert r["phi"] == pytest.approx(float(phi[3:]), rel=1e-9)
    assert abs(r["drift"]) < TOL_STEADY
    assert abs(r["error_drag"]) < TOL_DRAG
    mixture = (r["eps"] * r["rho_f"] + r["phi"] * r["rho_p"]) * G
    assert -_mean_pressure_gradient(case) == pytest.approx(mixture, rel=TOL_DRIVE)


RANDOM = [("phi0.2-stokes-random-b3", "phi0.2", "stokes", 1),
          ("phi0.2-inertial-random-b3", "phi0.2", "inertial", 1),
          ("phi0.2-inertial-random-b3-2ranks", "phi0.2", "inertial", 2)]


@pytest.mark.regression
@pytest.mark.parametrize("row", RANDOM, ids=[r[0] for r in RANDOM])
def test_random_suspension_with_smoothing(tmp_path, row):
    """Regression check: the tolerance is set from the values measured when it was written."""
    name, phi, regime, ranks = row
    case = copy_case("verification/homogeneousSettling", tmp_path)
    caselayer.clean(case)
    run(["python", "-m", "cfddem.caselayer", "preset", "--case", ".", phi, regime], cwd=case)
    box = 8 * float(caselayer.read(case / "system/blockMeshDict")["scale"])
    d = float(caselayer.read(case / CP)["dem"]["variables"]["dp"])
    x = random_suspension(N_PARTICLES, box, d, seed=1)
    (case / "constant/particlePositions").write_text(
        "".join(f"{a:.17g} {b:.17g} {c:.17g} {d:.17g}\n" for a, b, c in x))
    set_entry(case, CP, "dem/positionsFile", '"constant/particlePositions"')
    set_entry(case, CP, "dem/positionsDensity", RHO_P)
    set_entry(case, CP, "smoothing", "{ model diffusion; bandwidth 3; }")
    run(["./Allrun"] + (["parallel"] if ranks > 1 else []), cwd=case, timeout=600)
    r = evaluate(case)
    print(f"{name}: slip {r['slip_run']:.6g} m/s, {r['drag']} {r['slip_drag']:.6g} m/s "
          f"({100 * r['error_drag']:+.3f} %), Richardson-Zaki {100 * r['error_rz']:+.2f} %")
    assert set(diagnostics.table(case)["particles"]) == {N_PARTICLES}
    assert r["phi"] == pytest.approx(float(phi[3:]), rel=1e-9) and r["ranks"] == ranks
    assert abs(r["error_drag"]) < TOL_RANDOM
