"""cfddem.animate on synthetic dumps: a GIF with the selected number of frames, the colour
scale over the speeds of the beads drawn (type 1, not the walls), the chute's outline, the view
options, and bad input stopping with exit status 2 and the path or option named."""
from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from PIL import Image

from cfddem import animate
from cfddem.dump import Frame, write_dump

COLS = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "radius"]
DT, EVERY, LENGTH, WIDTH = 1e-4, 100, 0.1, 0.03
COUPLING = """FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
mode dry;
dem { timeStep 1e-04; variables { rhop 2500; dp 0.001; } }
"""


def _frame(k: int, rng, n: int = 200, n_walls: int = 50) -> Frame:
    """Beads in the chute's box moving along z; frame k's fastest bead is at 0.1 (k + 1) m/s;
    fixed type-2 wall particles much faster (never drawn coloured: the scale must ignore them)."""
    pos = rng.random((n, 3)) * [WIDTH * 0.8, 0.005, LENGTH] - [WIDTH * 0.4, 0, 0]
    v = np.zeros((n, 3))
    v[:, 2] = rng.random(n) * 0.1 * (k + 1)
    v[0, 2] = 0.1 * (k + 1)
    beads = np.column_stack([np.arange(1, n + 1), np.ones(n), pos, v, np.full(n, 5e-4)])
    w = np.column_stack([n + 1 + np.arange(n_walls), np.full(n_walls, 2),
                         rng.random((n_walls, 3)) * [WIDTH, 0.001, LENGTH],
                         np.full((n_walls, 3), 50.0), np.full(n_walls, 2.5e-4)])
    box = np.array([[-WIDTH / 2, WIDTH / 2], [0, 0.01], [0, LENGTH]])
    return Frame(k * EVERY, list(COLS), np.vstack([beads, w]), box, None, "synthetic")


def _case(tmp_path, nframes: int, geometry: bool = True, coupling: bool = True):
    (tmp_path / "dem/out").mkdir(parents=True)
    if geometry:
        (tmp_path / "dem/mesh").mkdir()
        par = {"length": LENGTH, "width": WIDTH, "contraction_length": 0.04,
               "contraction_start": None, "exit_ratio": 0.4, "height": 0.01}
        (tmp_path / "dem/mesh/geometry.json").write_text(json.dumps({"parameters": par}))
    if coupling:
        (tmp_path / "constant").mkdir()
        (tmp_path / "constant/couplingProperties").write_text(COUPLING)
    rng = np.random.default_rng(1)
    for k in range(nframes):
        write_dump(tmp_path / f"dem/out/dump.{k * EVERY}.liggghts", [_frame(k, rng)])
    return tmp_path


def _gif_frames(path) -> int:
    with Image.open(path) as im:
        assert im.format == "GIF"
        return im.n_frames


def test_gif_frames_times_and_colour_scale(tmp_path, capsys):
    case = _case(tmp_path, 12)
    assert animate.main(["--case", str(case), "--max-frames", "5"]) == 0
    out = case / "post/particles.gif"
    assert _gif_frames(out) == 5
    assert "5 frame(s)" in capsys.readouterr().out
    r = animate.render(case, out="post/a.gif", max_frames=5)
    # evenly spaced over the run, the first and the last dump kept; t = step x dem/timeStep
    assert r.steps[0] == 0 and r.steps[-1] == 11 * EVERY and len(r.steps) == 5
    assert r.times == pytest.approx([s * DT for s in r.steps])
    # the scale covers the beads' speeds (the last frame's 1.2 m/s), not the walls' 50 m/s
    assert r.vmin == 0.0 and r.vmax == pytest.approx(1.2, rel=1e-5)
    assert r.view == "zx" and r.walls == "chute" and r.particles == 200
    # in the film: the top colour of the scale (the bar holds it in every frame) marks, left of
    # the bar, the 1.2 m/s bead of the last frame and nothing in the first (at most 0.1 m/s)
    import matplotlib
    top = np.round(255 * np.array(matplotlib.colormaps["viridis"].resampled(32)(1.0)[:3]))
    with Image.open(r.out) as im:
        def top_pixels(k: int) -> int:
            im.seek(k)
            rgb = np.asarray(im.convert("RGB"), float)
            plot = rgb[:, : int(0.85 * rgb.shape[1])]
            return int((np.abs(plot - top).max(axis=2) <= 2).sum())
        assert top_pixels(0) == 0 and top_pixels(4) > 20


def test_png_is_the_last_frame(tmp_path, capsys):
    """A .png is one still (the paper's Fig. 2): the newest dump's frame, with its time."""
    case = _case(tmp_path, 12)
    assert animate.main(["--case", str(case), "-o", "post/fig2.png"]) == 0
    assert "1 frame(s)" in capsys.readouterr().out
    r = animate.render(case, out="post/still.png")
    assert r.steps == [11 * EVERY] and r.times == pytest.approx([11 * EVERY * DT])
    with Image.open(r.out) as im:
        assert im.format == "PNG" and im.size[0] > 300
        # the last frame's 1.2 m/s bead is drawn in the top colour of the (256-step) scale
        import matplotlib
        top = np.round(255 * np.array(matplotlib.colormaps["viridis"](1.0)[:3]))
        rgb = np.asarray(im.convert("RGB"), float)[:, : int(0.85 * im.size[0])]
        assert int((np.abs(rgb - top).max(axis=2) <= 3).sum()) > 20


def test_stride_and_wall_particles(tmp_path):
    case = _case(tmp_path, 12)
    r = animate.render(case, out="post/s.gif", stride=4, wall_particles=True, view="side")
    assert r.steps == [0, 400, 800, 1100] and _gif_frames(r.out) == 4
    assert r.view == "zy"
    # every type: the walls' 50 sqrt(3) m/s sets the scale
    assert animate.render(case, out="post/all.gif", types=None, max_frames=2).vmax == \
        pytest.approx(50.0 * np.sqrt(3), rel=1e-5)


def test_one_file_of_many_frames_and_box_walls(tmp_path):
    (tmp_path / "dem/out").mkdir(parents=True)
    rng = np.random.default_rng(2)
    write_dump(tmp_path / "dem/out/dump.all.liggghts", [_frame(k, rng) for k in range(7)])
    r = animate.render(tmp_path, dt=2e-4, max_frames=3, vmax=2.0)
    assert r.steps == [0, 300, 600] and r.times == pytest.approx([0, 0.06, 0.12])
    assert r.walls == "box" and r.view == "zx" and r.vmax == 2.0
    assert _gif_frames(r.out) == 3


def test_chute_outline():
    w = animate.chute_walls({"length": 0.32, "width": 0.06, "contraction_length": 0.204,
                             "contraction_start": None, "exit_ratio": 0.417})
    left = w.solid[0]
    assert list(left["z"]) == pytest.approx([0, 0.116, 0.32, 0.32])
    assert list(left["x"]) == pytest.approx([-0.03, -0.03, -0.01251, -0.01251])


def test_chute_outline_with_wedges():
    """exit wedges: the outline steps back out to b_0/2 at the wedges' blunt ends."""
    w = animate.chute_walls({"length": 0.32, "width": 0.06, "contraction_length": 0.204,
                             "contraction_start": 0.07, "exit_ratio": 0.417, "exit": "wedges"})
    right = w.solid[1]
    assert list(right["z"]) == pytest.approx([0, 0.07, 0.274, 0.274, 0.32])
    assert list(right["x"]) == pytest.approx([0.03, 0.03, 0.01251, 0.03, 0.03])
    assert list(w.open[1]["x"]) == pytest.approx([-0.03, 0.03])      # the outlet: b_0 wide


def test_constriction_walls():
    pytest.importorskip("cfddem.meshes.constriction")
    w = animate.constriction_walls(dict(dimension=2, d_p=4e-3, width=0.06, opening=0.016,
                                        upstream_length=0.06, downstream_length=0.02,
                                        taper_angle=45.0))
    assert w.plan == "xy" and w.extent["x"] == pytest.approx((-0.03, 0.03))
    assert len(w.open) == 3 and len(w.solid) == 6
    opening = w.open[2]                 # dashed across the throat's top (where arches form)
    assert opening["x"] == pytest.approx([-0.008, 0.008])
    assert opening["y"] == pytest.approx([0.02, 0.02])
    assert animate.resolve_view("side", w) == "zy"


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg not on PATH")
def test_mp4(tmp_path):
    import subprocess
    case = _case(tmp_path, 6)
    r = animate.render(case, out="post/p.mp4")
    probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                            "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0",
                            str(r.out)], capture_output=True, text=True, check=True)
    assert int(probe.stdout.strip()) == 6


def test_format_auto(tmp_path, capsys, monkeypatch):
    """--format replaces --out's extension; auto is an MP4 exactly when ffmpeg is there."""
    from matplotlib import animation
    case = _case(tmp_path, 3)
    assert animate.output_format("auto") == ("mp4" if shutil.which("ffmpeg") else "gif")
    monkeypatch.setattr(animation.writers, "is_available", lambda name: False)
    assert animate.main(["--case", str(case), "-o", "post/film.mp4", "--format", "auto"]) == 0
    assert (case / "post/film.gif").exists() and not (case / "post/film.mp4").exists()
    assert "post/film.gif (3 frame(s)" in capsys.readouterr().out
    assert animate.main(["--case", str(case), "--format", "avi"]) == 2
    assert "--format 'avi'" in capsys.readouterr().err


def test_bad_input(tmp_path, capsys, monkeypatch):
    empty = _case(tmp_path / "empty", 0)
    assert animate.main(["--case", str(empty)]) == 2
    assert "no particle dumps match" in capsys.readouterr().err
    case = _case(tmp_path / "ok", 3)
    assert animate.main(["--case", str(case), "--view", "diagonal"]) == 2
    assert "--view 'diagonal'" in capsys.readouterr().err
    assert animate.main(["--case", str(case), "-o", "film.avi"]) == 2
    assert "film.avi" in capsys.readouterr().err
    nodt = _case(tmp_path / "nodt", 3, coupling=False)
    assert animate.main(["--case", str(nodt)]) == 2
    assert "--dt" in capsys.readouterr().err
    # without ffmpeg an MP4 is refused before anything is read, naming what to install
    from matplotlib import animation
    monkeypatch.setattr(animation.writers, "is_available", lambda name: False)
    assert animate.main(["--case", str(case), "-o", "p.mp4"]) == 2
    assert "ffmpeg" in capsys.readouterr().err
    assert not (case / "p.mp4").exists()
    with pytest.raises(SystemExit) as e:
        animate.main(["--case", str(tmp_path / "nowhere")])
    assert e.value.code == 2


@pytest.mark.parametrize("preset, films", [("small", True), ("test", False)])
def test_chute_hook(tmp_path, preset, films):
    """chuteAnimate (cases/chuteShared/chuteFunctions, after chutePost in every chute Allrun):
    the film on the small preset only, at most 40 frames; the tests' own presets get none."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    case = _case(tmp_path / "chuteDry", 45)
    (case / "dem/inflow.json").write_text(json.dumps({"preset": preset}))
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    r = subprocess.run(["bash", "-c", f'. "{root}/cases/chuteShared/chuteFunctions" && '
                        f'cd "{case}" && chuteAnimate'], capture_output=True, text=True,
                       env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    fmt = "mp4" if shutil.which("ffmpeg") else "gif"       # --format auto
    film = case / f"post/particles.{fmt}"
    assert film.exists() == films
    assert not (case / f"post/particles.{'gif' if fmt == 'mp4' else 'mp4'}").exists()
    if films:
        assert "40 frame(s)" in r.stdout
        if fmt == "gif":
            assert _gif_frames(film) == 40
