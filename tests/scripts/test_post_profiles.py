"""End to end: a synthetic chute run (filling, then steady) through scripts.profiles."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from pp_synth import make_frame
from scripts import profiles as P
from scripts.dump import write_dump
from scripts.tables import read_table

DP, U, H, ALPHA, L, W = 1e-3, 0.5, 0.008, 0.25, 0.1, 0.01
DT, EVERY, NFRAMES = 1e-4, 100, 50          # frames every 0.01 s, t = 0 .. 0.49 s
T_FILL = L / U                              # 0.2 s: the front reaches the end


def chute_frames(seed=0):
    rng = np.random.default_rng(seed)
    vp = np.pi * DP ** 3 / 6
    n_full = int(ALPHA * W * H * L / vp)
    for k in range(NFRAMES):
        t = k * EVERY * DT
        front = min(U * t, L)
        n = int(n_full * front / L)
        pos = np.column_stack([rng.random(n) * W, DP / 2 + rng.random(n) * (H - DP),
                               rng.random(n) * front])
        vel = np.column_stack([np.zeros(n), np.zeros(n), np.full(n, U)])
        yield make_frame(pos, vel, DP / 2, k * EVERY, box=[[0, W], [0, 0.02], [0, L]])


@pytest.fixture(scope="module")
def chute_dump(tmp_path_factory):
    p = tmp_path_factory.mktemp("chute") / "dump.chute"
    write_dump(p, chute_frames(), precision=8)
    return p


def test_profiles_of_a_steady_layer(chute_dump):
    cfg = P.ProfileConfig(dt=DT, angle=19.0, progress=False, cg_widths=(1.0,))
    res = P.compute_profiles(str(chute_dump), cfg)
    # steady state detected after the filling time (not at a fixed start time)
    assert T_FILL - 0.02 <= res.t_steady <= T_FILL + 0.08
    assert res.window[1] == pytest.approx(0.49)
    assert res.fields.nframes == round((0.49 - res.window[0]) / 0.01) + 1
    pr = res.profile
    inner = slice(5, -5)
    # highest of ~lam particles with centres uniform in [DP/2, H - DP/2] (+ radius): E[max]
    lam = ALPHA * W * H * L / (np.pi * DP ** 3 / 6) / (W / 2e-3 * L / 2e-3)
    expect_h = H - (H - DP) / (lam + 1)
    assert np.nanmean(pr["depth"][inner]) == pytest.approx(expect_h, rel=0.02)
    assert np.nanmean(pr["alpha"][inner]) == pytest.approx(ALPHA * (H / np.nanmean(pr["depth"])),
                                                           rel=0.03)
    np.testing.assert_allclose(pr["u"][inner], U, rtol=1e-9)
    fr = U / np.sqrt(9.81 * pr["depth"][inner])
    np.testing.assert_allclose(pr["Fr"][inner], fr, rtol=1e-9)
    np.testing.assert_allclose(pr["Fr_gcos"][inner], fr / np.sqrt(np.cos(np.radians(19))),
                               rtol=1e-9)
    # mass conservation: the volume flux is the same along the chute
    q = pr["q"][inner]
    assert np.std(q) / np.mean(q) < 0.05
    # coarse graining agrees with binning on this uniform layer
    d = {r["quantity"]: r for r in res.cg_diff}
    assert d["u"]["max"] < 1e-9 and d["alpha"]["L1_rel"] < 0.1


def test_command_writes_csv_and_png(chute_dump, tmp_path):
    out = tmp_path / "post"
    rc = P.main([str(chute_dump), "--dt", str(DT), "--out", str(out), "--angle", "19",
                 "--cg-width", "1", "2", "--ref-origin", "0.05", "--ref-length", "0.05",
                 "--quiet"])
    assert rc == 0
    cols, meta = read_table(out / "profiles.csv")
    for c in ("z", "alpha", "depth", "u", "Fr", "Fr_gcos", "q", "x/L", "vx", "vy", "vz"):
        assert c in cols
    assert meta["stream_axis"] == "z"
    for f in ("fig3.png", "fig5.png", "timeseries.png"):
        assert (out / f).stat().st_size > 5000
    ts, _ = read_table(out / "timeseries.csv")
    assert ts["count"].size == NFRAMES
    s = json.loads((out / "summary.json").read_text())
    assert s["Fr_first"] == pytest.approx(U / np.sqrt(9.81 * H), rel=0.1)
    assert (out / "cg_vs_bin.csv").read_text().count("\n") == 5
    z = np.load(out / "fields.npz")
    assert z["alpha"].shape == (5, 20, 50)


def test_fixed_start_single_pass_and_errors(chute_dump, tmp_path, capsys):
    cfg = P.ProfileConfig(dt=DT, t_start=0.3, progress=False)
    res = P.compute_profiles(str(chute_dump), cfg)
    assert res.window == (0.3, pytest.approx(0.49)) and res.fields.nframes == 20
    # a run that never becomes steady: a clear error, not silent averages
    short = tmp_path / "short.dump"
    write_dump(short, list(chute_frames())[:15])
    assert P.main([str(short), "--dt", str(DT), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert "no steady state detected" in capsys.readouterr().err


CHUTE_IN = (Path(__file__).parent / "pp_chute.in")


@pytest.mark.skipif(shutil.which("liggghts") is None, reason="liggghts not installed")
def test_real_liggghts_chute(tmp_path):
    """A small inclined LIGGGHTS chute (25 deg, d = 2 mm, 3000 particles/s inserted at 0.4 m/s):
    steady state detected after the filling, and the averaged volume flux q = [u] * volume per
    length gives back the inserted mass flux."""
    (tmp_path / "in.chute").write_text(CHUTE_IN.read_text())
    r = subprocess.run(["liggghts", "-in", "in.chute", "-log", "log", "-screen", "screen"],
                       cwd=tmp_path, timeout=120, capture_output=True)
    assert r.returncode == 0, (tmp_path / "screen").read_text()[-2000:]
    res = P.compute_profiles(str(tmp_path / "dump.chute"),
                             P.ProfileConfig(dt=2e-5, angle=25.0, progress=False))
    assert 0.2 < res.t_steady < 0.5
    rho, vp = 2500.0, 4 / 3 * np.pi * 1e-3 ** 3
    q = res.profile["q"][10:]                       # downstream of the insertion region
    assert np.nanmean(q) * rho == pytest.approx(3000 * rho * vp, rel=0.03)
    assert np.all(res.profile["Fr"][10:] > 1)       # a fast supercritical chute flow
