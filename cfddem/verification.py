"""A verification case's run against its analytic or published reference: a CSV and a PNG.

``python -m cfddem.verification CASE [--case DIR] [--out DIR]``

CASE is one of the ``cases/verification`` scenes; every one of their Allruns ends with this
(``verificationReport`` in ``etc/caseFunctions``). The parameters are read from the case's own
dictionaries, the references are the functions the tests use:

* ``settlingSphere``: the velocity history against the Schiller–Naumann ODE
  (:mod:`cfddem.settling`); columns ``t [s]``, ``v_run [m/s]``, ``v_reference [m/s]``.
* ``ergunBed``: the cross-section mean pressure along the bed against Ergun's line
  (:mod:`cfddem.ergun`); ``z [m]``, ``p_run [Pa]``, ``p_reference [Pa]``.
* ``lubricationPair``: the approach speed against the gap, Stokes lubrication
  (:mod:`cfddem.lubrication`); ``t [s]``, ``gap [m]``, ``v_run [m/s]``, ``v_reference [m/s]``.
* ``fluidizedBed``: the frictional pressure drop against the bed's buoyant weight and the bed's
  void fraction against Richardson–Zaki (:mod:`cfddem.fluidbed`), per bed sample, averaged
  over t ≥ 0.2 s (the second half of a shorter run);
  ``t [s]``, ``dP_run [Pa]``, ``dP_reference [Pa]``, ``eps_run``, ``eps_reference``.
* ``homogeneousSettling``: the mean slip velocity of a periodic suspension against the drag
  law's force balance and Richardson–Zaki with Garside & Al-Dibouni's exponent
  (:mod:`cfddem.homogeneous`); ``t [s]``, ``slip_run [m/s]``, ``slip_drag_law [m/s]``,
  ``slip_richardson_zaki [m/s]``.
* ``confinedSphere``: each run of ``run/results.txt`` against the reference the Allrun wrote
  there, Haberman–Sayre or the standard drag curve (:mod:`cfddem.dragcoefficient`); ``regime``,
  ``method``, ``n``, ``cells``, ``Cd_run``, ``Cd_reference``, ``error``.

Written to ``post/verification.csv`` (``run/`` for confinedSphere), the summary as ``# key:
value`` lines above the columns, and ``verification.png`` beside it; the summary is printed.
(``uniformChute`` writes its own, ``post/uniform.csv`` and ``post/uniform.png``.)
"""
from __future__ import annotations

import argparse
import csv
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from . import diagnostics, homogeneous
from .closures import ergun_gradient
from .ergun import lattice_void_fraction
from .fluidbed import (
    bed_void_fraction,
    buoyant_weight_per_area,
    evaluate,
    read_bed_height,
    read_inlet_pressure,
    richardson_zaki,
)
from .lubrication import approach_speed
from .settling import schiller_naumann_ode, settling_errors
from .tables import write_table

CP, TP = "constant/couplingProperties", "constant/transportProperties"
STOPPED = 0.05       # lubricationPair: compared while the reference speed is above this times
                     # v0; past it the pair has (nearly) stopped and the relative error is noise
BED_SETTLED = 0.2    # fluidizedBed: s after which the bed has expanded (its test's T_FROM)
BED_SMOOTHING = 50   # fluidizedBed figure: bed samples in the running mean of the pressure drop


def entry(case: Path, file: str, *keys: str):
    """One dictionary entry of the case (foamlib)."""
    from foamlib import FoamFile
    v = FoamFile(case / file)
    for k in keys:
        v = v[k]
    return v


def _number(case: Path, file: str, *keys: str) -> float:
    return float(entry(case, file, *keys))


def _gravity(case: Path) -> float:
    return float(np.linalg.norm(np.asarray(entry(case, "constant/g", "value"), float)))


def _inlet_velocity(case: Path) -> float:
    v = np.asarray(entry(case, "0/U", "boundaryField", "inlet", "value"), float)
    return float(np.linalg.norm(v.reshape(-1, 3)[0]))


def _figure(ncols: int = 1):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, ncols, figsize=(5.5 * ncols, 4.2))
    return plt, fig, np.atleast_1d(axes)


def _save(plt, fig, path: Path) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def settling_sphere(case: Path, out: Path) -> dict[str, object]:
    d, rho_p = _number(case, CP, "dem", "variables", "dp"), _number(case, CP, "dem", "variables",
                                                                   "rhop")
    rho_f, nu = _number(case, TP, "rho"), _number(case, TP, "nu")
    data = np.loadtxt(case / "dem/out/particle.txt", comments="#", ndmin=2)
    t_run, v_run = data[:, 0], -data[:, 1]
    ref = schiller_naumann_ode(d, rho_p, rho_f, nu, float(t_run[-1]), g=_gravity(case))
    t, v, ut = ref
    # a case set up for other physics (no gravity, a rising particle) has no settling reference
    terminal, history = settling_errors(t_run, v_run, ref) if ut > 0 else (np.nan, np.nan)
    summary = {"u_t run [m/s]": float(v_run[-1]), "u_t reference [m/s]": ut,
               "terminal error": terminal, "history error (of u_t)": history,
               "reference": "Schiller-Naumann ODE (cfddem.settling)"}
    write_table(out / "verification.csv", {"t [s]": t_run, "v_run [m/s]": v_run,
                                            "v_reference [m/s]": np.interp(t_run, t, v)}, summary)
    plt, fig, (ax,) = _figure()
    ax.plot(t, v, "k-", lw=1, label="Schiller–Naumann ODE")
    ax.plot(t_run, v_run, "o", ms=3, mfc="none", label="vansDemFoam")
    ax.axhline(ut, color="0.6", ls=":", lw=1, label=f"u_t = {ut:.4f} m/s")
    ax.set_xlabel("t [s]"); ax.set_ylabel("settling velocity [m/s]")
    ax.set_title(f"settlingSphere: d = {d:g} m, history error {100 * history:.2f} % of u_t")
    ax.legend()
    _save(plt, fig, out / "verification.png")
    return summary | {"line": f"u_t {v_run[-1]:.4f} m/s (run) vs {ut:.4f} m/s (Schiller-Naumann "
                              f"ODE), history error {100 * history:.2f} % of u_t"}


def ergun_bed(case: Path, out: Path) -> dict[str, object]:
    from .foam import cell_centres, read_field
    d = _number(case, CP, "dem", "variables", "dp")
    rho, nu = _number(case, TP, "rho"), _number(case, TP, "nu")
    length = _number(case, "system/blockMeshDict", "L")
    eps = lattice_void_fraction(d, length / _number(case, CP, "dem", "variables", "nLayers"))
    U = _inlet_velocity(case) * eps                 # the inlet gives the interstitial velocity
    z_cells = cell_centres(case)[:, 2]
    p_cells = rho * read_field(case, "p")            # the solver's p is kinematic
    z, inv = np.unique(np.round(z_cells, 12), return_inverse=True)
    p = np.bincount(inv, p_cells) / np.bincount(inv)
    grad_ref = ergun_gradient(U, eps, d, rho, nu)
    dp_run = -np.polyfit(z, p, 1)[0] * length
    dp_ref = grad_ref * length
    err = (dp_run - dp_ref) / dp_ref
    summary = {"dP run [Pa]": dp_run, "dP reference [Pa]": dp_ref, "error": err,
               "superficial velocity [m/s]": U, "void fraction (lattice)": eps,
               "reference": "Ergun (cfddem.ergun), p = 0 at the outlet"}
    write_table(out / "verification.csv", {"z [m]": z, "p_run [Pa]": p,
                                            "p_reference [Pa]": grad_ref * (length - z)}, summary)
    plt, fig, (ax,) = _figure()
    zz = np.linspace(0, length, 50)
    ax.plot(zz * 1e3, grad_ref * (length - zz), "k-", lw=1, label="Ergun")
    ax.plot(z * 1e3, p, "o", label="vansDemFoam (cross-section mean)")
    ax.set_xlabel("z [mm]"); ax.set_ylabel("p [Pa]")
    ax.set_title(f"ergunBed: U = {U:.3g} m/s, ε = {eps:.4f}, ΔP error {100 * err:+.2f} %")
    ax.legend()
    _save(plt, fig, out / "verification.png")
    return summary | {"line": f"dP {dp_run:.4g} Pa (run) vs {dp_ref:.4g} Pa (Ergun), error "
                              f"{100 * err:+.2f} %"}


def lubrication_pair(case: Path, out: Path) -> dict[str, object]:
    var = ("dem", "variables")
    d, rho_p = _number(case, CP, *var, "dp"), _number(case, CP, *var, "rhop")
    v0, h0 = _number(case, CP, *var, "v0"), _number(case, CP, *var, "gap0")
    hc = _number(case, CP, "forceModels", "lubrication", "cutoff") * d / 4
    rho_f, nu = _number(case, TP, "rho"), _number(case, TP, "nu")
    t, h, v = np.loadtxt(case / "dem/out/pair.txt", comments="#", unpack=True, ndmin=2)
    v_ref = approach_speed(h, v0, h0, hc, d, rho_p, rho_f, nu)
    moving = v_ref > STOPPED * v0
    err = float(np.max(np.abs(v[moving] - v_ref[moving])) / v0)
    summary = {f"max error (of v0, while v > {STOPPED:g} v0)": err, "min gap [m]": float(h.min()),
               "v0 [m/s]": v0, "h0 [m]": h0, "h_c [m]": hc,
               "reference": "Stokes lubrication (cfddem.lubrication)"}
    write_table(out / "verification.csv", {"t [s]": t, "gap [m]": h, "v_run [m/s]": v,
                                            "v_reference [m/s]": v_ref}, summary)
    plt, fig, (ax,) = _figure()
    hh = np.geomspace(h.min(), h0, 200)
    ax.semilogx(hh, approach_speed(hh, v0, h0, hc, d, rho_p, rho_f, nu), "k-", lw=1,
                label="Stokes lubrication")
    ax.semilogx(h, v, "o", ms=3, mfc="none", markevery=max(1, len(h) // 80),
                label="vansDemFoam")
    ax.set_xlabel("surface gap h [m]"); ax.set_ylabel("approach speed [m/s]")
    ax.set_title(f"lubricationPair: max error {100 * err:.2f} % of v0")
    ax.legend()
    _save(plt, fig, out / "verification.png")
    return summary | {"line": f"approach speed within {100 * err:.2f} % of v0 of Stokes "
                              f"lubrication, min gap {h.min():.3g} m"}


def _particle_count(case: Path) -> int:
    """The DEM's particle count at the last coupling step (libcoupling's diagnostics table)."""
    atoms = diagnostics.table(case)["demAtoms"]
    if not len(atoms):
        raise ValueError(f"{diagnostics.root(case)}: no coupling step in the table")
    return int(atoms[-1])


def fluidized_bed(case: Path, out: Path) -> dict[str, object]:
    """Averages over t >= 0.2 s (after the transient), or the second half of a shorter run."""
    var = ("dem", "variables")
    bed = dict(n=_particle_count(case), d=_number(case, CP, *var, "dp"),
               rho_p=_number(case, CP, *var, "rhop"), rho_f=_number(case, TP, "rho"),
               nu=_number(case, TP, "nu"), width=_number(case, "system/blockMeshDict", "W"),
               length=_number(case, "system/blockMeshDict", "L"), U=_inlet_velocity(case),
               dt_dem=_number(case, CP, "dem", "timeStep"))
    g = _gravity(case)
    tb, zc = read_bed_height(case, bed["dt_dem"])
    t_from = min(BED_SETTLED, 0.5 * float(tb[-1]))
    r = evaluate(case, t_from=t_from, g=g, **bed)
    area = bed["width"] ** 2
    eps = bed_void_fraction(zc, bed["n"], bed["d"], area)
    # the inlet pressure (every fluid step) averaged over each bed sample's interval
    tp, p = read_inlet_pressure(case)
    dp = bed["rho_f"] * (p - g * bed["length"])
    k = np.clip(np.searchsorted(tb, tp), 0, len(tb) - 1)
    n_in = np.bincount(k, minlength=len(tb))
    dp_b = np.where(n_in > 0, np.bincount(k, dp, minlength=len(tb)) / np.maximum(n_in, 1),
                    np.nan)
    dp_ref = buoyant_weight_per_area(bed["n"], bed["d"], bed["rho_p"], bed["rho_f"], area, g)
    eps_rz = richardson_zaki(bed["d"], bed["rho_p"], bed["rho_f"], bed["nu"], bed["U"], g)[0]
    summary = {f"dP_fr run [Pa] (t >= {t_from:g} s)": r["dp_fr"], "dP_fr reference [Pa]": dp_ref,
               "dP_fr error": r["dp_error"], "dP_fr standard error [Pa]": r["dp_sem"],
               f"eps run (t >= {t_from:g} s)": r["eps_bed"], "eps reference": eps_rz,
               "eps error": r["eps_error"], "particles": bed["n"],
               "reference": "buoyant weight per area; Richardson-Zaki with Khan-Richardson n "
                            "(cfddem.fluidbed)"}
    write_table(out / "verification.csv", {
        "t [s]": tb, "dP_run [Pa]": dp_b, "dP_reference [Pa]": np.full_like(tb, dp_ref),
        "eps_run": eps, "eps_reference": np.full_like(tb, eps_rz)}, summary)
    plt, fig, (a1, a2) = _figure(2)
    ok = np.isfinite(dp_b)
    w = np.ones(BED_SMOOTHING)
    smooth = (np.convolve(np.where(ok, dp_b, 0), w, "same")
              / np.maximum(np.convolve(ok.astype(float), w, "same"), 1))
    step = 1e3 * float(np.median(np.diff(tb)))
    a1.plot(tb, dp_b, "-", lw=0.5, color="C0", alpha=0.35, label=f"run, {step:.3g} ms means")
    a1.plot(tb, smooth, "-", lw=1.2, color="C0", label=f"run, {BED_SMOOTHING * step:.3g} ms running mean")
    a1.axhline(dp_ref, color="k", lw=1, label=f"buoyant weight / A = {dp_ref:.1f} Pa")
    a1.axhline(r["dp_fr"], color="C0", ls="--", lw=1,
               label=f"run, mean t ≥ {t_from:g} s: {r['dp_fr']:.1f} Pa")
    a1.set_xlabel("t [s]"); a1.set_ylabel("frictional pressure drop [Pa]")
    a1.set_ylim(0, 2.5 * dp_ref); a1.legend(fontsize=8)
    a2.plot(tb, eps, "-", color="C1", label="run (bed height 2 z_cm)")
    a2.axhline(eps_rz, color="k", lw=1, label=f"Richardson–Zaki {eps_rz:.3f}")
    a2.set_xlabel("t [s]"); a2.set_ylabel("bed void fraction [-]"); a2.legend(fontsize=8)
    fig.suptitle(f"fluidizedBed: ΔP error {100 * r['dp_error']:.1f} %, "
                 f"ε error {100 * r['eps_error']:.1f} %")
    _save(plt, fig, out / "verification.png")
    return summary | {"line": f"dP_fr {r['dp_fr']:.2f} Pa (run) vs {dp_ref:.2f} Pa (buoyant "
                              f"weight), error {100 * r['dp_error']:.1f} %; eps {r['eps_bed']:.3f}"
                              f" vs {eps_rz:.3f} (Richardson-Zaki), {100 * r['eps_error']:.1f} %"}


def homogeneous_settling(case: Path, out: Path) -> dict[str, object]:
    """The mean slip over the second half of the run against the drag law's homogeneous
    suspension and Richardson-Zaki / Garside & Al-Dibouni (:mod:`cfddem.homogeneous`)."""
    r = homogeneous.evaluate(case)
    t, slip = homogeneous.slip_history(case)
    summary = {"solid fraction": r["phi"], "particles": r["particles"], "drag law": r["drag"],
               "Re_t (isolated bead, drag law)": r["Re_t"], "Re_p (eps slip d/nu)": r["Re_p"],
               f"slip run [m/s] (t >= {r['t_from']:g} s)": r["slip_run"],
               "slip drag law [m/s]": r["slip_drag"], "error vs drag law": r["error_drag"],
               "slip Richardson-Zaki [m/s]": r["slip_rz"], "n Garside-Al-Dibouni": r["n"],
               "deviation from Richardson-Zaki": r["error_rz"], "ranks": r["ranks"],
               "reference": "drag = buoyant weight (formulation B); u_t eps^(n-1), n Garside & "
                            "Al-Dibouni, u_t of the drag law at eps = 1 (cfddem.homogeneous)"}
    write_table(out / "verification.csv", {
        "t [s]": t, "slip_run [m/s]": slip,
        "slip_drag_law [m/s]": np.full_like(t, r["slip_drag"]),
        "slip_richardson_zaki [m/s]": np.full_like(t, r["slip_rz"])}, summary)
    plt, fig, (ax,) = _figure()
    ax.plot(t, slip, "-", color="C0", label="vansDemFoam")
    ax.axhline(r["slip_drag"], color="k", lw=1, label=f"{r['drag']}: drag = buoyant weight")
    ax.axhline(r["slip_rz"], color="C3", ls="--", lw=1,
               label=f"Richardson–Zaki, n = {r['n']:.3f} (Garside–Al-Dibouni)")
    ax.axvline(r["t_from"], color="0.6", ls=":", lw=1)
    ax.set_xlabel("t [s]"); ax.set_ylabel("mean slip velocity [m/s]"); ax.legend(fontsize=8)
    ax.set_title(f"homogeneousSettling: φ = {r['phi']:.2f}, Re_t = {r['Re_t']:.3g}")
    _save(plt, fig, out / "verification.png")
    return summary | {"line": f"phi {r['phi']:.3f}, Re_t {r['Re_t']:.3g}: slip {r['slip_run']:.5g}"
                              f" m/s (run) vs {r['slip_drag']:.5g} m/s ({r['drag']} force "
                              f"balance), error {100 * r['error_drag']:+.3f} %; Richardson-Zaki "
                              f"{r['slip_rz']:.5g} m/s, deviation {100 * r['error_rz']:+.1f} %"}


CONFINED_COLUMNS = ["regime", "method", "n", "cells", "wall_s", "Cd_run", "Cd_reference",
                    "error"]


def confined_sphere(case: Path, out: Path) -> dict[str, object]:
    """``case``: the folder of ``results.txt`` (the Allrun's ``run/``)."""
    rows = []
    for line in (case / "results.txt").read_text().splitlines():
        # the Allrun's reference column: cfddem.dragcoefficient's, as the tests use
        reg, method, n, cells, wall, cd, ref = line.split()
        rows.append([reg, method, int(n), int(cells), float(wall), float(cd), float(ref),
                     (float(cd) - float(ref)) / float(ref)])
    with open(out / "verification.csv", "w", newline="") as f:
        f.write("# reference: lowRe Haberman-Sayre (d/D = 0.25, Re_p 0.1); re400 standard drag "
                "curve, Clift-Grace-Weber (unconfined)\n")
        w = csv.writer(f)
        w.writerow(CONFINED_COLUMNS)
        for r in rows:
            w.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in r])
    regimes = sorted({r[0] for r in rows})
    plt, fig, axes = _figure(len(regimes))
    for ax, reg in zip(axes, regimes):
        mine = [r for r in rows if r[0] == reg]
        for k, method in enumerate(sorted({r[1] for r in mine})):
            pts = sorted((r[2], r[5]) for r in mine if r[1] == method)
            ax.plot(*zip(*pts), "o-", color=f"C{k}", label=method)
        ax.axhline(mine[0][6], color="k", lw=1, label=f"reference {mine[0][6]:.4g}")
        ax.set_xlabel("cells per diameter [-]"); ax.set_ylabel("drag coefficient Cd [-]")
        ax.set_title(f"confinedSphere {reg}"); ax.legend(fontsize=8)
    _save(plt, fig, out / "verification.png")
    last = rows[-1]
    return {"line": f"{len(rows)} run(s); last {last[0]} {last[1]} n={last[2]}: Cd {last[5]:.4g}"
                    f" vs {last[6]:.4g}, error {100 * last[7]:+.1f} %"}


REPORTS: dict[str, Callable[[Path, Path], dict[str, object]]] = {
    "settlingSphere": settling_sphere, "ergunBed": ergun_bed,
    "lubricationPair": lubrication_pair, "fluidizedBed": fluidized_bed,
    "confinedSphere": confined_sphere, "homogeneousSettling": homogeneous_settling,
}


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.verification", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("name", choices=sorted(REPORTS), help="the verification case")
    ap.add_argument("--case", type=Path, default=Path("."), help="its folder (default: here)")
    ap.add_argument("--out", type=Path, help="where the CSV and PNG go (default: CASE/post, "
                                             "confinedSphere: CASE)")
    a = ap.parse_args(argv)
    case = a.case.resolve()
    out = a.out or (case if a.name == "confinedSphere" else case / "post")
    out.mkdir(parents=True, exist_ok=True)
    s = REPORTS[a.name](case, out)
    print(f"{a.name}: {s['line']}")
    print(f"{a.name}: compared with its reference in {out / 'verification.csv'}, "
          f"{out / 'verification.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
