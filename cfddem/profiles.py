"""Particle dumps -> the chute paper's averaged profiles (eq. 3), Froude numbers, CSV and PNG.

Two streaming passes over the dumps (memory: one frame):

1. time series of the particle count and of the solid mass flux through a few planes across
   the stream (slab estimate, :func:`cfddem.steady.slab_flux`), from which the steady state is
   detected (:mod:`cfddem.steady`), unless ``--t-start`` is given (then one pass suffices);
2. eq. (3) averaging (:mod:`cfddem.averaging`) over the window ``[max(t_s, t_end - tau), t_end]``
   and, optionally, Gaussian coarse graining for each ``--cg-width`` (:mod:`cfddem.coarse`).

Outputs in ``--out``: ``profiles.csv`` (cross-sectional alpha, depth, velocities, flux, Fr along
the stream axis), ``timeseries.csv``, ``fields.npz`` (the 3-D binned fields), ``fig3.png``
(alpha and depth), ``fig5.png`` (alpha, depth, u, Fr), ``timeseries.png``, and with
``--cg-width``: ``cg_profiles.csv`` and ``cg_vs_bin.csv`` (difference from binning: L1, L2, max
over the stream positions at least ``3 w`` from the grid's ends, where the kernel is whole).

What counts (the chute's conventions):

* **particles**: only the flowing beads, LIGGGHTS atom type 1 by default (``--types``; the
  contraction walls may be built of fixed type-2 particles); a dump without a ``type`` column
  counts every particle;
* **solid mass flux**: ``rho_p V_p v`` with ``V_p`` from the radius column and the particle
  density ``--density``; the dump's ``mass`` column is never used (under LIGGGHTS' added mass it
  is the apparent mass, 2.31e-6 against 1.31e-6 kg for a 1 mm glass bead). Without
  ``--density`` the flux series are volume fluxes [m^3/s];
* **depth** is measured from the floor ``--bed`` (default 0, the chute floor y = 0; ``box``: the
  box's lower bound, which for the chute is the mesh box padded by 1e-4 m), and the depth cells
  start there.

Example (the paper preset; coordinates chute-aligned, z streamwise, y normal to the bed)::

    python -m cfddem.profiles cases/chuteDry/dem/out/dump*.liggghts --dt 2.5e-5 \
        --angle 19 --density 2500 --bed 0 --out cases/chuteDry/post --cg-width 0.5 1 2
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .averaging import BinAverager, BinFields, cross_section
from .closures import G
from .coarse import CGProfile
from .compare import error_norms
from .dump import Frame, expand_paths, iter_frames
from .grid import Axes, Grid
from .plots import Figure, contraction_marks, profiles_figure, series_figure
from .progressbar import ProgressBar
from .steady import SteadyResult, detect_many, slab_flux
from .tables import write_json, write_table


@dataclass
class ProfileConfig:
    """Settings of :func:`compute_profiles` (defaults: the chute paper)."""

    dt: float
    dp: float | None = None                  # particle diameter (default: from the radii)
    axes: Axes = Axes()
    bounds: tuple[tuple[float, float], ...] | None = None   # ((lo, hi),)*3; default: dump box
    bin_factor: float = 2.0                  # Delta x = Delta z = bin_factor * dp
    depth_spacing: float = 1e-3              # Delta y
    bed: float | None = 0.0                  # floor on the depth axis (chute: y = 0); None: lo
    g: float = G
    angle: float = 0.0                       # chute inclination phi [deg] (for Fr_gcos)
    t_start: float | None = None             # skip detection when given
    unsteady_from: float | None = None       # no steady state: average from this fraction of the run
    tau: float | None = None                 # averaging window (default: all steady frames)
    steady_tol: float = 0.05
    steady_window: int = 5
    flux_planes: tuple[float, ...] = (0.1, 0.3, 0.5, 0.7, 0.9)   # fractions of the stream range
    density: float | None = None             # rho_p: mass flux = rho_p V_p v (else volume flux)
    types: tuple[int, ...] | None = (1,)     # atom types that flow (None: all particles)
    fields: tuple[str, ...] = ()             # extra particle columns to average
    depth_method: str = "max"
    depth_from: str = "top"
    occupancy: float = 0.5
    cg_widths: tuple[float, ...] = ()        # coarse-graining widths in units of dp
    ref_origin: float | None = None          # stream position of x/L = 0 (contraction start)
    ref_length: float | None = None          # L (contraction length)
    progress: bool = True


class SteadyStateError(RuntimeError):
    """No steady state in the series; carries them (``series``, ``steady``) for inspection."""

    def __init__(self, msg: str, series: dict[str, np.ndarray], steady: list[SteadyResult]):
        super().__init__(msg)
        self.series, self.steady = series, steady


@dataclass
class ProfileResult:
    profile: dict[str, np.ndarray]
    series: dict[str, np.ndarray]
    steady: list[SteadyResult]
    t_steady: float | None
    window: tuple[float, float]
    fields: BinFields
    cg: dict[float, dict[str, np.ndarray]] = field(default_factory=dict)
    cg_diff: list[dict] = field(default_factory=list)
    meta: dict[str, object] = field(default_factory=dict)
    flux_mean: dict[str, float] = field(default_factory=dict)   # flux series over the window


def _file_progress(paths: str | Sequence[str], label: str, enabled: bool):
    """A progress bar over the dump files (stderr), and the tick of each frame read."""
    index = {p: i for i, p in enumerate(expand_paths(paths), 1)}
    bar = ProgressBar(len(index), f"[profiles] {label}") if enabled else None

    def tick(fr: Frame) -> None:
        k = index.get(fr.source, 0)
        if bar is not None and k > bar.n:
            bar.to(k)

    return bar, tick


def _frame_series(fr: Frame, cfg: ProfileConfig, planes: np.ndarray, half: float,
                  dp: float) -> list[float]:
    s = cfg.axes.stream
    if len(fr) == 0:
        return [fr.time, 0.0] + [0.0] * len(planes)  # type: ignore[list-item]
    pos = fr.positions()
    # the solid mass rho_p V_p, never the dump's mass column (the apparent mass under added
    # mass); without a density the volume flux
    w = fr.volume(dp) if cfg.density is None else cfg.density * fr.volume(dp)
    q = slab_flux(pos[:, s], fr["v" + "xyz"[s]], w, planes, half)
    return [fr.time, float(len(fr))] + list(q)  # type: ignore[list-item]


def _flowing(frames, types: tuple[int, ...] | None):
    """The frames with only the flowing particles (atom types ``types``)."""
    for fr in frames:
        yield fr.of_types(types)


def flux_unit(density: float | None) -> str:
    return "kg/s" if density is not None else "m^3/s"


def series_labels(names, density: float | None, types: tuple[int, ...] | None,
                  stream: str = "z") -> dict[str, str]:
    """Axis labels (with units) of the time series ``count`` and ``flux_<axis><position>``."""
    kind = "mass flux" if density is not None else "volume flux"
    u = "kg/s" if density is not None else "m$^3$/s"
    tys = "all types" if types is None else "type " + ",".join(str(t) for t in types)
    out = {}
    for n in names:
        if n == "count":
            out[n] = f"particles ({tys}) [-]"
        elif n.startswith("flux_"):
            out[n] = f"{kind}, {stream}={n[6:]} m [{u}]"
    return out


def _meta_text(v: object) -> str:
    """A metadata value as plain text: words as they are, numbers and lists as JSON (no
    ``np.float64(...)`` reprs)."""
    if isinstance(v, str):
        return v

    def plain(o):
        if isinstance(o, (np.floating, np.integer, np.bool_)):
            return plain(o.item())
        if isinstance(o, float) and not np.isfinite(o):
            return None
        if isinstance(o, (list, tuple, np.ndarray)):
            return [plain(x) for x in o]
        if isinstance(o, dict):
            return {str(k): plain(x) for k, x in o.items()}
        return o
    return json.dumps(plain(v))


def plain_meta(meta: dict[str, object]) -> dict[str, str]:
    """:func:`_meta_text` of every value (the ``# key: value`` lines of the CSVs)."""
    return {k: _meta_text(v) for k, v in meta.items()}


def compute_profiles(paths: str | Sequence[str], cfg: ProfileConfig) -> ProfileResult:
    """Run the two passes (see the module docstring) and return profiles and diagnostics."""
    if cfg.unsteady_from is not None and not 0 <= cfg.unsteady_from < 1:
        raise ValueError(f"--unsteady-from {cfg.unsteady_from:g}: a fraction of the run, "
                         "from 0 up to 1")
    ax = cfg.axes
    frames = _flowing(iter_frames(paths, cfg.dt), cfg.types)
    head: list[Frame] = []            # frames up to the first non-empty one (for d_p)
    for fr in frames:
        head.append(fr)
        if len(fr) or cfg.dp is not None:
            break
    if not head:
        raise ValueError(f"no frames in {paths}")
    first = head[-1]
    if cfg.dp is None and len(first) == 0:
        tys = "" if cfg.types is None else f" of type {', '.join(map(str, cfg.types))}"
        raise ValueError(f"{paths}: no frame has particles{tys}")
    dp = cfg.dp if cfg.dp is not None else 2.0 * float(np.median(first.radius()))
    if cfg.bounds is not None:
        lo, hi = np.array(cfg.bounds, float).T
    elif first.box is not None:
        lo, hi = first.box[:, 0], first.box[:, 1]
    else:
        raise ValueError("no box in the dump: give --bounds")
    lo, hi = np.array(lo, float), np.array(hi, float)
    bed = float(lo[ax.depth]) if cfg.bed is None else float(cfg.bed)
    if cfg.bounds is None and lo[ax.depth] < bed < hi[ax.depth]:
        lo[ax.depth] = bed      # the depth cells start at the floor, not at the box's padding
    grid = Grid.paper(lo, hi, dp, ax, cfg.depth_spacing, cfg.bin_factor)
    s = ax.stream
    planes = lo[s] + np.asarray(cfg.flux_planes) * (hi[s] - lo[s])
    half = grid.spacing[s]
    fields = ["vx", "vy", "vz"] + [f for f in cfg.fields if f not in ("vx", "vy", "vz")]

    def make_accumulators():
        acc = [BinAverager(grid, ax, fields, bed, cfg.depth_from, dp)]
        acc += [CGProfile(grid, w * dp, ax, fields, dp) for w in cfg.cg_widths]
        return acc

    # pass 1: time series (and, with a given start time, the averages as well)
    rows = []
    bar, tick = _file_progress(paths, "pass 1 (series)", cfg.progress)
    one_pass = cfg.t_start is not None and cfg.tau is None
    acc = make_accumulators() if one_pass else []
    for fr in itertools.chain(head, frames):
        rows.append(_frame_series(fr, cfg, planes, half, dp))
        if one_pass and fr.time >= cfg.t_start - 1e-12 * abs(cfg.t_start):  # type: ignore
            for a in acc:
                a.add(fr)
        tick(fr)
    if bar is not None:
        bar.close()
    arr = np.array(rows, float)
    t = arr[:, 0]
    series = {"count": arr[:, 1]}
    for k, p in enumerate(planes):
        series[f"flux_{'xyz'[s]}{p:.4g}"] = arr[:, 2 + k]
    if cfg.t_start is not None:
        t_steady, steady = cfg.t_start, []
    else:
        t_steady, steady = detect_many(t, series, rel_tol=cfg.steady_tol,
                                       window=cfg.steady_window)
        if t_steady is None:
            bad = ", ".join(r.name for r in steady if not r.steady)
            if cfg.unsteady_from is None:
                raise SteadyStateError(f"no steady state detected ({bad} still changing at the "
                                       f"end of the run, t = {t[-1]:.4g} s); run longer or give "
                                       "--t-start", {"t": t, **series}, steady)
            unsteady_start = cfg.unsteady_from * float(t[-1])
            print(f"[profiles] no steady state detected ({bad} still changing at the end of the "
                  f"run, t = {t[-1]:.4g} s): averaged from {unsteady_start:.4g} s "
                  f"({cfg.unsteady_from:g} of the run), a transient", file=sys.stderr)
    t_end = float(t[-1])
    start = t_steady if t_steady is not None else unsteady_start
    t0 = start if cfg.tau is None else max(start, t_end - cfg.tau)
    if cfg.tau is not None and t_end - cfg.tau < start:
        print(f"[profiles] warning: window tau={cfg.tau} s reaches before the steady state; "
              f"averaging over [{t0:.4g}, {t_end:.4g}] s only", file=sys.stderr)
    window = (float(t0), t_end)

    # pass 2: averages over the window
    if not one_pass:
        acc = make_accumulators()
        step0 = int(np.floor(t0 / cfg.dt + 1e-6))
        bar, tick = _file_progress(paths, "pass 2 (averages)", cfg.progress)
        for fr in _flowing(iter_frames(paths, cfg.dt, select=lambda ts: ts >= step0),
                           cfg.types):
            for a in acc:
                a.add(fr)
            tick(fr)
        if bar is not None:
            bar.to(bar.total)
            bar.close()
    bins = acc[0].result()
    prof = cross_section(bins, cfg.g, cfg.angle, cfg.occupancy, cfg.depth_method, bed=bed)
    coord = "xyz"[s]
    if cfg.density is not None and "q" in prof:
        prof["mass_flux"] = cfg.density * prof["q"]
    if cfg.ref_origin is not None and cfg.ref_length:
        prof["x/L"] = (prof[coord] - cfg.ref_origin) / cfg.ref_length
    res = ProfileResult(prof, {"t": t, **series}, steady, t_steady, window, bins)
    inwin = t >= t0 - 1e-9 * max(abs(t0), 1.0)
    res.flux_mean = {k: float(np.mean(v[inwin])) for k, v in series.items()
                     if k.startswith("flux_")}
    area = np.where(prof["area"] > 0, prof["area"], np.nan)
    for w, cga in zip(cfg.cg_widths, acc[1:]):
        r = cga.result()
        cg = {coord: prof[coord], "alpha": r["line_volume"] / area,
              "u": r["v" + coord], "line_volume": r["line_volume"]}
        res.cg[w] = cg
        # compare away from the grid's stream ends, where the kernel is one-sided
        zc = prof[coord]
        inner = (zc - grid.lo[s] >= 3 * w * dp) & (grid.lo[s] + grid.shape[s] * grid.spacing[s]
                                                   - zc >= 3 * w * dp)
        for q in ("alpha", "u"):
            n = error_norms(np.where(inner, cg[q], np.nan), prof[q])
            res.cg_diff.append({"w_over_dp": w, "w": w * dp, "quantity": q, **n})
    res.meta = {
        "stream_axis": coord, "depth_axis": ax.name("depth"), "width_axis": ax.name("width"),
        "dp": dp, "bin_spacing": list(grid.spacing), "bed": bed, "g": cfg.g, "angle_deg": cfg.angle,
        "types": "all" if cfg.types is None else list(cfg.types),
        "density": cfg.density if cfg.density is not None else "none (volume fluxes)",
        "flux_unit": flux_unit(cfg.density),
        "Fr": "u/sqrt(g h) (paper); Fr_gcos = u/sqrt(g cos(angle) h)",
        "t_steady": t_steady, "window": list(window), "nframes_averaged": bins.nframes,
        "depth_method": cfg.depth_method, "depth_from": cfg.depth_from,
        "occupancy_min": cfg.occupancy,
    }
    if cfg.ref_origin is not None and cfg.ref_length:
        res.meta["contraction_start"] = float(cfg.ref_origin)
        res.meta["contraction_end"] = float(cfg.ref_origin + cfg.ref_length)
    return res


def figures(res: ProfileResult, title: str = "") -> dict[str, Figure]:
    """The PNGs of :func:`write_outputs` as matplotlib figures (file name -> figure)."""
    coord = str(res.meta["stream_axis"])
    marks = contraction_marks(res.meta, coord)
    runs = [(res.profile, "binned (eq. 3)")]
    runs += [(cg, f"Gaussian CG w={w:g} d_p") for w, cg in res.cg.items()]
    density = res.meta.get("density")
    density = density if isinstance(density, (int, float)) else None
    types = res.meta.get("types")
    tys = None if types == "all" else tuple(types)  # type: ignore[arg-type]
    names = [k for k in res.series if k != "t"]
    return {
        "fig3.png": profiles_figure([(res.profile, "binned (eq. 3)")], ("alpha", "depth"), coord,
                                    title, marks),
        "fig5.png": profiles_figure(runs, ("alpha", "depth", "u", "Fr"), coord, title, marks),
        "timeseries.png": series_figure(
            res.series["t"], {k: res.series[k] for k in names}, res.t_steady, res.window,
            series_labels(names, density, tys, coord)),
    }


def write_outputs(res: ProfileResult, out: str | Path, title: str = "") -> list[Path]:
    """Write CSV/NPZ/PNG/JSON outputs of a :class:`ProfileResult` into directory ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    coord = str(res.meta["stream_axis"])
    files = [out / "profiles.csv", out / "timeseries.csv", out / "fields.npz",
             out / "fig3.png", out / "fig5.png", out / "timeseries.png", out / "summary.json"]
    write_table(files[0], res.profile, plain_meta(res.meta))
    write_table(files[1], res.series, plain_meta({
        "t_steady": res.t_steady, "window": list(res.window),
        "count": "particles of type " + (", ".join(map(str, res.meta["types"]))  # type: ignore
                                         if res.meta["types"] != "all" else "any"),
        "flux": f"slab estimate through the plane [{res.meta['flux_unit']}]"}))
    b = res.fields
    np.savez_compressed(files[2], alpha=b.alpha, depth=b.depth, occupancy=b.occupancy,
                        lo=np.array(b.grid.lo), spacing=np.array(b.grid.spacing),
                        **{f"alpha_{k}": v for k, v in b.alpha_phi.items()})
    for name, fig in figures(res, title).items():
        fig.savefig(out / name, dpi=110 if name == "timeseries.png" else 130)
    if res.cg:
        cgcols: dict[str, np.ndarray] = {coord: res.profile[coord]}
        for w, cg in res.cg.items():
            cgcols[f"alpha_w{w:g}"] = cg["alpha"]
            cgcols[f"u_w{w:g}"] = cg["u"]
        files.append(out / "cg_profiles.csv")
        write_table(files[-1], cgcols, plain_meta({"w": "in units of dp", **res.meta}))
        files.append(out / "cg_vs_bin.csv")
        keys = ["w_over_dp", "w", "quantity", "n", "L1", "L2", "max"]
        with open(files[-1], "w") as f:
            f.write(",".join(keys) + "\n")
            for d in res.cg_diff:
                f.write(",".join(str(d[k]) for k in keys) + "\n")
    summary = {**res.meta, "steady": [vars(r) for r in res.steady], "cg_vs_bin": res.cg_diff,
               "flux_mean": res.flux_mean}
    if res.flux_mean:
        summary["flux_mean_all_planes"] = float(np.mean(list(res.flux_mean.values())))
    fin = np.isfinite(res.profile["Fr"])
    if fin.any():
        summary["Fr_first"] = float(res.profile["Fr"][fin][0])
        summary["Fr_last"] = float(res.profile["Fr"][fin][-1])
    write_json(files[6], summary)
    return files


def _axes_arg(s: str) -> tuple[str, str]:
    if len(s) != 2 or s[0] == s[1] or set(s) - set("xyz"):
        raise argparse.ArgumentTypeError("give two distinct letters: stream then depth axis, "
                                         "e.g. zy")
    return s[0], s[1]


def _bed_arg(s: str) -> float | None:
    if s.strip().lower() == "box":
        return None
    try:
        return float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"give a position [m] or 'box', got {s!r}") from None


def _types_arg(s: str) -> tuple[int, ...] | None:
    if s.strip().lower() == "all":
        return None
    try:
        t = tuple(int(v) for v in s.replace(",", " ").split())
    except ValueError:
        t = ()
    if not t:
        raise argparse.ArgumentTypeError(f"give atom types (e.g. 1 or 1,3) or 'all', got {s!r}")
    return t


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cfddem.profiles", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dumps", nargs="+", help="LIGGGHTS dump files / globs, or particle VTK files")
    p.add_argument("--dt", type=float, required=True, help="DEM timestep [s] (time = step*dt)")
    p.add_argument("--out", default="post", help="output directory (default: %(default)s)")
    p.add_argument("--dp", type=float, help="particle diameter [m] (default: from radii)")
    p.add_argument("--axes", type=_axes_arg, default=("z", "y"),
                   help="stream and depth axes (default: zy, the paper's Fig. 1)")
    p.add_argument("--bounds", type=float, nargs=6, metavar=("XLO", "XHI", "YLO", "YHI", "ZLO",
                   "ZHI"), help="grid extent (default: the dump's box)")
    p.add_argument("--bin-factor", type=float, default=2.0,
                   help="stream and width cell size in d_p (default: %(default)s)")
    p.add_argument("--depth-spacing", type=float, default=1e-3,
                   help="cell size across the depth [m] (default: %(default)s)")
    p.add_argument("--bed", type=_bed_arg, default=0.0, help="floor position on the depth axis "
                   "[m], from which the depth is measured (default: %(default)s, the chute "
                   "floor y = 0); 'box': the dump box's lower bound")
    p.add_argument("--g", type=float, default=G)
    p.add_argument("--angle", type=float, default=0.0, help="chute inclination [deg], for "
                   "Fr_gcos = u/sqrt(g cos(angle) h)")
    p.add_argument("--t-start", type=float, help="start of averaging [s] (skips detection)")
    p.add_argument("--unsteady-from", type=float, metavar="FRACTION",
                   help="where no steady state is detected, average from this fraction of the "
                   "run's time (0.5: its second half) instead of stopping with an error; one "
                   "reading of the dumps for the series, one for the averages, as when steady")
    p.add_argument("--tau", type=float, help="averaging window [s] ending at the last frame "
                   "(default: from the steady state to the end)")
    p.add_argument("--steady-tol", type=float, default=0.05,
                   help="relative band of the steady-state detection (default: %(default)s)")
    p.add_argument("--flux-planes", type=float, nargs="+", default=[0.1, 0.3, 0.5, 0.7, 0.9],
                   help="flux planes as fractions of the stream range")
    p.add_argument("--density", type=float, help="particle density rho_p [kg/m^3]: the flux "
                   "series are the solid mass flux rho_p V_p v [kg/s] (V_p from the radius; "
                   "the dump's mass column is not used); without it, volume fluxes [m^3/s]")
    p.add_argument("--types", type=_types_arg, default=(1,), help="atom types of the flowing "
                   "particles, comma separated, or 'all' (default: 1; type 2 = fixed wall "
                   "particles)")
    p.add_argument("--fields", nargs="*", default=[], help="extra particle columns to average")
    p.add_argument("--depth-method", choices=["max", "alpha"], default="max",
                   help="local depth from the highest particle (paper) or from the alpha field")
    p.add_argument("--depth-from", choices=["top", "centre"], default="top")
    p.add_argument("--occupancy", type=float, default=0.5, help="fraction of frames a column "
                   "must be occupied to count as flow width (default: %(default)s)")
    p.add_argument("--cg-width", type=float, nargs="*", default=[],
                   help="Gaussian coarse-graining widths in units of d_p (e.g. 0.5 1 2)")
    p.add_argument("--ref-origin", type=float, help="stream position of x/L = 0")
    p.add_argument("--ref-length", type=float, help="L for the x/L column")
    p.add_argument("--title", default="")
    p.add_argument("--quiet", action="store_true")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    cfg = ProfileConfig(
        dt=a.dt, dp=a.dp, axes=Axes.from_names(*a.axes),
        bounds=None if a.bounds is None else tuple(zip(a.bounds[::2], a.bounds[1::2])),
        bin_factor=a.bin_factor, depth_spacing=a.depth_spacing, bed=a.bed, g=a.g, angle=a.angle,
        t_start=a.t_start, unsteady_from=a.unsteady_from, tau=a.tau, steady_tol=a.steady_tol,
        flux_planes=tuple(a.flux_planes),
        density=a.density, types=a.types, fields=tuple(a.fields), depth_method=a.depth_method,
        depth_from=a.depth_from, occupancy=a.occupancy, cg_widths=tuple(a.cg_width),
        ref_origin=a.ref_origin, ref_length=a.ref_length, progress=not a.quiet)
    t0 = time.time()
    try:
        res = compute_profiles(a.dumps, cfg)
    except SteadyStateError as exc:
        out = Path(a.out)
        out.mkdir(parents=True, exist_ok=True)
        write_table(out / "timeseries.csv", exc.series)
        names = [k for k in exc.series if k != "t"]
        series_figure(exc.series["t"], {k: exc.series[k] for k in names},
                      labels=series_labels(names, a.density, a.types, a.axes[0])
                      ).savefig(out / "timeseries.png", dpi=110)
        print(f"profiles: error: {exc} (series in {out / 'timeseries.csv'})", file=sys.stderr)
        return 2
    except (RuntimeError, ValueError, FileNotFoundError, KeyError) as exc:
        print(f"profiles: error: {exc}", file=sys.stderr)
        return 2
    files = write_outputs(res, a.out, a.title)
    head = ("no steady state" if res.t_steady is None else f"steady from t = {res.t_steady:.4g} s")
    print(f"{head}; averaged {res.fields.nframes} frames over "
          f"[{res.window[0]:.4g}, {res.window[1]:.4g}] s in {time.time() - t0:.1f} s")
    for f in files:
        print(f)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
