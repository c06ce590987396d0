"""Eq. (3) binning, depth, cross-sections and Froude numbers on synthetic sets with known answers."""

import numpy as np
import pytest

from cfddem.averaging import BinAverager, cross_section, froude
from cfddem.closures import G
from cfddem.grid import Axes, Grid
from pp_synth import lattice, make_frame, uniform_box

DP = 1e-3


# --- uniform random packing of known alpha -------------------------------------------------
# (alpha, box size [m] (x, y, z), frames)
PACKINGS = [
    (0.10, (0.02, 0.01, 0.04), 4),
    (0.30, (0.02, 0.01, 0.04), 2),
    (0.55, (0.01, 0.008, 0.03), 3),
]


@pytest.mark.parametrize("alpha,size,frames", PACKINGS)
def test_uniform_packing_gives_alpha(alpha, size, frames):
    rng = np.random.default_rng(1)
    vp = np.pi * DP ** 3 / 6
    n = int(round(alpha * np.prod(size) / vp))
    alpha_true = n * vp / np.prod(size)
    grid = Grid.paper((0, 0, 0), size, DP)
    acc = BinAverager(grid, diameter=DP)
    for k in range(frames):
        acc.add(make_frame(uniform_box(rng, n, (0, 0, 0), size), np.zeros((n, 3)), DP / 2, k))
    a = acc.result().alpha
    # all particle volume is in the grid: the cell mean is exact
    assert a.mean() == pytest.approx(alpha_true, rel=1e-12)
    # each cell is a Poisson count: within 5 sigma of alpha
    lam = n * grid.cell_volume / np.prod(size)
    sigma = np.sqrt(lam / frames) * vp / grid.cell_volume
    assert np.max(np.abs(a - alpha_true)) < 5 * sigma + 1e-12
    assert abs(a.std() - sigma) < 0.25 * sigma        # the scatter is statistical, not a bias


# --- linear velocity field ------------------------------------------------------------------
# (coefficients of v_z = c0 + c1 x + c2 y + c3 z, lattice offset inside a cell)
LINEAR = [
    ((0.2, 0.0, 0.0, 0.0), "centred"),
    ((0.1, 3.0, -2.0, 1.5), "centred"),
    ((0.1, 3.0, -2.0, 1.5), "random"),
]


@pytest.mark.parametrize("coef,layout", LINEAR)
def test_linear_velocity_average_is_exact(coef, layout):
    size = (0.012, 0.006, 0.02)
    grid = Grid.paper((0, 0, 0), size, DP)
    h = np.array(grid.spacing)
    if layout == "centred":     # 2x2x2 particles symmetric about each cell centre
        pos = lattice((0, 0, 0), size, h / 2)
    else:
        pos = uniform_box(np.random.default_rng(3), 4000, (0, 0, 0), size)
    vz = coef[0] + pos @ np.array(coef[1:])
    vel = np.column_stack([np.zeros(len(pos)), np.zeros(len(pos)), vz])
    acc = BinAverager(grid, diameter=DP)
    acc.add(make_frame(pos, vel, DP / 4))
    res = acc.result()
    flat, _ = grid.index(pos)
    expect = np.bincount(flat, vz, grid.ncells) / np.maximum(np.bincount(flat, None, grid.ncells), 1)
    got = np.nan_to_num(res.mean["vz"].ravel())
    np.testing.assert_allclose(got, expect, rtol=0, atol=1e-13)
    if layout == "centred":     # and, by symmetry, equals the field at the cell centre
        c = np.stack(np.meshgrid(*[grid.centres(k) for k in range(3)], indexing="ij"), -1)
        np.testing.assert_allclose(res.mean["vz"], coef[0] + c @ np.array(coef[1:]), atol=1e-13)
    prof = cross_section(res, occupancy_min=0.0)
    s_of = np.unravel_index(flat, grid.shape)[2]
    np.testing.assert_allclose(prof["u"], np.bincount(s_of, vz) / np.bincount(s_of), atol=1e-13)


# --- depth of a flat layer ------------------------------------------------------------------
# (layer top H [m], particle diameter, depth_from, bed)
LAYERS = [
    (0.005, 1e-3, "top", 0.0),
    (0.0081, 1e-3, "top", 0.0),
    (0.0081, 1e-3, "centre", 0.0),
    (0.004, 0.5e-3, "top", 0.002),
]


@pytest.mark.parametrize("H,dp,depth_from,bed", LAYERS)
def test_depth_of_flat_layer(H, dp, depth_from, bed):
    size = (0.01, 0.02, 0.03)
    grid = Grid.paper((0, 0, 0), size, dp)
    # a layer of particles resting on the bed with tops exactly at bed + H
    pos = lattice((0, 0, 0), (size[0], 1, size[2]), (dp, 1, dp))
    layers = np.arange(bed + H - dp / 2, bed, -dp)
    pos = np.concatenate([np.column_stack([pos[:, 0], np.full(len(pos), y), pos[:, 2]])
                          for y in layers])
    acc = BinAverager(grid, bed=bed, depth_from=depth_from, diameter=dp)
    acc.add(make_frame(pos, np.zeros_like(pos), dp / 2))
    res = acc.result()
    expect = H if depth_from == "top" else H - dp / 2
    np.testing.assert_allclose(res.depth, expect, rtol=1e-12)
    prof = cross_section(res, bed=bed)
    np.testing.assert_allclose(prof["depth"], expect, rtol=1e-12)
    np.testing.assert_allclose(prof["width"], size[0], rtol=1e-12)


def test_cross_section_alpha_and_flux_of_random_layer():
    rng = np.random.default_rng(7)
    size, H, U, alpha = (0.02, 0.02, 0.04), 0.008, 0.5, 0.4
    vp = np.pi * DP ** 3 / 6
    n = int(alpha * size[0] * H * size[2] / vp)
    grid = Grid.paper((0, 0, 0), size, DP)
    acc = BinAverager(grid, diameter=DP)
    for k in range(4):
        pos = uniform_box(rng, n, (0, DP / 2, 0), (size[0], H - DP / 2, size[2]))
        vel = np.column_stack([np.zeros(n), np.zeros(n), np.full(n, U)])
        acc.add(make_frame(pos, vel, DP / 2, k))
    prof = cross_section(acc.result())
    # alpha = particle volume / (width * depth); depth from the highest particle (close to H)
    assert np.nanmean(prof["depth"]) == pytest.approx(H, rel=0.05)
    expected = n * vp / size[2] / (size[0] * prof["depth"])
    np.testing.assert_allclose(prof["alpha"], expected, rtol=0.15)
    assert np.nanmean(prof["alpha"]) == pytest.approx(np.nanmean(expected), rel=0.02)
    np.testing.assert_allclose(prof["u"], U, rtol=1e-12)
    # volume flux = alpha * area * u = particle volume per length * U
    assert np.sum(prof["q"]) * grid.spacing[2] == pytest.approx(n * vp * U, rel=1e-12)


def test_axes_permutation_gives_same_profile():
    rng = np.random.default_rng(2)
    n = 3000
    pos = uniform_box(rng, n, (0, 0, 0), (0.01, 0.006, 0.03))
    vel = rng.normal(size=(n, 3))
    a1 = BinAverager(Grid.paper((0, 0, 0), (0.01, 0.006, 0.03), DP), diameter=DP)
    a1.add(make_frame(pos, vel, DP / 2))
    # stream along x, depth along z, width along y
    p2, v2 = pos[:, [2, 0, 1]], vel[:, [2, 0, 1]]
    ax = Axes.from_names("x", "z")
    a2 = BinAverager(Grid.paper((0, 0, 0), (0.03, 0.01, 0.006), DP, ax), ax, diameter=DP)
    a2.add(make_frame(p2, v2, DP / 2))
    c1, c2 = cross_section(a1.result()), cross_section(a2.result())
    for k in ("alpha", "depth", "u", "Fr"):
        np.testing.assert_allclose(c1[k], c2[k], rtol=1e-12)


# --- Froude number of a known state --------------------------------------------------------
# (u, h, g, angle, use_cos, expected)
FROUDE = [
    (1.0, 0.1, 10.0, 0.0, False, 1.0),
    (0.5, 0.00625, 10.0, 0.0, False, 2.0),
    (0.5, 0.00625, 10.0, 60.0, True, 2.0 * np.sqrt(2.0)),
    (0.17, 0.008, G, 19.0, False, 0.17 / np.sqrt(G * 0.008)),
    (0.17, 0.008, G, 19.0, True, 0.17 / np.sqrt(G * np.cos(np.radians(19)) * 0.008)),
]


@pytest.mark.parametrize("u,h,g,angle,use_cos,expected", FROUDE)
def test_froude_of_known_state(u, h, g, angle, use_cos, expected):
    assert froude(np.array([u]), np.array([h]), g, angle, use_cos)[0] == pytest.approx(expected,
                                                                                        rel=1e-12)
