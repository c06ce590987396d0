"""Gaussian coarse graining: exact kernel sums, uniform fields, convergence to binning."""

from math import erf, sqrt

import numpy as np
import pytest

from cfddem.averaging import BinAverager, cross_section
from cfddem.coarse import CGField, CGProfile, gaussian_stencil
from cfddem.compare import error_norms
from cfddem.grid import Grid
from pp_synth import make_frame, uniform_box

DP = 1e-3


@pytest.mark.parametrize("w,s0", [(1e-3, 0.0101), (2e-3, 0.0123), (0.6e-3, 0.0150)])
def test_single_particle_line_volume_is_the_gaussian(w, s0):
    grid = Grid.paper((0, 0, 0), (0.01, 0.01, 0.03), DP)
    cg = CGProfile(grid, w, diameter=DP, cutoff=4.0)
    cg.add(make_frame(np.array([[0.005, 0.005, s0]]), np.zeros((1, 3)), DP / 2))
    lv = cg.result()["line_volume"]
    z = grid.centres(2)
    g = np.exp(-0.5 * (z - s0) ** 2 / w ** 2) / (sqrt(2 * np.pi) * w)
    g[np.abs(z - s0) > 4 * w] = 0
    g /= erf(4 / sqrt(2))                                     # truncated kernel renormalised
    np.testing.assert_allclose(lv, np.pi * DP ** 3 / 6 * g, rtol=1e-12, atol=0)


@pytest.mark.parametrize("w", [1e-3, 2e-3, 3e-3])
def test_stencil_integrates_to_one_inside(w):
    x = np.array([0.0151, 0.0203, 0.0337])
    h = 2e-3
    idx, wt = gaussian_stencil(x, 0.0, h, 30, w, cutoff=5.0)
    # Riemann sum of a Gaussian sampled at spacing h: 1 within 2 exp(-2 pi^2 w^2 / h^2)
    bound = 2 * np.exp(-2 * np.pi ** 2 * w ** 2 / h ** 2) + 1e-6   # + discrete cut-off
    np.testing.assert_allclose(wt.sum(axis=1) * h, 1.0, atol=bound)


def test_cg_field_of_uniform_packing():
    rng = np.random.default_rng(4)
    size, alpha = (0.03, 0.03, 0.03), 0.3
    vp = np.pi * DP ** 3 / 6
    n = int(alpha * np.prod(size) / vp)
    grid = Grid.paper((0, 0, 0), size, DP)
    cg = CGField(grid, 1.5e-3, fields=["vz"], diameter=DP)
    for k in range(6):
        pos = uniform_box(rng, n, (0, 0, 0), size)
        cg.add(make_frame(pos, np.tile([0, 0, 0.7], (n, 1)), DP / 2, k))
    r = cg.result()
    inner = r["alpha"][3:-3, 5:-5, 3:-3]
    assert inner.mean() == pytest.approx(n * vp / np.prod(size), rel=0.02)
    np.testing.assert_allclose(r["vz"][r["alpha"] > 0], 0.7, rtol=1e-12)
    # total volume on the grid (volume of the cells) equals the particle volume, minus what
    # leaks through the box faces (one-sided for particles within ~w of a face)
    total = r["alpha"].sum() * grid.cell_volume
    assert 0.7 < total / (n * vp) <= 1.0 + 1e-6


def test_cg_converges_to_binning_as_w_decreases():
    """A density ramp along z: CG(w) -> the binned profile as w shrinks (smooth field)."""
    rng = np.random.default_rng(5)
    size = (0.02, 0.01, 0.06)
    grid = Grid.paper((0, 0, 0), size, DP)
    bins = BinAverager(grid, diameter=DP)
    ws = [4e-3, 2e-3, 1e-3]
    cgs = [CGProfile(grid, w, diameter=DP) for w in ws]
    for k in range(6):
        z = size[2] * np.sqrt(rng.random(60000))          # density grows linearly in z
        pos = np.column_stack([rng.random(z.size) * size[0], rng.random(z.size) * size[1], z])
        vel = np.column_stack([np.zeros(z.size), np.zeros(z.size), 0.1 + 5 * z])
        f = make_frame(pos, vel, DP / 2, k)
        bins.add(f)
        for c in cgs:
            c.add(f)
    b = bins.result()
    lv_bin = b.alpha.sum(axis=(0, 1)) * grid.spacing[0] * grid.spacing[1]
    inner = slice(8, -8)                          # away from the ends (one-sided kernels)
    errs = [error_norms(c.result()["line_volume"][inner], lv_bin[inner])["L2_rel"] for c in cgs]
    assert errs[0] > errs[1] > errs[2]
    assert errs[-1] < 0.03
    # the velocity, linear in z, is reproduced by both
    u_cg = cgs[-1].result()["vz"][inner]
    z = grid.centres(2)[inner]
    np.testing.assert_allclose(u_cg, 0.1 + 5 * z, rtol=0.02)
    np.testing.assert_allclose(cross_section(b, occupancy_min=0)["u"][inner], 0.1 + 5 * z,
                               rtol=0.02)
