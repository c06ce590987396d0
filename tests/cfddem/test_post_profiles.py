"""End to end: a synthetic chute run (filling, then steady) through cfddem.profiles."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cfddem import profiles as P
from cfddem.closures import G
from cfddem.dump import write_dump
from cfddem.tables import read_table
from pp_synth import make_frame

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
    fr = U / np.sqrt(G * pr["depth"][inner])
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
    assert s["Fr_first"] == pytest.approx(U / np.sqrt(G * H), rel=0.1)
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
    # ... or, asked for, the second half averaged in the same passes, said, and no steady time
    out = tmp_path / "half"
    assert P.main([str(short), "--dt", str(DT), "--out", str(out), "--quiet",
                   "--unsteady-from", "0.5"]) == 0
    cap = capsys.readouterr()
    assert "no steady state detected" in cap.err and "averaged from" in cap.err
    assert cap.out.startswith("no steady state; averaged")
    summary = json.loads((out / "summary.json").read_text())
    t_last = list(chute_frames())[14].timestep * DT
    assert summary["t_steady"] is None
    assert summary["window"] == pytest.approx([0.5 * t_last, t_last])
    assert P.main([str(short), "--dt", str(DT), "--out", str(out), "--quiet",
                   "--unsteady-from", "1"]) == 2
    assert "--unsteady-from 1: a fraction of the run" in capsys.readouterr().err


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


# ---- the chute's conventions: solid mass flux, floor, header, types ----

RHO, APPARENT = 2500.0, 2.31e-6        # a 1 mm glass bead: solid mass 1.31e-6 kg
SW, SH, SL, SN, SU = 0.01, 0.006, 0.1, 2000, 0.4    # stream: width, height, length, beads, u


def _stream_dump(tmp_path, name="stream.dump", nframes=30, **kw):
    from pp_synth import steady_stream
    p = tmp_path / name
    write_dump(p, steady_stream(nframes, SN, SU, [0, 0, 0], [SW, SH, SL], **kw), precision=10)
    return p


def test_mass_flux_is_rho_p_V_p_not_the_apparent_mass(tmp_path):
    """Under added mass the dump's mass column is the apparent mass (2.31e-6 kg against the
    solid 1.31e-6 kg of a 1 mm glass bead): the flux series and the profile's mass flux are
    rho_p V_p v, and a steady stream's flux equals its inflow within 2 %."""
    dump = _stream_dump(tmp_path, mass=APPARENT)
    inflow = RHO * np.pi * DP ** 3 / 6 * SN / SL * SU        # kg/s through any plane
    assert APPARENT / (RHO * np.pi * DP ** 3 / 6) == pytest.approx(1.76, abs=0.01)
    res = P.compute_profiles(str(dump), P.ProfileConfig(dt=1e-4, density=RHO, progress=False))
    assert res.t_steady == 0.0 and len(res.flux_mean) == 5
    for name, q in res.flux_mean.items():
        assert q == pytest.approx(inflow, rel=0.02), name
    mf = res.profile["mass_flux"][np.isfinite(res.profile["mass_flux"])]
    np.testing.assert_allclose(mf, inflow, rtol=0.02)
    # the command: --density, summary and timeseries in kg/s
    out = tmp_path / "post"
    assert P.main([str(dump), "--dt", "1e-4", "--density", "2500", "--out", str(out),
                   "--quiet"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["flux_unit"] == "kg/s" and s["density"] == 2500
    assert s["flux_mean_all_planes"] == pytest.approx(inflow, rel=0.02)
    ts, meta = read_table(out / "timeseries.csv")
    assert "kg/s" in meta["flux"]
    assert np.mean(ts["flux_z0.05"]) == pytest.approx(inflow, rel=0.02)
    # without a density: volume fluxes, never the mass column
    res = P.compute_profiles(str(dump), P.ProfileConfig(dt=1e-4, progress=False))
    assert res.meta["flux_unit"] == "m^3/s" and "mass_flux" not in res.profile
    for q in res.flux_mean.values():
        assert q == pytest.approx(inflow / RHO, rel=0.02)


def _layer_frames(n=4, pad=1e-4):
    """Beads on a 1 mm lattice, 4 layers on the floor y = 0 (top at 4 mm), the box padded by
    ``pad`` on every side as the chute's DEM box is."""
    from pp_synth import lattice
    pos = lattice([0, 0, 0], [SW, 4 * DP, 0.02], [DP, DP, DP])
    box = [[-pad, SW + pad], [-pad, 0.018 + pad], [-pad, 0.02 + pad]]
    vel = np.column_stack([np.zeros(len(pos)), np.zeros(len(pos)), np.full(len(pos), SU)])
    return [make_frame(pos, vel, DP / 2, k * 100, box=box) for k in range(n)]


def test_depth_is_measured_from_the_floor_not_the_box_padding(tmp_path):
    """The DEM box is the mesh box padded by 1e-4 m: the depth (and its cells) start at the
    floor --bed (default 0, the chute floor), not at the box's lower bound."""
    dump = tmp_path / "layer.dump"
    write_dump(dump, _layer_frames())
    cfg = dict(dt=1e-4, t_start=0.0, progress=False)
    res = P.compute_profiles(str(dump), P.ProfileConfig(**cfg))
    assert res.meta["bed"] == 0.0 and res.fields.grid.lo[1] == 0.0
    d = res.profile["depth"][np.isfinite(res.profile["depth"])]
    np.testing.assert_allclose(d, 4 * DP, rtol=1e-9)
    # every depth cell below the top is a full cell of the lattice: pi/6
    ac = res.profile["alpha_cells"][np.isfinite(res.profile["alpha_cells"])]
    np.testing.assert_allclose(ac, np.pi / 6, rtol=1e-9)
    # the former default, the box's lower bound, is 0.1 mm off
    old = P.compute_profiles(str(dump), P.ProfileConfig(bed=None, **cfg))
    np.testing.assert_allclose(old.profile["depth"][np.isfinite(old.profile["depth"])],
                               4 * DP + 1e-4, rtol=1e-9)
    given = P.compute_profiles(str(dump), P.ProfileConfig(bed=1e-3, **cfg)).profile["depth"]
    np.testing.assert_allclose(given[np.isfinite(given)], 3 * DP, rtol=1e-9)
    # the command: default 0, 'box'
    for args, h in (([], 4 * DP), (["--bed", "box"], 4.1e-3)):
        out = tmp_path / f"o{len(args)}{h}"
        assert P.main([str(dump), "--dt", "1e-4", "--t-start", "0", "--out", str(out),
                       "--quiet", *args]) == 0
        cols, _ = read_table(out / "profiles.csv")
        assert np.nanmean(cols["depth"]) == pytest.approx(h, rel=1e-7), args


def _header(path):
    return [ln[1:].split(":", 1) for ln in path.read_text().splitlines() if ln.startswith("#")]


def test_csv_headers_hold_plain_numbers_and_words(chute_dump, tmp_path):
    """No numpy reprs (np.float64(...)) in the '# key: value' lines: a value is JSON (a
    number, a list of numbers, null) or plain words."""
    out = tmp_path / "post"
    assert P.main([str(chute_dump), "--dt", str(DT), "--out", str(out), "--density", "2500",
                   "--ref-origin", "0.05", "--ref-length", "0.05", "--cg-width", "1",
                   "--quiet"]) == 0
    for f in ("profiles.csv", "timeseries.csv", "cg_profiles.csv"):
        meta = _header(out / f)
        assert meta, f
        for key, value in meta:
            v = value.strip()
            assert "np." not in v and "float64" not in v and "array(" not in v, (f, key, v)
            try:
                parsed = json.loads(v)
            except ValueError:
                assert not v.startswith("["), (f, key, v)
                continue
            flat = parsed if isinstance(parsed, list) else [parsed]
            assert all(x is None or isinstance(x, (int, float)) for x in flat), (f, key, v)
    _, meta = read_table(out / "profiles.csv")
    assert [type(x) for x in json.loads(meta["bin_spacing"])] == [float] * 3
    assert json.loads(meta["bin_spacing"]) == pytest.approx([2e-3, 1e-3, 2e-3])
    assert json.loads(meta["window"])[1] == pytest.approx(0.49)
    assert json.loads(meta["types"]) == [1] and float(meta["bed"]) == 0.0
    assert float(meta["contraction_start"]) == 0.05
    assert float(meta["contraction_end"]) == pytest.approx(0.1)


def test_only_the_flowing_beads_count(tmp_path):
    """Fixed wall particles (type 2, d_p/2, never moving; more of them than beads, and taller
    than the flow) change nothing: profiles, depth, flux and count are those of the beads."""
    yy, zz = np.meshgrid(np.arange(2.5e-4, 0.015, 5e-4), np.arange(2.5e-4, SL, 1e-3))
    walls = np.concatenate([np.column_stack([np.full(yy.size, x), yy.ravel(), zz.ravel()])
                            for x in (2.5e-4, SW - 2.5e-4)])
    assert len(walls) > SN
    box = [[0, SW], [0, 0.018], [0, SL]]
    mixed = _stream_dump(tmp_path, "mixed.dump", 20, walls=walls, box=box)
    beads = _stream_dump(tmp_path, "beads.dump", 20, box=box)
    cfg = dict(dt=1e-4, density=RHO, progress=False)
    a = P.compute_profiles(str(mixed), P.ProfileConfig(**cfg))
    b = P.compute_profiles(str(beads), P.ProfileConfig(**cfg))
    assert a.meta["dp"] == b.meta["dp"] == pytest.approx(DP)
    np.testing.assert_array_equal(a.series["count"], SN)
    for k in b.series:
        np.testing.assert_allclose(a.series[k], b.series[k], rtol=1e-12, err_msg=k)
    for k in ("alpha", "alpha_cells", "depth", "u", "q", "mass_flux", "Fr"):
        np.testing.assert_allclose(a.profile[k], b.profile[k], rtol=1e-12, err_msg=k)
    assert np.nanmax(a.profile["depth"]) < SH
    # all types: the walls would dominate (d_p from their radii, depth to their top)
    c = P.compute_profiles(str(mixed), P.ProfileConfig(types=None, **cfg))
    assert c.meta["dp"] == pytest.approx(DP / 2) and c.series["count"][0] == SN + len(walls)
    out = tmp_path / "post"
    assert P.main([str(mixed), "--dt", "1e-4", "--types", "1", "--out", str(out),
                   "--quiet"]) == 0
    ts, _ = read_table(out / "timeseries.csv")
    np.testing.assert_array_equal(ts["count"], SN)
    assert P.main([str(mixed), "--dt", "1e-4", "--types", "2", "--t-start", "0", "--out",
                   str(tmp_path / "walls"), "--quiet"]) == 0
    ts, _ = read_table(tmp_path / "walls" / "timeseries.csv")
    np.testing.assert_array_equal(ts["count"], len(walls))


def test_progress_bar_over_the_dump_files(tmp_path, capsys):
    """One dump file per frame, as the cases write them: each pass shows a bar with the
    number of files as its total and ends at it (stderr, a line per pass when not a tty)."""
    for fr in chute_frames():
        write_dump(tmp_path / f"dump.{fr.timestep}.liggghts", [fr], precision=8)
    assert P.main([str(tmp_path / "dump.*.liggghts"), "--dt", str(DT), "--out",
                   str(tmp_path / "post")]) == 0
    err = capsys.readouterr().err
    for label in ("pass 1 (series)", "pass 2 (averages)"):
        last = [ln for ln in err.splitlines() if ln.startswith(f"[profiles] {label} [")][-1]
        assert f"{NFRAMES}/{NFRAMES} 100 %" in last and "ETA 0:00:00" in last, err
