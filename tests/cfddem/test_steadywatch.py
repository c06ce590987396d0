"""cfddem.steadywatch: the stop request comes after the steady start plus tau, never while
the chute is still filling, and only the flowing beads (type 1) count."""
from __future__ import annotations

import json
import re

import numpy as np
import pytest

from cfddem import steadywatch
from cfddem.dump import Frame, write_dump

COLS = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "radius", "mass"]
DT, EVERY, LENGTH, DP, RHO = 1e-4, 100, 0.1, 1e-3, 2500.0


def _frame(k: int, rng, t_fill: float, n_full: int = 400, n_walls: int = 300,
           jump_rate: float = 0.0) -> Frame:
    """Beads moving at 0.2 m/s along z; the chute fills (front at 0.2 t) until t_fill, then
    the count is steady (with noise); fixed type-2 wall particles in every frame. With
    ``jump_rate`` [beads/s], beads at rest pile up after t_fill in the last 8 % of the chute,
    clear of the last flux plane's slab: a jump growing slowly from the end."""
    t = k * EVERY * DT
    front = min(1.0, t / t_fill) * LENGTH
    n = max(1, int(n_full * front / LENGTH) + int(rng.integers(-5, 6)))
    z = rng.random(n) * front
    v = np.full(n, 0.2)
    held = int(jump_rate * max(0.0, t - t_fill))
    if held:
        z = np.concatenate([z, LENGTH * (0.92 + 0.08 * rng.random(held))])
        v = np.concatenate([v, np.zeros(held)])
        n += held
    beads = np.column_stack([np.arange(1, n + 1), np.ones(n), rng.random((n, 2)) * 0.01, z,
                             np.zeros((n, 2)), v, np.full(n, DP / 2),
                             np.full(n, 5e-6)])          # mass column: an apparent mass
    w = np.column_stack([n + 1 + np.arange(n_walls), np.full(n_walls, 2),
                         rng.random((n_walls, 3)) * [0.01, 0.01, LENGTH], np.zeros((n_walls, 3)),
                         np.full(n_walls, DP / 4), np.full(n_walls, 1.0)])
    box = np.array([[0, 0.01], [0, 0.01], [0, LENGTH]])
    return Frame(k * EVERY, list(COLS), np.vstack([beads, w]), box, t, "synthetic")


def _case(tmp_path, nframes: int, t_fill: float, jump_rate: float = 0.0, n_full: int = 400):
    (tmp_path / "dem/mesh").mkdir(parents=True)
    (tmp_path / "dem/out").mkdir()
    (tmp_path / "dem/mesh/geometry.json").write_text(
        json.dumps({"parameters": {"length": LENGTH, "d_p": DP}}))
    rng = np.random.default_rng(3)
    for k in range(nframes + 1):     # the newest dump is left alone (it may be incomplete)
        write_dump(tmp_path / f"dem/out/dump.{k * EVERY}.liggghts",
                   [_frame(k, rng, t_fill, n_full, jump_rate=jump_rate)])
    return tmp_path


def _watch(case, tau: float) -> int:
    return steadywatch.main(["--case", str(case), "--dt", str(DT), "--density", str(RHO),
                             "--tau", str(tau), "--once"])


def test_no_stop_while_filling(tmp_path, capsys):
    """No stop while the chute fills; the look says which series still move (log.steady)."""
    case = _case(tmp_path, 60, t_fill=1.0)          # 0.6 s of a 1 s fill
    assert _watch(case, 0.2) == 0
    assert not (case / "stop").exists() and not (case / "dem/steady.json").exists()
    line = capsys.readouterr().out
    assert line.startswith("steadywatch: t = 0.59 s (60 dumps): not steady yet (count, flux"), line


@pytest.mark.parametrize("tau, stops", [(0.3, True), (0.9, False)])
def test_stop_after_steady_start_plus_tau(tmp_path, capsys, tau, stops):
    case = _case(tmp_path, 100, t_fill=0.3)         # filled at 0.3 s, dumps to 0.99 s
    assert _watch(case, tau) == 0
    assert (case / "stop").exists() == stops
    if not stops:       # steady from about 0.3 s, not yet averaged over tau
        assert re.search(r"steady from 0\.\d+ s, averaging until 1\.\d+ s", capsys.readouterr().out)
    if stops:
        info = json.loads((case / "dem/steady.json").read_text())
        assert 0.25 <= info["t_steady"] <= 0.5
        assert info["t_stop_request"] - info["t_steady"] >= tau
        # the flux level is rho_p V_p n u / length of the flowing beads only, not the dump's
        # (apparent) mass column and not the wall particles
        q = RHO * np.pi / 6 * DP**3 * 400 * 0.2 / LENGTH
        fluxes = [v for k, v in info["levels"].items() if k.startswith("flux")]
        assert np.allclose(fluxes, q, rtol=0.15)
        assert info["levels"]["count"] == pytest.approx(400, rel=0.05)


def test_no_stop_while_a_jump_grows_from_the_end(tmp_path):
    """After the fill, 240 beads/s pile up at rest near the outlet: the count grows 4 % over
    the run (inside the 5 % band, so count and fluxes alone look steady: checked), the last
    segment's holdup by 40 %; the watcher must not stop."""
    case = _case(tmp_path, 100, t_fill=0.3, jump_rate=240.0, n_full=4000)
    reader = steadywatch.SeriesReader(case / "dem/out", DT, np.array([0.1, 0.3, 0.5, 0.7, 0.9])
                                      * LENGTH, DP, RHO)
    reader.update()
    t, series = reader.series()
    old = {k: v for k, v in series.items() if not k.startswith("holdup")}
    assert steadywatch.steady_stop_time(t, old, 0.3, 0.05)[0] is not None
    assert steadywatch.steady_stop_time(t, series, 0.3, 0.05)[0] is None
    assert _watch(case, 0.3) == 0
    assert not (case / "stop").exists()


def test_bad_geometry_is_a_clear_error(tmp_path, capsys):
    assert _watch(tmp_path, 1.0) == 1
    assert "geometry.json" in capsys.readouterr().err
