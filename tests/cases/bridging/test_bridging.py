"""Bridging upstream of a conduit constriction (cases/bridging), real runs through the sweep
driver (two runs at a time, early stop):
- a wide opening (w/d_p = 8) never clogs in N seeds, a narrow one always does, for each fluid
  treatment (w/d_p = 2 dry, 1.5 with the liquid, whose drag drains w/d_p = 2);
- mass is conserved through the opening: inserted = in the domain + removed (every run);
- overlaps stay below 1 % of d_p (the contact stiffness choice);
- one-way and two-way with (near) zero fluid velocity and density reduce to the dry mode.
Small runs: 150 particles of 4 mm, 2-D slab."""
from __future__ import annotations

import numpy as np
import pytest

from cfddem.sweep import RunSpec, run_sweep

N_SEEDS = 2
SMALL = [("constant/couplingProperties", "dem/variables/nParticles", "150")]
# treatment, opening/d_p, expected: clogs in every seed (True) or in none (False)
TABLE = [
    ("dry", 2, True), ("dry", 8, False),
    # one-way at w/d_p = 2: the potential flow is not blocked by an arch (7.5 m/s through the
    # throat), its drag pushes the particles through; 1.5 d_p is the narrow opening there
    ("prescribed", 1.5, True), ("prescribed", 8, False),
    # two-way, pressure-driven inlet (presets/coupled): at w/d_p = 2 the flow drains the
    # particles too (5-10 m/s through the throat, drag ~1e3 times the submerged weight: measured,
    # fixed-velocity and pressure inlets alike); 1.5 d_p is the narrow opening there as well
    ("coupled", 1.5, True), ("coupled", 8, False),
]


@pytest.mark.parametrize("treatment,ratio,clogs", TABLE)
def test_wide_never_narrow_always(tmp_path, treatment, ratio, clogs):
    specs = [RunSpec(treatment, ratio, k, end_time=2.0, settings=SMALL) for k in range(N_SEEDS)]
    results = run_sweep(specs, tmp_path, jobs=2)
    for r in results:
        print(f"{treatment} w/d={ratio} seed {r.seed}: {r.status}, jammed {r.jammed}, "
              f"discharged {r.mass_discharged:.3g} of {r.mass_inserted:.3g} kg, arch {r.arch_size}, "
              f"max overlap {r.max_overlap:.2e} d_p, mass balance {r.mass_balance_error:.1e}")
        assert r.status != "failed"
        assert r.n_inserted == 150
        # mass conservation through the opening, counted and by mass
        assert r.n_inserted == r.n_in_domain + r.n_removed
        assert abs(r.mass_balance_error) < 1e-9
        assert r.max_overlap < 0.01
        assert r.jammed is clogs
        if clogs:
            assert r.arch_size >= 1 and r.mass_before_jam < r.mass_inserted
        else:
            # never clogged: (nearly) everything left, only dead-zone particles on the ledges
            assert r.mass_discharged > 0.8 * r.mass_inserted


NO_FLUID = SMALL + [("system/conduitProperties", "fluidVelocity", "0"),
                    ("constant/transportProperties", "rho", "1e-9"),
                    ("constant/couplingProperties", "dem/variables/rhop", "1000")]
N_FRAMES = 25          # dumps 5 ms apart: 0.005 ... 0.125 s


def _max_position_difference(a_glob: str, b_glob: str) -> float:
    """Frame by frame, the same particles (by id) at the same places: the largest difference."""
    from cfddem.dump import expand_paths, iter_frames
    a, b = expand_paths(a_glob), expand_paths(b_glob)
    assert len(a) > N_FRAMES and len(b) > N_FRAMES
    assert [p.split("/")[-1] for p in a[:N_FRAMES + 1]] == \
        [p.split("/")[-1] for p in b[:N_FRAMES + 1]]
    worst = 0.0
    for pa, pb in zip(a[1:N_FRAMES + 1], b[1:N_FRAMES + 1]):
        fa, fb = next(iter(iter_frames(pa))), next(iter(iter_frames(pb)))
        ia, ib = np.argsort(fa["id"]), np.argsort(fb["id"])
        assert np.array_equal(fa["id"][ia], fb["id"][ib])
        worst = max(worst, float(np.abs(fa.positions()[ia] - fb.positions()[ib]).max()))
    return worst


@pytest.mark.parametrize("treatment", ["prescribed", "coupled"])
def test_with_no_fluid_is_dry(tmp_path, treatment):
    """One-way and two-way with U_f = 0 and rho_f = 1e-9 (fluid forces ~1e-12 of gravity)
    against dry, same particle density: the same particles at the same places. Coupled, the
    fluid is still solved (the particles' displacement drives it, Courant number up to ~0.4 while
    particles are inserted), but every force on the particles scales with rho_f. Dense granular
    flow is chaotic: a 1e-12 perturbation grows to ~1e-6 m by 0.125 s and to macroscopic after
    (measured: 5e-5 m one-way, 1e-5 m coupled at 0.13 s; 1.5e-3 and 3e-4 m at 0.145 s; 15 % of
    the mass discharged at 0.4 s), so the comparison is frame by frame up to 0.125 s, within
    1e-3 d_p."""
    specs = [RunSpec("dry", 4, 0, end_time=0.13, settings=SMALL),
             RunSpec(treatment, 4, 0, end_time=0.13, settings=NO_FLUID)]
    run_sweep(specs, tmp_path, jobs=2)
    worst = _max_position_difference(
        str(tmp_path / "runs/dry/w4_s0/dem/out/dump*.liggghts"),
        str(tmp_path / f"runs/{treatment}/w4_s0/dem/out/dump*.liggghts"))
    print(f"{treatment}: max position difference to 0.125 s: {worst:.2e} m")
    assert worst < 1e-3 * 4e-3


@pytest.mark.parametrize("treatment", ["dry", "coupled"])
def test_3d_runs(tmp_path, treatment):
    """The 3-D preset (square conduit 10 d_p, slot w across the full depth, cells d_p) runs and
    conserves mass: a smoke test, 60 particles to 0.15 s (the full preset: README)."""
    few = [("constant/couplingProperties", "dem/variables/nParticles", "60")]
    r, = run_sweep([RunSpec(treatment, 4, 0, dimension=3, end_time=0.15, settings=few)],
                   tmp_path, jobs=1)
    print(f"3-D {treatment}: {r.status}, {r.n_inserted} inserted, {r.n_in_domain} in the domain, "
          f"{r.n_removed} removed, max overlap {r.max_overlap:.2e} d_p, {r.wall_s:.0f} s")
    assert r.status == "time-limit" and r.t_end == pytest.approx(0.15)
    assert r.n_inserted == 60 and r.n_inserted == r.n_in_domain + r.n_removed
    assert abs(r.mass_balance_error) < 1e-9
    assert r.max_overlap < 0.01
