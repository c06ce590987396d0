"""Clogging sweep of the bridging scenes: opening/d_p x random seeds x fluid treatment.

Each run is a copy of the case (``cases/bridging``) with its treatment preset applied
(``Allrun <treatment> <2d|3d> --presets-only``), the opening ratio, the LIGGGHTS seeds and the
time limit set in its generated layer (``cfddem.caselayer``), then ``./Allrun``. While it runs, its
flow record (``dem/out/flow.txt``: particles inserted, upstream, crossed at the opening plane, removed) is
watched and the run is stopped early once it is decided:

* **drained** -- all particles inserted and fewer than ``min_upstream`` left above the opening;
* **quiet** -- all inserted, none crossed the opening for ``window`` s while ``min_upstream`` or
  more remain above it (a jam candidate; the dumps decide).

Then :func:`cfddem.bridging.detect_jam` on the dumps decides (discharge through the opening falls
to zero and stays there while particles remain upstream, and an arch spans the opening): jammed
or not, the time of the jam, the mass discharged before it, the arch (``arch.csv``, ``arch.png``).
Mass conservation is checked on the flow record (inserted = in the domain + removed).

Per treatment and opening ratio: clogging probability P (jammed runs / runs, Wilson 68 %
interval), mean mass discharged before clogging (jammed runs) and overall. The critical ratio is
where P crosses 0.5: a logistic fit ``P(x) = 1/(1 + exp((x - x_c)/s))`` (maximum likelihood over
the individual runs); its uncertainty is the standard deviation of x_c over bootstrap resamples
of the seeds at each ratio. Where the outcomes separate perfectly the fit has no finite scale:
x_c is then the midpoint between the largest ratio that always clogged and the smallest that
never did, +- half their distance.

Command::

    python -m cfddem.sweep --treatments dry prescribed --ratios 2 3 4 5 6 --seeds 4 \\
        --jobs 2 --out cases/bridging/post/sweep

writes ``runs.csv`` (one row per run), ``summary.csv`` (per treatment and ratio),
``critical.json``, ``clogging.png`` and each run's folder under ``runs/``. ``--slurm`` runs one
(treatment, ratio, seed) of the list by index (``$SLURM_ARRAY_TASK_ID``) and ``--collect`` only
analyses runs that are already there (see ``cases/bridging/slurm-array.sh``).
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from .bridging import Opening, detect_jam, plot_arch
from .caselayer import SUFFIX, set_entry
from .progressbar import ProgressBar
from .tables import write_json, write_table

PROJECT = Path(__file__).resolve().parents[1]
DEFAULT_CASE = PROJECT / "cases" / "bridging"
TREATMENTS = ("dry", "prescribed", "coupled")
SEED_BASE = 10007    # the first prime above 10000 (LIGGGHTS seeds must be primes > 10000)
SEED_STRIDE = 1000   # run seed index i takes the three primes above SEED_BASE + i * SEED_STRIDE:
                     # never the next index's (prime gaps there are below 120)
TERM_GRACE_S = 20    # s a stopped run's processes get after SIGTERM before SIGKILL
FLOW_COLUMNS = ("t", "n_atoms", "n_upstream", "n_inserted", "n_crossed", "n_removed",
                "m_inserted", "m_crossed", "m_removed", "m_domain")


def primes_above(n: int, count: int) -> list[int]:
    """The first ``count`` primes larger than ``n`` (LIGGGHTS seeds must be primes > 10000)."""
    out, k = [], n + 1
    while len(out) < count:
        if k > 1 and all(k % p for p in range(2, int(math.isqrt(k)) + 1)):
            out.append(k)
        k += 1
    return out


def seeds_for(index: int) -> tuple[int, int, int]:
    """Three distinct prime seeds for run seed ``index`` (0, 1, ...), reproducible."""
    p = primes_above(SEED_BASE + SEED_STRIDE * index, 3)
    return p[0], p[1], p[2]


@dataclass
class RunSpec:
    treatment: str
    ratio: float
    seed: int
    dimension: int = 2
    end_time: float = 3.0
    settings: list[tuple[str, str, str]] = field(default_factory=list)  # (file, entry, value)

    @property
    def name(self) -> str:
        return f"{self.treatment}/w{self.ratio:g}_s{self.seed}"


@dataclass
class RunResult:
    treatment: str
    ratio: float
    seed: int
    status: str                 # drained | quiet | time-limit | failed
    jammed: bool
    t_jam: float | None
    mass_before_jam: float
    mass_discharged: float
    mass_inserted: float
    n_inserted: int
    n_in_domain: int
    n_removed: int
    mass_balance_error: float   # (m_inserted - m_domain - m_removed)/m_inserted
    arch_size: int
    max_overlap: float          # largest particle-particle overlap / d_p in the dumps
    t_end: float
    wall_s: float
    folder: str


def _env() -> dict[str, str]:
    out = subprocess.run(["bash", "-c", f". '{PROJECT}/etc/bashrc' && env -0"], check=True,
                         capture_output=True).stdout.decode()
    return dict(kv.split("=", 1) for kv in out.split("\0") if "=" in kv)


def read_flow(path: Path) -> dict[str, np.ndarray]:
    """The flow record written by the case's LIGGGHTS input (a partial last line is dropped)."""
    rows = []
    try:
        for line in path.read_text().splitlines():
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            if len(v) == len(FLOW_COLUMNS):
                try:
                    rows.append([float(x) for x in v])
                except ValueError:
                    pass
    except FileNotFoundError:
        pass
    a = np.array(rows, float).reshape(-1, len(FLOW_COLUMNS))
    return {k: a[:, i] for i, k in enumerate(FLOW_COLUMNS)}


def decide(flow: dict[str, np.ndarray], n_particles: int, window: float,
           min_upstream: int) -> str | None:
    """Early-stop decision from the flow record: 'drained', 'quiet' or None (go on)."""
    t = flow["t"]
    if t.size < 2 or flow["n_inserted"][-1] < n_particles:
        return None
    if flow["n_upstream"][-1] < min_upstream:
        return "drained"
    moved = np.nonzero(np.diff(flow["n_crossed"]) > 0)[0]
    t_full = t[np.argmax(flow["n_inserted"] >= n_particles)]
    t_last = max(t[moved[-1] + 1] if moved.size else t[0], t_full)
    return "quiet" if t[-1] - t_last >= window else None


def _is_time(name: str) -> bool:
    try:
        float(name)
        return True
    except ValueError:
        return False


def _outputs(folder: str, names: list[str]) -> set[str]:
    """Run outputs of a case folder (not copied): logs, time folders, meshes, dumps, post."""
    top = {"processor", "postProcessing", "post"}
    here = Path(folder).name
    return {n for n in names if n.startswith("log.") or _is_time(n) or n in top
            or n.endswith(SUFFIX)
            or n.startswith("processor") or (n == "polyMesh" and here == "constant")
            or (n in ("out", "mesh") and here == "dem")}


def prepare(spec: RunSpec, case: Path, root: Path, env: dict[str, str]) -> Path:
    """Copy the case (sources only), apply presets, opening, seeds, time limit, settings."""
    dest = root / "runs" / spec.name
    if dest.exists():
        shutil.rmtree(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    shutil.copytree(case, dest, ignore=_outputs)
    env = dict(env, PWD=str(dest))
    def sub(cmd):
        return subprocess.run(cmd, cwd=dest, env=env, check=True, capture_output=True, text=True)
    sub(["./Allrun", spec.treatment, f"{spec.dimension}d", "--presets-only"])
    s1, s2, s3 = seeds_for(spec.seed)
    cp, cd = "constant/couplingProperties", "system/conduitProperties"
    sets = [(cd, "openingToParticle", f"{spec.ratio:g}"),
            (cp, "dem/variables/seedTemplate", s1), (cp, "dem/variables/seedDist", s2),
            (cp, "dem/variables/seedPack", s3),
            ("system/controlDict", "endTime", f"{spec.end_time:g}"),
            ("system/controlDict", "writeInterval", f"{spec.end_time:g}")] + list(spec.settings)
    for f, e, v in sets:
        set_entry(dest / f, e, v)
    return dest


def _value(folder: Path, file: str, entry: str, env: dict[str, str]) -> str:
    out = subprocess.run(["foamDictionary", file, "-entry", entry, "-value"], cwd=folder,
                         env=dict(env, PWD=str(folder)), check=True, capture_output=True,
                         text=True).stdout.strip()
    return out.splitlines()[-1].strip() if out else out


def max_overlap(folder: Path, dp: float, n_frames: int = 20) -> float:
    """Largest particle-particle overlap / d_p over the last ``n_frames`` dumps."""
    from .dump import expand_paths, iter_frames
    files = [f for f in expand_paths(str(folder / "dem/out/dump*.liggghts"))
             if Path(f).is_file()][-n_frames:]              # none: a run that failed early
    worst = 0.0
    for fr in iter_frames(files) if files else []:
        if len(fr) < 2:
            continue
        p, r = fr.positions(), fr.radius(dp)
        d = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
        ov = (r[:, None] + r[None, :] - d)[np.triu_indices(len(fr), 1)]
        worst = max(worst, float(ov.max()) / dp)
    return max(worst, 0.0)


STOP_MARGIN = 0.02    # s: the early stop waits this much past the window, so that the dumps
                      # (every 5 ms) cover the whole quiet window that confirms a jam


def execute(spec: RunSpec, case: Path, root: Path, env: dict[str, str], window: float = 0.3,
            min_upstream: int = 2, poll: float = 1.0, log=print) -> RunResult:
    """Prepare, run with early stop, analyse one run."""
    t0 = time.time()
    folder = prepare(spec, case, root, env)
    n_particles = int(float(_value(folder, "constant/couplingProperties",
                                   "dem/variables/nParticles", env)))
    status = "time-limit"
    with open(folder / "log.Allrun", "w") as out:
        # no film of each run (cases/bridging/Allrun's bridgingAnimate)
        proc = subprocess.Popen(["./Allrun"], cwd=folder,
                                env=dict(env, PWD=str(folder), CFDDEM_ANIMATION="none"),
                                stdout=out,
                                stderr=subprocess.STDOUT, start_new_session=True)
        while proc.poll() is None:
            time.sleep(poll)
            d = decide(read_flow(folder / "dem/out/flow.txt"), n_particles,
                       window + STOP_MARGIN, min_upstream)
            if d is not None:
                status = d
                os.killpg(proc.pid, signal.SIGTERM)       # the group this call started
                try:
                    proc.wait(timeout=TERM_GRACE_S)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
                    proc.wait()
                break
    if status == "time-limit" and proc.returncode != 0:
        status = "failed"
    res = analyse(folder, spec, status, window, min_upstream, env)
    res.wall_s = time.time() - t0
    write_json(folder / "result.json", asdict(res))
    log(f"{spec.name}: {status}, jammed {res.jammed}, discharged {res.mass_discharged:.4g} kg "
        f"of {res.mass_inserted:.4g}, {res.wall_s:.0f} s")
    return res


def analyse(folder: Path, spec: RunSpec, status: str, window: float, min_upstream: int,
            env: dict[str, str]) -> RunResult:
    """Jam detection on the dumps, arch output, mass balance on the flow record."""
    cp = "constant/couplingProperties"
    dp = float(_value(folder, cp, "dem/variables/dp", env))
    dt = float(_value(folder, cp, "dem/timeStep", env))
    y0 = float(_value(folder, cp, "dem/variables/yThroat", env))
    hw = float(_value(folder, cp, "dem/variables/halfOpening", env))
    flow = read_flow(folder / "dem/out/flow.txt")
    post = folder / "post"
    post.mkdir(exist_ok=True)
    op = Opening(1, -1.0, y0, 0, -hw, hw)
    jammed, t_jam, before, arch_n, discharged = False, None, 0.0, 0, 0.0
    try:
        jr = detect_jam(str(folder / "dem/out/dump*.liggghts"), dt, op, window, min_upstream,
                        0, diameter=dp, count_vanished=True, require_arch=True)
        jammed, t_jam, before = jr.jammed, jr.t_jam, jr.mass_before_jam
        discharged = float(jr.series["mass_discharged"][-1]) if jr.series["t"].size else 0.0
        write_table(post / "discharge.csv", jr.series)
        if jr.arch is not None:
            a = jr.arch
            arch_n = int(a.ids.size)
            write_table(post / "arch.csv", {"id": a.ids, "x": a.positions[:, 0],
                                            "y": a.positions[:, 1], "z": a.positions[:, 2],
                                            "radius": a.radii})
            fr = jr.frame
            pos, rad = fr.positions(), fr.radius(dp)      # type: ignore[union-attr]
            near = np.abs(pos[:, 1] - y0) < 10 * dp
            plot_arch(pos[near], rad[near], a, op, post / "arch.png")
        if not jammed:
            before = discharged
    except (FileNotFoundError, KeyError, ValueError) as exc:
        status = "failed" if status != "failed" else status
        print(f"{spec.name}: analysis failed: {exc}", file=sys.stderr)
    row = balance_row(flow)
    last = {k: (float(v[row]) if v.size else 0.0) for k, v in flow.items()}
    last["t"] = float(flow["t"][-1]) if "t" in flow and flow["t"].size else 0.0
    m_in = last.get("m_inserted", 0.0)
    bal = (m_in - last.get("m_domain", 0.0) - last.get("m_removed", 0.0)) / m_in if m_in else 0.0
    return RunResult(spec.treatment, spec.ratio, spec.seed, status, bool(jammed), t_jam,
                     float(before), float(discharged), m_in, int(last.get("n_inserted", 0)),
                     int(last.get("n_atoms", 0)), int(last.get("n_removed", 0)), float(bal),
                     arch_n, max_overlap(folder, dp), last.get("t", 0.0), 0.0,
                     str(folder))


def balance_row(flow: dict[str, np.ndarray]) -> int:
    """The record to take the mass balance from: the last one whose outlet count did not
    change since the record before. LIGGGHTS' massflow/mesh counts a particle on the step it
    crosses and deletes it on a later one, so a record printed on a crossing step holds that
    particle twice, in the domain and removed (seen: 5 + 146 of 150 inserted)."""
    n = flow.get("n_removed")
    if n is None or n.size < 2:
        return -1
    same = np.nonzero(n[1:] == n[:-1])[0]
    return int(same[-1] + 1) if same.size else -1


# ---------------------------------------------------------------- statistics
def wilson(k: int, n: int, z: float = 1.0) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (z = 1: 68 %)."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    den = 1 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (max(0.0, c - h), min(1.0, c + h))


def logistic_fit(x: np.ndarray, y: np.ndarray, iters: int = 100) -> tuple[float, float] | None:
    """ML fit of P(y=1|x) = 1/(1 + exp((x - xc)/s)); None when the data separate or are flat."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if y.min() == y.max():
        return None
    if x[y == 1].max() < x[y == 0].min():      # perfect separation: no finite scale
        return None
    xm, xs = float(x.mean()), float(x.std()) or 1.0
    X = np.column_stack([np.ones_like(x), (x - xm) / xs])   # logit P = b0 + b1 (x - xm)/xs

    def loglik(b: np.ndarray) -> float:
        z = X @ b
        return float(np.sum(y * z - np.logaddexp(0.0, z)))

    b = np.zeros(2)
    for _ in range(iters):                       # Newton with step halving (IRLS)
        p = 1 / (1 + np.exp(-np.clip(X @ b, -500, 500)))
        W = p * (1 - p) + 1e-12
        step = np.linalg.solve(X.T @ (W[:, None] * X), X.T @ (y - p))
        f0, lam = loglik(b), 1.0
        while loglik(b + lam * step) < f0 - 1e-12 and lam > 1e-6:
            lam *= 0.5
        b = b + lam * step
        if np.max(np.abs(lam * step)) < 1e-10:
            break
    b = np.array([b[0] - b[1] * xm / xs, b[1] / xs])
    if b[1] >= 0:
        return None
    return float(-b[0] / b[1]), float(-1 / b[1])


def critical_ratio(x: np.ndarray, y: np.ndarray, n_boot: int = 400,
                   seed: int = 1) -> dict[str, object]:
    """x_c where P crosses 0.5, with its uncertainty from the seed count."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.size == 0:
        return {"x_c": None, "method": "no runs"}
    if y.min() == y.max():
        return {"x_c": None, "method": "all clogged" if y[0] else "none clogged",
                "range": [float(x.min()), float(x.max())]}
    fit = logistic_fit(x, y)
    if fit is None:
        lo, hi = float(x[y == 1].max()), float(x[y == 0].min())
        return {"x_c": 0.5 * (lo + hi), "uncertainty": 0.5 * (hi - lo),
                "method": "separation midpoint"}
    rng = np.random.default_rng(seed)
    ux = np.unique(x)
    boots = []
    for _ in range(n_boot):
        xs, ys = [], []
        for u in ux:
            yy = y[x == u]
            ys.append(rng.choice(yy, yy.size))
            xs.append(np.full(yy.size, u))
        xs_, ys_ = np.concatenate(xs), np.concatenate(ys)
        f = logistic_fit(xs_, ys_)
        if f is None and ys_.min() != ys_.max():
            lo, hi = xs_[ys_ == 1].max(), xs_[ys_ == 0].min()
            if lo < hi:
                boots.append(0.5 * (lo + hi))
        elif f is not None:
            boots.append(f[0])
    xc, s = fit
    unc = float(np.std(boots)) if len(boots) > 1 else float("nan")
    return {"x_c": xc, "scale": s, "uncertainty": unc, "n_bootstrap": len(boots),
            "method": "logistic ML, bootstrap over seeds"}


def _write_csv(path: Path, rows: list[dict]) -> None:
    import csv
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else f"{v:.6g}" if isinstance(v, float) else v)
                        for k, v in r.items()})


def summarise(results: Sequence[RunResult], out: Path) -> dict[str, object]:
    """runs.csv, summary.csv, critical.json, clogging.png."""
    out.mkdir(parents=True, exist_ok=True)
    ok = [r for r in results if r.status != "failed"]
    if results:
        def rel(folder: str) -> str:          # no machine paths in the results
            try:
                return str(Path(folder).resolve().relative_to(out.resolve()))
            except ValueError:
                return folder
        _write_csv(out / "runs.csv", [dict(asdict(r), folder=rel(r.folder)) for r in results])
    rows: dict[str, list] = {k: [] for k in ("treatment", "ratio", "n_runs", "n_jammed", "P",
                                             "P_lo", "P_hi", "mass_before_jam_mean",
                                             "mass_discharged_mean", "n_failed")}
    crit: dict[str, object] = {}
    for tr in TREATMENTS:
        rs = [r for r in ok if r.treatment == tr]
        if not rs:
            continue
        for ratio in sorted({r.ratio for r in rs}):
            g = [r for r in rs if r.ratio == ratio]
            k = sum(r.jammed for r in g)
            lo, hi = wilson(k, len(g))
            jm = [r.mass_before_jam for r in g if r.jammed]
            rows["treatment"].append(tr); rows["ratio"].append(ratio)
            rows["n_runs"].append(len(g)); rows["n_jammed"].append(k)
            rows["P"].append(k / len(g)); rows["P_lo"].append(lo); rows["P_hi"].append(hi)
            rows["mass_before_jam_mean"].append(float(np.mean(jm)) if jm else np.nan)
            rows["mass_discharged_mean"].append(float(np.mean([r.mass_discharged for r in g])))
            rows["n_failed"].append(sum(1 for r in results if r.treatment == tr
                                        and r.ratio == ratio and r.status == "failed"))
        crit[tr] = critical_ratio(np.array([r.ratio for r in rs]),
                                  np.array([1.0 if r.jammed else 0.0 for r in rs]))
    table = {k: np.array(v, dtype=object if k == "treatment" else float) for k, v in rows.items()}
    if rows["treatment"]:
        _write_csv(out / "summary.csv", [dict(zip(rows, v)) for v in zip(*rows.values())])
    write_json(out / "critical.json", crit)
    _plot(table, crit, out / "clogging.png")
    return crit


def _plot(table: dict[str, np.ndarray], crit: dict[str, object], path: Path) -> None:
    if not len(table.get("treatment", [])):
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for i, tr in enumerate(TREATMENTS):
        m = table["treatment"] == tr
        if not m.any():
            continue
        x, P = table["ratio"][m].astype(float), table["P"][m].astype(float)
        err = np.vstack([P - table["P_lo"][m].astype(float), table["P_hi"][m].astype(float) - P])
        a1.errorbar(x, P, yerr=err, marker="o", capsize=3, color=f"C{i}", label=tr)
        c = crit.get(tr, {})
        if isinstance(c, dict) and c.get("x_c") is not None:
            a1.axvline(c["x_c"], color=f"C{i}", ls=":", lw=1)
        a2.plot(x, table["mass_before_jam_mean"][m].astype(float) * 1e3, "o-", color=f"C{i}",
                label=f"{tr}: before clogging")
        a2.plot(x, table["mass_discharged_mean"][m].astype(float) * 1e3, "s--", color=f"C{i}",
                alpha=0.5, label=f"{tr}: all runs")
    a1.axhline(0.5, color="0.5", lw=0.8)
    a1.set_xlabel("opening / d_p"); a1.set_ylabel("clogging probability"); a1.legend()
    a2.set_xlabel("opening / d_p"); a2.set_ylabel("mean mass discharged [g]"); a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def load_results(out: Path) -> list[RunResult]:
    res = []
    for f in sorted((out / "runs").glob("*/*/result.json")):
        res.append(RunResult(**json.loads(f.read_text())))
    return res


def specs_from(a: argparse.Namespace) -> list[RunSpec]:
    sets = []
    for s in a.set or []:
        lhs, v = s.split("=", 1)
        f, e = lhs.split(":", 1)
        sets.append((f, e, v))
    return [RunSpec(t, r, k, a.dimension, a.end_time, sets)
            for t, r, k in itertools.product(a.treatments, a.ratios, range(a.seed0,
                                                                         a.seed0 + a.seeds))]


def run_sweep(specs: Sequence[RunSpec], out: Path, case: Path = DEFAULT_CASE, jobs: int = 2,
              window: float = 0.3, min_upstream: int = 2) -> list[RunResult]:
    """Run every spec, ``jobs`` at a time (each run is one serial process), and summarise."""
    env = _env()
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool, \
            ProgressBar(len(specs), "sweep runs") as bar:
        futures = [pool.submit(execute, s, case, out, env, window, min_upstream) for s in specs]
        for _ in as_completed(futures):
            bar.update()
        results = [f.result() for f in futures]
    summarise(results, out)
    return results


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.sweep", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--case", type=Path, default=DEFAULT_CASE)
    p.add_argument("--treatments", nargs="+", choices=TREATMENTS, default=["dry"])
    p.add_argument("--ratios", nargs="+", type=float, default=[2, 3, 4, 5, 6])
    p.add_argument("--seeds", type=int, default=4, help="runs per ratio")
    p.add_argument("--seed0", type=int, default=0, help="first seed index")
    p.add_argument("--dimension", type=int, choices=[2, 3], default=2)
    p.add_argument("--end-time", type=float, default=3.0, help="time limit of a run [s]")
    p.add_argument("--window", type=float, default=0.3, help="quiet time confirming a clog [s]")
    p.add_argument("--min-upstream", type=int, default=2)
    p.add_argument("--jobs", type=int, default=2, help="runs at a time")
    p.add_argument("--set", action="append", metavar="FILE:ENTRY=VALUE",
                   help="extra dictionary setting of every run (repeatable)")
    p.add_argument("--out", type=Path, default=DEFAULT_CASE / "post" / "sweep")
    p.add_argument("--slurm", type=int, metavar="INDEX", help="run only spec INDEX of the list")
    p.add_argument("--count", action="store_true", help="print the number of runs and exit")
    p.add_argument("--collect", action="store_true", help="only summarise runs already there")
    a = p.parse_args(argv)
    specs = specs_from(a)
    if a.count:
        print(len(specs))
        return 0
    if a.collect:
        crit = summarise(load_results(a.out), a.out)
    elif a.slurm is not None:
        execute(specs[a.slurm], a.case.resolve(), a.out.resolve(), _env(), a.window,
                a.min_upstream)
        return 0
    else:
        results = run_sweep(specs, a.out.resolve(), a.case.resolve(), a.jobs, a.window,
                            a.min_upstream)
        crit = summarise(results, a.out)
    print(json.dumps(crit, indent=1, default=float))
    print(a.out / "summary.csv")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
