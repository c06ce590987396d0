"""bench/peers.py, the DPMFoam fluidized bed: the references against
hand-checkable numbers, and one short real DPMFoam run (3 layers, 0.02 s)."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from bench import peers
from cfddem.closures import G, schiller_naumann_cd

GLASS = dict(d=1e-3, rho_p=2500.0, rho_f=1000.0, nu=1e-6)


def test_terminal_velocity_schiller_naumann():
    # 1 mm glass in water: Ar = 14715, Cd Re^2 = 4/3 Ar = 19620 -> Re_t = 146
    u_t, re = peers.terminal_velocity_sn(**GLASS)
    assert u_t == pytest.approx(0.146, rel=0.02)
    assert re == pytest.approx(u_t * 1e-3 / 1e-6)
    cd = schiller_naumann_cd(re)
    assert cd * re ** 2 == pytest.approx(4 / 3 * G * 1e-9 * 1500 / (1000 * 1e-12), rel=1e-9)
    # Stokes limit: 10 um glass in water, u = g d^2 (rho_p - rho_f)/(18 mu)
    u_s, _ = peers.terminal_velocity_sn(1e-5, 2500.0, 1000.0, 1e-6)
    assert u_s == pytest.approx(G * 1e-10 * 1500 / 18e-3, rel=0.01)


def test_richardson_zaki():
    eps, u_t, n = peers.bed_eps_richardson_zaki(U=0.03, **GLASS)
    # Garside & Al-Dibouni at Re_t = 146: 0.1 Re^0.9 = 8.87 -> n = (5.1 + 2.7*8.87)/9.87
    assert n == pytest.approx(2.943, abs=0.005)
    assert (5.1 - n) / (n - 2.7) == pytest.approx(0.1 * (u_t * 1e3) ** 0.9)
    assert eps == pytest.approx((0.03 / u_t) ** (1 / n))
    assert eps == pytest.approx(0.584, abs=0.005)
    # U -> u_t: eps -> 1; a wall correction (u_i = u_t 10^(-d/D)) expands the bed more
    assert peers.bed_eps_richardson_zaki(U=u_t, **GLASS)[0] == pytest.approx(1.0)
    assert peers.bed_eps_richardson_zaki(U=0.03, D=0.01, **GLASS)[0] > eps


def test_drag_balance_and_dp_theory():
    eps = peers.bed_eps_drag_balance(U=0.03, **GLASS)
    # Ergun branch at eps: (4500 (1-eps) + 1575)/eps^3 = 14715
    assert (4500 * (1 - eps) + 1575) / eps ** 3 == pytest.approx(14715, rel=1e-6)
    assert 0.6 < eps < 0.62
    dp = peers.bed_dp_theory(2025, 1e-3, 2500.0, 1000.0, 0.01)
    assert dp == pytest.approx(2025 * math.pi / 6 * 1e-9 * 1500 * G / 1e-4)
    assert dp == pytest.approx(156.0, abs=0.1)


def test_hertz_alpha_and_lattice():
    # e = 0.3: beta = ln 0.3/sqrt(ln^2 0.3 + pi^2) = -0.3578, alpha = sqrt(5) 0.3578
    assert peers.hertz_alpha(0.3) == pytest.approx(0.800, abs=0.001)
    assert peers.hertz_alpha(1.0) == 0.0
    b = peers.BED
    pos = peers.bed_lattice(b["W"], b["d"], b["spacing"], b["n_xy"], b["n_layers"], b["z0"])
    assert pos.shape == (2025, 3)
    assert pos[:, :2].min() >= b["d"] / 2 and pos[:, :2].max() <= b["W"] - b["d"] / 2
    assert pos[:, :2].min() + pos[:, :2].max() == pytest.approx(b["W"])  # centred
    assert pos[:, 2].min() == pytest.approx(0.5e-3) and pos[:, 2].max() == pytest.approx(25.7e-3)
    assert peers.bed_height(pos[:, 2], b["d"])[0] == pytest.approx(26.2e-3)
    with pytest.raises(ValueError):
        peers.bed_lattice(b["W"], b["d"], b["spacing"], 10, 1, b["z0"])


def test_dpmfoam_bed_quick(tmp_path):
    r = peers.run_dpmfoam_bed(tmp_path, quick=True)
    json.dumps(r)
    assert r["solver"] == "DPMFoam" and r["particles"] == 243 and r["t_end"] == 0.02
    for k in ("dt_fluid", "collision_substeps", "dp_fr", "dp_theory", "dp_error", "eps_bed",
              "eps_rz", "loop_s", "process_s", "peak_rss_mib", "particle_steps_per_s",
              "loop_wall_s", "particle_steps_per_wall_s", "dp_fr_sem", "eps_initial"):
        assert isinstance(r[k], (int, float)) and math.isfinite(r[k]), k
    assert r["collision_substeps"] >= 1 and r["fluid_steps"] == 200
    assert r["U_superficial"] == pytest.approx(peers.BED["U_in"], rel=1e-6)  # alpha-weighted inflow
    assert r["particles_final"] == r["particles_inside"] == 243
    assert 0 < r["dp_fr"] < 2 * r["dp_theory"]
    assert 0.3 < r["eps_bed"] < 0.95
    assert r["loop_s"] > 0 and r["process_s"] > 0 and r["peak_rss_mib"] > 10
    assert all(isinstance(s, str) for s in r["notes"]) and r["notes"]
    W, L = peers.BED["W"], peers.BED["L"]
    xyz = peers.parcel_positions(tmp_path / r["case"])[-1][1]
    assert len(xyz) == 243 and np.all(xyz >= 0)
    assert np.all(xyz[:, :2] <= W) and np.all(xyz[:, 2] <= L)
