"""Jam (bridging) detection at an opening, from streamed particle dumps.

Per frame the particles are split by the opening plane ``s = plane`` on the flow axis (upstream:
``direction * (s - plane) < 0``). A particle *discharges* when it was upstream in the previous
frame and is downstream now (tracked by id; two frames in memory). The series of discharged mass
per interval gives the discharge rate.

A **clog** is a quiet period -- no more than ``max_crossings`` particles discharged per
interval -- lasting at least ``window`` seconds while at least ``min_upstream`` particles remain
upstream. The run is **jammed** when the last quiet period reaches the end of the run; the jam
time is the start of that period (the last discharge). Earlier quiet periods after which the
flow resumed are reported as transient clogs.

The **arch** is found in the frame that confirmed the jam: among the upstream particles within
``band`` of the plane, contacts are pairs with ``|r_i - r_j| <= (R_i + R_j)(1 + contact_tol)``;
particles reaching past the opening's edges (``lateral - R <= lo`` or ``lateral + R >= hi``) are
anchors; the arch is the chain of contacts from a left to a right anchor that stays closest to
the plane (Dijkstra, node cost = distance from the plane). In 3-D this finds the chain across
the opening along ``lateral`` (the arch of a slab, or a cut through a dome).

Command::

    python -m cfddem.bridging cases/bridging/dem/out/dump*.liggghts --dt 1e-5 \
        --flow-axis y --direction -1 --plane 0 --lateral-axis x --opening -0.012 0.012 \
        --window 0.5 --out post/bridging
"""

from __future__ import annotations

import argparse
import heapq
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .dump import Frame, iter_frames
from .tables import write_json, write_table

AX = "xyz"
ARCH_BAND = 6.0      # largest radii upstream of the plane searched for the arch (three diameters:
                     # an arch is a layer or two above the opening)
ARCH_MARGIN = 2.0    # largest radii beside the opening's edges a particle may sit and still count
STEP_COST = 1e-3     # of the mean radius: each particle's cost beyond its distance from the plane,
                     # so that of two chains equally close the one with fewer particles wins


@dataclass
class Opening:
    """Opening geometry: plane on ``flow_axis``, flow sign, lateral extent ``[lo, hi]``."""

    flow_axis: int = 1
    direction: float = -1.0
    plane: float = 0.0
    lateral_axis: int = 0
    lo: float = -np.inf
    hi: float = np.inf

    def upstream(self, pos: np.ndarray) -> np.ndarray:
        return self.direction * (pos[:, self.flow_axis] - self.plane) < 0


@dataclass
class Arch:
    ids: np.ndarray
    positions: np.ndarray
    radii: np.ndarray

    @property
    def centre(self) -> np.ndarray:
        return self.positions.mean(axis=0)


@dataclass
class JamResult:
    jammed: bool
    t_jam: float | None
    mass_before_jam: float
    n_upstream_at_jam: int | None
    arch: Arch | None
    clogs: list[tuple[float, float]] = field(default_factory=list)   # (start, end) periods
    series: dict[str, np.ndarray] = field(default_factory=dict)
    frame: Frame | None = None          # the frame that confirmed the jam


def find_arch(frame: Frame, op: Opening, band: float | None = None, contact_tol: float = 0.05,
              diameter: float | None = None) -> Arch | None:
    """The chain of touching particles spanning the opening closest to the plane (or None)."""
    pos = frame.positions()
    r = frame.radius(diameter)
    ids = frame["id"] if "id" in frame else np.arange(len(frame), dtype=float)
    dist = -op.direction * (pos[:, op.flow_axis] - op.plane)          # >0 upstream
    band = band if band is not None else ARCH_BAND * float(np.max(r)) if r.size else 0.0
    lat = pos[:, op.lateral_axis]
    margin = ARCH_MARGIN * (float(np.max(r)) if r.size else 0.0)
    sel = (dist > -0.5 * r) & (dist < band) & (lat > op.lo - margin) & (lat < op.hi + margin)
    idx = np.nonzero(sel)[0]
    if idx.size == 0:
        return None
    p, rr, d = pos[idx], r[idx], np.maximum(dist[idx], 0.0)
    dd = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
    touch = (dd <= (rr[:, None] + rr[None, :]) * (1 + contact_tol)) & ~np.eye(idx.size, dtype=bool)
    left = lat[idx] - rr <= op.lo
    right = lat[idx] + rr >= op.hi
    if not left.any() or not right.any():
        return None
    cost = d + STEP_COST * float(np.mean(rr))
    best = np.full(idx.size, np.inf)
    prev = np.full(idx.size, -1)
    heap = []
    for i in np.nonzero(left)[0]:
        best[i] = cost[i]
        heapq.heappush(heap, (cost[i], int(i)))
    end = -1
    while heap:
        c, i = heapq.heappop(heap)
        if c > best[i]:
            continue
        if right[i]:
            end = i
            break
        for j in np.nonzero(touch[i])[0]:
            nc = c + cost[j]
            if nc < best[j]:
                best[j], prev[j] = nc, i
                heapq.heappush(heap, (nc, int(j)))
    if end < 0:
        return None
    chain = [end]
    while prev[chain[-1]] >= 0:
        chain.append(int(prev[chain[-1]]))
    chain = idx[np.array(chain[::-1])]
    return Arch(ids[chain].astype(int), pos[chain], r[chain])


def detect_jam(paths: str | Sequence[str], dt: float, op: Opening, window: float,
               min_upstream: int = 1, max_crossings: int = 0, density: float | None = None,
               diameter: float | None = None, band: float | None = None,
               count_vanished: bool = False, require_arch: bool = False) -> JamResult:
    """Stream the dumps, build the discharge series, detect clogs and the final jam.

    ``count_vanished``: a particle upstream in the previous frame and absent now (removed at an
    outlet between two frames) counts as discharged. ``require_arch``: a final quiet period is a
    jam only if an arch spans the opening in the confirming frame (so particles resting in dead
    zones beside the opening, e.g. on the ledges of a sudden step, are not a clog)."""
    t_l, nup_l, dm_l, nc_l = [], [], [], []
    prev_ids: np.ndarray | None = None
    prev_m: np.ndarray | None = None
    quiet_start: float | None = None
    confirmed_frame: Frame | None = None
    confirmed_start: float | None = None
    clogs: list[tuple[float, float]] = []
    for fr in iter_frames(paths, dt):
        t = float(fr.time)  # type: ignore[arg-type]
        if "id" not in fr:
            raise KeyError(f"{fr.source}: bridging detection needs an 'id' column")
        up = op.upstream(fr.positions()) if len(fr) else np.zeros(0, bool)
        ids = fr["id"].astype(np.int64)
        try:
            m = fr.mass(density, diameter)
        except KeyError:
            m = fr.volume(diameter)
        if prev_ids is None:
            ncross, dm = 0, 0.0
        else:
            crossed = ~up & np.isin(ids, prev_ids, assume_unique=True)
            ncross, dm = int(crossed.sum()), float(m[crossed].sum())
            if count_vanished:
                gone = ~np.isin(prev_ids, ids, assume_unique=True)
                ncross += int(gone.sum())
                dm += float(prev_m[gone].sum())  # type: ignore[index]
        nup = int(up.sum())
        t_l.append(t); nup_l.append(nup); dm_l.append(dm); nc_l.append(ncross)
        order = np.argsort(ids[up])
        prev_ids, prev_m = ids[up][order], np.asarray(m, float)[up][order]
        quiet = len(t_l) > 1 and ncross <= max_crossings and nup >= min_upstream
        if quiet:
            if quiet_start is None:
                quiet_start = t_l[-2]
            if t - quiet_start >= window - 1e-9 and confirmed_start != quiet_start:
                confirmed_start, confirmed_frame = quiet_start, fr
        else:
            if quiet_start is not None and confirmed_start == quiet_start:
                clogs.append((quiet_start, t_l[-2]))       # flow resumed: transient clog
                confirmed_start, confirmed_frame = None, None
            quiet_start = None
    t_a = np.array(t_l)
    dm_a = np.array(dm_l)
    series = {"t": t_a, "n_upstream": np.array(nup_l, float), "n_discharged": np.array(nc_l, float),
              "mass_discharged": np.cumsum(dm_a),
              "discharge_rate": np.concatenate([[0.0], dm_a[1:] / np.maximum(np.diff(t_a), 1e-300)])}
    jammed = confirmed_frame is not None and confirmed_start is not None
    if not jammed:
        return JamResult(False, None, float(dm_a.sum()), None, None, clogs, series)
    clogs.append((confirmed_start, float(t_a[-1])))  # type: ignore[arg-type]
    before = float(dm_a[t_a <= confirmed_start + 1e-12].sum())  # type: ignore[operator]
    k = int(np.searchsorted(t_a, confirmed_start))  # type: ignore[arg-type]
    arch = find_arch(confirmed_frame, op, band, diameter=diameter)  # type: ignore[arg-type]
    if require_arch and arch is None:      # flow stopped, opening free: drained, not jammed
        return JamResult(False, None, float(dm_a.sum()), None, None, clogs[:-1], series)
    return JamResult(True, confirmed_start, before, int(nup_l[k]), arch, clogs, series,
                     confirmed_frame)


def plot_arch(frame_pos: np.ndarray, radii: np.ndarray, arch: Arch | None, op: Opening,
              path: str | Path) -> Path:
    """Particles near the opening (circles) with the arch highlighted."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    la, fa = op.lateral_axis, op.flow_axis
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.add_collection(PatchCollection([Circle((p[la], p[fa]), r) for p, r in
                                       zip(frame_pos, radii)], facecolor="0.8", edgecolor="0.4",
                                      lw=0.3))
    if arch is not None:
        ax.add_collection(PatchCollection([Circle((p[la], p[fa]), r) for p, r in
                                           zip(arch.positions, arch.radii)], facecolor="C3",
                                          edgecolor="k", lw=0.5))
        ax.plot(arch.positions[:, la], arch.positions[:, fa], "k-", lw=1)
    for e in (op.lo, op.hi):
        if np.isfinite(e):
            ax.axvline(e, color="C0", lw=1, ls="--")
    ax.axhline(op.plane, color="C0", lw=1)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel(AX[la])
    ax.set_ylabel(AX[fa])
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return Path(path)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.bridging", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dumps", nargs="+")
    p.add_argument("--dt", type=float, required=True, help="DEM timestep [s]")
    p.add_argument("--flow-axis", choices=list(AX), default="y")
    p.add_argument("--direction", type=float, choices=[-1.0, 1.0], default=-1.0,
                   help="sign of the flow along the flow axis (default: -1, falling)")
    p.add_argument("--plane", type=float, default=0.0, help="opening plane position [m]")
    p.add_argument("--lateral-axis", choices=list(AX), default="x")
    p.add_argument("--opening", type=float, nargs=2, metavar=("LO", "HI"), required=True,
                   help="lateral extent of the opening [m]")
    p.add_argument("--window", type=float, required=True, help="quiet time that confirms a "
                   "clog [s]")
    p.add_argument("--min-upstream", type=int, default=1)
    p.add_argument("--max-crossings", type=int, default=0)
    p.add_argument("--density", type=float)
    p.add_argument("--dp", type=float, help="diameter if the dump has no radius column")
    p.add_argument("--band", type=float, help="arch search distance from the plane [m] "
                   "(default: 6 max radii)")
    p.add_argument("--count-vanished", action="store_true", help="a particle removed between "
                   "frames (outlet) while upstream counts as discharged")
    p.add_argument("--require-arch", action="store_true", help="a jam needs an arch spanning "
                   "the opening (dead zones beside it are not a clog)")
    p.add_argument("--out", default="bridging")
    a = p.parse_args(argv)
    op = Opening(AX.index(a.flow_axis), a.direction, a.plane, AX.index(a.lateral_axis),
                 *a.opening)
    try:
        res = detect_jam(a.dumps, a.dt, op, a.window, a.min_upstream, a.max_crossings, a.density,
                         a.dp, a.band, a.count_vanished, a.require_arch)
    except (KeyError, ValueError, FileNotFoundError) as exc:
        print(f"bridging: error: {exc}", file=sys.stderr)
        return 2
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    write_table(out / "discharge.csv", res.series)
    summary = {"jammed": res.jammed, "t_jam": res.t_jam, "mass_before_jam": res.mass_before_jam,
               "n_upstream_at_jam": res.n_upstream_at_jam, "clogs": res.clogs}
    if res.arch is not None:
        ar = res.arch
        summary["arch"] = {"n": int(ar.ids.size), "ids": ar.ids.tolist(),
                           "centre": ar.centre.tolist(),
                           "height_above_plane": float(np.max(-op.direction * (
                               ar.positions[:, op.flow_axis] - op.plane)))}
        write_table(out / "arch.csv", {"id": ar.ids, "x": ar.positions[:, 0],
                                       "y": ar.positions[:, 1], "z": ar.positions[:, 2],
                                       "radius": ar.radii})
    if res.frame is not None:
        fr = res.frame
        pos = fr.positions()
        rad = fr.radius(a.dp)
        d = -op.direction * (pos[:, op.flow_axis] - op.plane)
        near = np.abs(d) < 10 * float(np.max(rad))
        plot_arch(pos[near], rad[near], res.arch, op, out / "arch.png")
    write_json(out / "bridging.json", summary)
    print(f"jammed: {res.jammed}  t_jam: {res.t_jam}  mass before jam: {res.mass_before_jam:.4g}")
    if res.arch is not None:
        print(f"arch: {res.arch.ids.size} particles, centre {np.round(res.arch.centre, 5)}")
    print(out / "bridging.json")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
