"""Particle dumps -> an animated GIF (or MP4): particles coloured by speed, walls drawn, time stamped.

``python -m cfddem.animate --case DIR`` renders the case's LIGGGHTS dumps
(``dem/out/dump*.liggghts``, read by :mod:`cfddem.dump`) to ``post/particles.gif``: one image
per selected dump, the particles projected on a plane (``--view``), each a disc of its own
radius coloured by its speed |v| [m/s] on one colour scale for the whole film (0 to the largest
speed rendered, or ``--vmax``), the simulated time t = step x DEM time step (``dem/timeStep``
of ``constant/couplingProperties``, or ``--dt``) stamped on each frame, axes in metres.

* **Walls**: for a chute case (``dem/mesh/geometry.json`` with width, length and the
  contraction) the channel's outline in the top view (side walls and contraction solid, inlet
  and outlet dashed); for a constriction (bridging) the conduit's section from
  :mod:`cfddem.meshes.constriction`, inlet, outlet and the opening (the throat's top) dashed; in
  other views, and for a case without geometry, the extent of the geometry or the dump's box.
* **Views**: ``top`` (the plane of the geometry's floor plan: z-x for the chute, x-y for the
  conduit; without geometry the box's two largest extents), ``side`` (the chute's z-y, the
  conduit's z-y; the box's largest and smallest extents) or two axis letters, horizontal first
  (``zx``, ``xy``, ``zy``, ...). The particles nearest the viewer are drawn last.
* **Particles**: the flowing beads only, atom type 1 by default (``--types``); the fixed
  type-2 wall particles in grey with ``--wall-particles``.
* **Frames**: every ``--stride``-th dump, then at most ``--max-frames`` of them evenly spaced
  (first and last kept), so a long run renders in seconds.
* **Output**: the format follows ``--out``'s extension: ``.gif`` through Pillow (in the
  venv; the figure drawn once, the particles over it per frame), ``.mp4`` through matplotlib's
  FFMpegWriter, which needs ``ffmpeg`` on PATH (Debian: ``apt-get install ffmpeg``);
  ``--format auto`` writes the MP4 when ffmpeg is there, else the GIF (the scenes' Allruns do);
  ``.png`` is one still, the last frame of the newest dump (the chute paper's Fig. 2).

Bad input (no dump, an unknown view, a missing writer, no time step) stops with a message
naming the path or option, exit status 2.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .dump import DumpFormatError, Frame, expand_paths, iter_dump

DUMPS = "dem/out/dump*.liggghts*"
OUT = "post/particles.gif"
AXES = "xyz"


class AnimateError(ValueError):
    """Bad input; the message names the path or option (exit status 2)."""


@dataclass
class Walls:
    """What is known of the walls: the extent per axis and, in the floor plan, polylines.

    ``plan``: the (horizontal, vertical) axes of the geometry's section, or None (box only);
    ``solid``/``open``: polylines as {axis: coordinates} (walls; inlet and outlet).
    """

    extent: dict[str, tuple[float, float]]
    plan: str | None = None
    solid: list[dict[str, np.ndarray]] = field(default_factory=list)
    open: list[dict[str, np.ndarray]] = field(default_factory=list)
    source: str = "box"


def chute_walls(par: dict) -> Walls:
    """The chute's outline (x = 0 on the centreline, z along the stream, floor y = 0)."""
    length, width, lc = float(par["length"]), float(par["width"]), float(par["contraction_length"])
    z0 = par.get("contraction_start")
    z0 = length - lc if z0 is None else float(z0)
    z1 = min(length, z0 + lc)
    bc = float(par["exit_ratio"]) * width
    if par.get("exit") == "wedges":           # back at full width past the wedges' back faces
        z = np.array([0.0, z0, z1, z1, length])
        b = 0.5 * np.array([width, width, bc, width, width])
    else:
        z = np.array([0.0, z0, z1, length])
        b = 0.5 * np.array([width, width, bc, bc])
    height = par.get("height")
    walls = Walls({"x": (-0.5 * width, 0.5 * width), "z": (0.0, length),
                   "y": (0.0, float(height) if height else float("nan"))}, "zx", source="chute")
    walls.solid = [{"z": z, "x": -b}, {"z": z, "x": b}]
    walls.open = [{"z": np.zeros(2), "x": np.array([-b[0], b[0]])},
                  {"z": np.full(2, length), "x": np.array([-b[-1], b[-1]])}]
    return walls


def constriction_walls(par: dict) -> Walls:
    """The conduit's section from :class:`cfddem.meshes.constriction.Constriction` (its own prism)."""
    from cfddem.meshes.constriction import Constriction

    prism = Constriction(**par).prism()
    u, v, w = prism.axes
    pts = prism.points
    walls = Walls({u: (float(pts[:, 0].min()), float(pts[:, 0].max())),
                   v: (float(pts[:, 1].min()), float(pts[:, 1].max())),
                   w: (float(prism.levels[0]), float(prism.levels[-1]))}, u + v,
                  source="constriction")
    for edge, name in prism.edge_groups.items():
        a, b = sorted(edge)
        line = {u: pts[[a, b], 0], v: pts[[a, b], 1]}
        (walls.open if name in ("inlet", "outlet") else walls.solid).append(line)
    # the opening: the top of the throat, where discharge is counted and an arch forms
    c = Constriction(**par)
    walls.open.append({u: np.array([-0.5 * c.opening, 0.5 * c.opening]),
                       v: np.full(2, float(c.downstream_length))})
    return walls


def box_walls(box: np.ndarray) -> Walls:
    return Walls({a: (float(box[i, 0]), float(box[i, 1])) for i, a in enumerate(AXES)})


def case_walls(case: Path, box: np.ndarray | None) -> Walls | None:
    """The walls of ``dem/mesh/geometry.json`` when it describes a chute or a constriction,
    else the dump's box (None without either)."""
    path = case / "dem/mesh/geometry.json"
    if path.is_file():
        try:
            par = json.loads(path.read_text())["parameters"]
            if {"length", "width", "contraction_length", "exit_ratio"} <= par.keys():
                return chute_walls(par)
            if {"opening", "taper_angle"} <= par.keys():
                return constriction_walls(par)
        except (ValueError, KeyError, TypeError, ImportError) as exc:
            # a partial or older geometry file: the box still shows where the particles live
            warnings.warn(f"{path}: walls not drawn ({exc}); drawing the box", stacklevel=2)
    return None if box is None else box_walls(box)


def resolve_view(view: str, walls: Walls | None) -> str:
    """``top``/``side``/``auto`` or two axis letters -> (horizontal, vertical) axis letters."""
    v = view.strip().lower()
    if len(v) == 2 and set(v) <= set(AXES) and v[0] != v[1]:
        return v
    if v not in ("auto", "top", "side"):
        raise AnimateError(f"--view {view!r}: unknown projection; use top, side or two of x, "
                           "y, z, horizontal first (e.g. zx)")
    if walls is None:
        return "zx" if v in ("auto", "top") else "zy"
    if walls.plan and v in ("auto", "top"):
        return walls.plan
    if walls.plan:               # side: the plan's longer axis stays, the other is replaced
        h, vv = walls.plan
        third = next(a for a in AXES if a not in walls.plan)
        span = {a: np.ptp(walls.extent[a]) for a in walls.plan}
        return third + vv if span[h] < span[vv] else h + third
    span = sorted(AXES, key=lambda a: -np.ptp(walls.extent[a]))
    return span[0] + (span[1] if v in ("auto", "top") else span[2])


def select_dumps(files: list[str], stride: int, max_frames: int) -> tuple[list[str], set | None]:
    """The files (one frame each: dump.<step>) or, for one file of many frames, the steps to
    render: every ``stride``-th, then at most ``max_frames`` evenly spaced."""
    def pick(n: int) -> np.ndarray:
        idx = np.arange(0, n, stride)
        if idx[-1] != n - 1 and n - 1 - idx[-1] >= stride / 2:
            idx = np.append(idx, n - 1)       # the last frame: where the run ended
        if len(idx) > max_frames:
            idx = idx[np.unique(np.rint(np.linspace(0, len(idx) - 1, max_frames)).astype(int))]
        return idx

    if len(files) > 1:
        return [files[i] for i in pick(len(files))], None
    steps: list[int] = []                     # headers only: the bodies are skipped unparsed
    for _ in iter_dump(files, select=lambda k: steps.append(k)):   # None: skip
        pass
    if not steps:
        raise AnimateError(f"{files[0]}: no complete frame")
    return files, {steps[i] for i in pick(len(steps))}


@dataclass
class Result:
    out: Path
    frames: int
    steps: list[int]
    times: list[float]
    view: str
    vmin: float
    vmax: float
    speed_max: float
    walls: str
    particles: int


def _speed(fr: Frame) -> np.ndarray:
    if not all(c in fr for c in ("vx", "vy", "vz")):
        raise AnimateError(f"{fr.source}: no velocity columns vx vy vz (columns: "
                           f"{' '.join(fr.columns)}): cannot colour by speed")
    return np.sqrt(fr["vx"] ** 2 + fr["vy"] ** 2 + fr["vz"] ** 2)


def _stamp(t: float, n: int) -> str:
    return f"t = {t:.4f} s, {n} particles"


class _GifWriter:
    """GIF frames from one drawing of the static figure: per frame only the moving artists are
    drawn over its copy (blitting), then mapped onto the first frame's palette (the colour bar
    holds every colour of the scale), so the colours are the same in every frame. Redrawing
    the axes for each frame, as matplotlib's writers do, takes ~4 times as long."""

    def __init__(self, fps: float):
        self.fps = fps
        self.moving: list = []

    @contextlib.contextmanager
    def saving(self, fig, path: str, dpi: float):
        for a in self.moving:
            a.set_animated(True)
        fig.canvas.draw()
        self._fig, self._bg, self._images = fig, fig.canvas.copy_from_bbox(fig.bbox), []
        yield self
        first, *rest = self._images
        first.save(path, save_all=True, append_images=rest, loop=0,
                   duration=round(1000.0 / self.fps), optimize=False)

    def grab_frame(self) -> None:
        from PIL import Image

        canvas = self._fig.canvas
        canvas.restore_region(self._bg)
        for a in self.moving:
            self._fig.draw_artist(a)
        im = Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw",
                              "RGBA", 0, 1).convert("RGB")
        if self._images:
            im = im.quantize(palette=self._images[0], dither=Image.Dither.NONE)
        else:
            im = im.quantize(256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
        self._images.append(im)


class _StillWriter:
    """A PNG of one frame (the paper's Fig. 2: the flow at one instant, from the top)."""

    @contextlib.contextmanager
    def saving(self, fig, path: str, dpi: float):
        self._fig, self._path, self._dpi = fig, path, dpi
        yield self

    def grab_frame(self) -> None:
        self._fig.savefig(self._path, dpi=self._dpi)


def _writer(out: Path, fps: float):
    from matplotlib import animation

    ext = out.suffix.lower()
    if ext == ".png":
        return _StillWriter()
    if ext == ".gif":
        try:
            import PIL  # noqa: F401
        except ImportError:
            raise AnimateError(f"--out {out}: a GIF needs Pillow (not installed); write an .mp4 "
                               "(needs ffmpeg)") from None
        return _GifWriter(fps)
    if ext == ".mp4":
        if not animation.writers.is_available("ffmpeg"):
            raise AnimateError(f"--out {out}: an MP4 needs ffmpeg on PATH (Debian: apt-get "
                               "install ffmpeg); or write a .gif (Pillow)")
        return animation.FFMpegWriter(fps=fps, codec="h264", extra_args=["-pix_fmt", "yuv420p"])
    raise AnimateError(f"--out {out}: unknown format {ext or '(no extension)'}; use .gif, .mp4 "
                       "or .png (one frame)")


def output_format(name: str) -> str:
    """``gif``, ``mp4``, or ``auto``: an MP4 when ffmpeg is on PATH (matplotlib finds it), else a
    GIF (Pillow, in the venv)."""
    if name == "auto":
        from matplotlib import animation

        return "mp4" if animation.writers.is_available("ffmpeg") else "gif"
    if name not in ("gif", "mp4"):
        raise AnimateError(f"--format {name!r}: use auto, gif or mp4")
    return name


def render(case: str | Path = ".", dumps: str = DUMPS, out: str | Path | None = None,
           dt: float | None = None, view: str = "auto", types: tuple[int, ...] | None = (1,),
           wall_particles: bool = False, stride: int = 1, max_frames: int = 60,
           fps: float = 10.0, vmax: float | None = None, dpi: int = 100,
           title: str | None = None) -> Result:
    """Render the dumps; returns what was written. Paths relative to ``case``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    case = Path(case)
    out = case / (out if out is not None else OUT)
    if stride < 1 or max_frames < 1:
        raise AnimateError(f"--stride {stride} / --max-frames {max_frames}: must be >= 1")
    resolve_view(view, None)                # before reading: bad options fail fast
    writer = _writer(out, fps)
    pattern = str(case / dumps)
    files = [f for f in expand_paths(pattern) if Path(f).is_file()]
    if not files:
        raise AnimateError(f"no particle dumps match {pattern}")
    if dt is None:
        from .particlevtk import case_time_step
        try:
            dt = case_time_step(case)
        except (OSError, ValueError) as exc:
            raise AnimateError(str(exc)) from None
    still = isinstance(writer, _StillWriter)
    if still:                               # one frame: the last of the newest dump
        files = files[-1:]                  # (expand_paths sorts them by step)
    files, steps = select_dumps(files, stride, max_frames)

    # one pass; each frame reduced to what is drawn (float32), so the dumps are read once
    frames: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = []
    fixed = None
    box = None
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*truncated.*")   # a run still writing
        for fr in iter_dump(files, select=None if steps is None else steps.__contains__):
            if box is None:
                box = fr.box
            flow = fr.of_types(types)       # (a dump without radii: 1 mm discs)
            frames.append((fr.timestep, flow.positions().astype(np.float32),
                           flow.radius(1e-3).astype(np.float32),
                           _speed(flow).astype(np.float32)))
            if wall_particles and fixed is None and "type" in fr:
                w = fr.subset(np.rint(fr["type"]) == 2)   # fixed: one frame's positions serve
                fixed = (w.positions(), w.radius(1e-3))
    if not frames:
        raise AnimateError(f"no complete frame in {pattern}")
    if still:
        frames = frames[-1:]
    walls = case_walls(case, box)
    hv = resolve_view(view, walls)
    ih, iv = AXES.index(hv[0]), AXES.index(hv[1])
    idep = 3 - ih - iv
    # the axis toward the viewer is h x v: its sign orders the drawing (nearest last)
    sign = 1.0 if (iv - ih) % 3 == 1 else -1.0
    speed_max = max((float(s.max()) for *_, s in frames if s.size), default=0.0)
    top = vmax if vmax is not None else (speed_max if speed_max > 0 else 1.0)

    if walls is not None and all(np.isfinite(walls.extent[a]).all() for a in hv):
        lim = [walls.extent[a] for a in hv]
    else:
        allp = np.vstack([p for _, p, *_ in frames if len(p)] or [np.zeros((1, 3))])
        lim = [(float(allp[:, i].min()), float(allp[:, i].max())) for i in (ih, iv)]
    span = [max(hi - lo, 1e-6) for lo, hi in lim]
    pad = 0.03 * max(span)
    xlim = (lim[0][0] - pad, lim[0][1] + pad)
    ylim = (lim[1][0] - pad, lim[1][1] + pad)
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
    # the axes' box at the data's aspect, at most 7 x 7.5 in, plus room for labels and bar
    ax_w = 7.0
    ax_h = ax_w * aspect
    if ax_h > 7.5:
        ax_w, ax_h = 7.5 / aspect, 7.5
    width_in = max(ax_w + 2.0, 5.0)
    height_in = max(ax_h + 1.5, 2.6)
    # even pixel counts: what H.264 in yuv420p needs (a GIF does not mind)
    width_in, height_in = (2 * round(v * dpi / 2) / dpi for v in (width_in, height_in))
    fig, ax = plt.subplots(figsize=(width_in, height_in), dpi=dpi, layout="constrained")
    ax.set_xlim(xlim)
    ax.set_ylim(ylim)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(f"{hv[0]} [m]")
    ax.set_ylabel(f"{hv[1]} [m]")
    name = title if title is not None else case.resolve().name
    ax.set_title(f"{name}: view {hv[0]}-{hv[1]}, types "
                 f"{'all' if types is None else ','.join(map(str, types))}", loc="left", pad=16,
                 fontsize=10)
    overlay = []                  # the walls, drawn over the particles
    if walls is not None:
        drawn = False
        if walls.plan and set(hv) == set(walls.plan):
            for lines, style in ((walls.solid, dict(color="k", lw=1.5)),
                                 (walls.open, dict(color="0.4", lw=1.0, ls="--"))):
                for ln in lines:
                    overlay += ax.plot(ln[hv[0]], ln[hv[1]], **style, zorder=3)
            drawn = bool(walls.solid)
        if not drawn and all(np.isfinite(walls.extent[a]).all() for a in hv):
            (h0, h1), (v0, v1) = walls.extent[hv[0]], walls.extent[hv[1]]
            overlay += ax.plot([h0, h1, h1, h0, h0], [v0, v0, v1, v1, v0], color="k", lw=1.2,
                               zorder=3)
    if fixed is not None and len(fixed[0]):
        fw = ax.scatter(fixed[0][:, ih], fixed[0][:, iv], s=1, c="0.6", lw=0, zorder=1)
    else:
        fw = None
    # a GIF has 256 colours in all: a stepped scale of 32 reads back exactly, a smooth one bands
    cmap = plt.get_cmap("viridis", 32 if out.suffix.lower() == ".gif" else 256)
    sc = ax.scatter(np.zeros(0), np.zeros(0), c=np.zeros(0), s=1, cmap=cmap, vmin=0.0,
                    vmax=top, lw=0, zorder=2)
    # the colour bar beside the axes, as tall as they are (equal aspect leaves them short)
    cb = fig.colorbar(sc, cax=ax.inset_axes([1.02, 0.0, 0.02, 1.0]))
    cb.set_label("speed |v| [m/s]")
    # above the axes, under the title: not over the particles or walls
    stamp = ax.text(0.0, 1.01, _stamp(frames[0][0] * dt, len(frames[0][1])),
                    transform=ax.transAxes, ha="left", va="bottom", fontfamily="monospace",
                    fontsize=9)
    fig.canvas.draw()
    fig.set_layout_engine("none")     # frozen: the stamp's text must not move the axes
    # disc diameters in points from the data scale (scatter sizes are points squared)
    p0, p1 = ax.transData.transform([(xlim[0], ylim[0]), (xlim[0] + 1.0, ylim[0])])
    pts_per_m = (p1[0] - p0[0]) * 72.0 / dpi

    def size(r: np.ndarray) -> np.ndarray:
        return np.maximum(2.0 * r * pts_per_m, 0.8) ** 2

    if fw is not None:
        fw.set_sizes(size(fixed[1]))
    out.parent.mkdir(parents=True, exist_ok=True)
    times = []
    if isinstance(writer, _GifWriter):
        writer.moving = [sc, *overlay, stamp]
    with writer.saving(fig, str(out), dpi):
        for step, pos, rad, spd in frames:
            order = np.argsort(sign * pos[:, idep], kind="stable")
            sc.set_offsets(np.column_stack([pos[order, ih], pos[order, iv]]))
            sc.set_array(spd[order])
            sc.set_sizes(size(rad[order]))
            t = step * dt
            times.append(float(f"{t:.12g}"))
            stamp.set_text(_stamp(t, len(pos)))
            writer.grab_frame()
    plt.close(fig)
    return Result(out, len(frames), [f[0] for f in frames], times, hv, 0.0, float(top),
                  speed_max, walls.source if walls else "none",
                  max((len(f[1]) for f in frames), default=0))


def main(argv: list[str] | None = None) -> int:
    from .profiles import _types_arg

    p = argparse.ArgumentParser(prog="python -m cfddem.animate", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--case", type=Path, default=Path("."), help="case folder (default .)")
    p.add_argument("--dumps", default=DUMPS, help=f"dump files, a glob in the case (default "
                   f"{DUMPS})")
    p.add_argument("-o", "--out", default=OUT, help=f"output in the case, .gif or .mp4 "
                   f"(default {OUT})")
    p.add_argument("--format", help="auto (an MP4 when ffmpeg is on PATH, else a GIF), gif or "
                   "mp4: replaces --out's extension (default: --out's own)")
    p.add_argument("--dt", type=float, help="DEM time step [s] (default: dem/timeStep of "
                   "constant/couplingProperties)")
    p.add_argument("--view", default="auto", help="top, side, auto (= top) or two axis letters, "
                   "horizontal first (zx, xy, zy, ...)")
    p.add_argument("--types", type=_types_arg, default=(1,), help="atom types drawn coloured "
                   "(default 1, the flowing beads; 'all')")
    p.add_argument("--wall-particles", action="store_true", help="draw the fixed type-2 wall "
                   "particles in grey")
    p.add_argument("--stride", type=int, default=1, help="every N-th dump (default 1)")
    p.add_argument("--max-frames", type=int, default=60, help="at most this many frames, "
                   "evenly spaced (default 60)")
    p.add_argument("--fps", type=float, default=10.0, help="frames per second (default 10)")
    p.add_argument("--vmax", type=float, help="top of the speed scale [m/s] (default: the "
                   "largest speed rendered)")
    p.add_argument("--dpi", type=int, default=100, help="dots per inch (default 100; 9 in wide)")
    p.add_argument("--title", help="title (default: the case folder's name)")
    a = p.parse_args(argv)
    if not a.case.is_dir():
        p.error(f"--case {a.case}: no such folder")
    try:
        if a.format is not None:
            a.out = str(Path(a.out).with_suffix("." + output_format(a.format)))
        r = render(a.case, a.dumps, a.out, a.dt, a.view, a.types, a.wall_particles, a.stride,
                   a.max_frames, a.fps, a.vmax, a.dpi, a.title)
    except (AnimateError, DumpFormatError, FileNotFoundError) as exc:
        print(f"animate: {exc}", file=sys.stderr)
        return 2
    print(f"animate: {r.out} ({r.frames} frame(s), t = {r.times[0]:.6g} .. {r.times[-1]:.6g} s, "
          f"view {r.view}, walls: {r.walls}, speed 0 .. {r.vmax:.3g} m/s, up to {r.particles} "
          f"particles, {r.out.stat().st_size / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
