"""Set up a chute case (cases/chuteDry, cases/chuteSlurry) from a preset dictionary.

A preset is an OpenFOAM dictionary in the case's ``presets/`` folder::

    mesh                         // cfddem meshes chute key=value ... (cfddem/meshes/README.md)
    {
        length 0.16; width 0.03; exit_ratio 0.417; gate_height 0.011; d_p 1e-3; ...
    }
    "system/controlDict"          { endTime 2; writeInterval 0.5; }
    "constant/couplingProperties" { dem { variables { alphaIn 0.25; } } }

``python -m cfddem.chutecase setup --case DIR --preset NAME``

1. sets every entry of every file block in the case's generated layer (``<file>.preset``,
   which the tracked dictionary includes; ``cfddem.caselayer``), after removing the layer
   of an earlier preset: the tracked files stay as committed;
2. meshes the chute: ``cfddem meshes chute <mesh entries> --case DIR``;
3. writes what the geometry fixes to the same layer, so that no value is typed twice:
   ``constant/g`` (the gravity rotated by the inclination, from ``geometry.json``), the DEM
   variables ``dp b0 hGate chuteLength`` and, where ``0/p`` has an outlet of type
   ``fixedProfile``, the hydrostatic outlet pressure ``p = g_y y`` (kinematic);
4. prints (and writes to ``dem/inflow.json``) the inflow and the dimensionless numbers:
   inflow solid fraction, particle rate, Fr at the gate, b_c/b_0, d_p/b_0, Stokes number.

``--ranks N`` (``./Allrun <preset> parallel N``) decomposes into N ranks instead of the
preset's count, keeping its split: as many cuts across the width as both allow, the rest along
the stream (:func:`decomposition`).

``python -m cfddem.chutecase numbers --case DIR`` prints step 4 for a set-up case.
"""
from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from cfddem.caselayer import (
    apply_preset,
    clean,
    preset_path,
    read,
    read_preset,
    set_entries,
    set_entry,
    to_text,
)
from cfddem.meshes.chute import Chute

PROJECT = Path(__file__).resolve().parents[1]
COUPLING = "constant/couplingProperties"
#: the DEM box is the fluid mesh's grown by this on every side (in.liggghts: variable pad)
DEM_BOX_PAD = 1e-4
#: the fixed wall particles' density over the beads': so heavy that a bead-wall contact has the
#: bead's own effective mass, as against a plane (the restitution e_n of Table 1 holds)
WALL_DENSITY_FACTOR = 1e3


def mesh_args(mesh: Mapping[str, Any]) -> list[str]:
    args = []
    for k, v in mesh.items():
        if v is None or (isinstance(v, str) and v.lower() == "none"):
            args.append(f"{k}=none")
        else:
            args.append(f"{k}={to_text(v)}")
    return args


def wall_particle_args(case: Path, mesh: Mapping[str, Any]) -> list[str]:
    """cfddem meshes options for the contraction walls built of fixed particles of d_w = d_p/2
    (Table 1), when the case's DEM variable ``wallParticles`` is 1."""
    var = read(case / COUPLING).get("dem", {}).get("variables", {})
    flag = var.get("wallParticles", 0)
    if flag not in (0, 1):
        raise ValueError(f"{case / COUPLING}: dem/variables/wallParticles must be 0 or 1, "
                         f"got {flag!r}")
    if flag == 0:
        return []
    d_p = float(mesh.get("d_p", var.get("dp", 1e-3)))
    rho = WALL_DENSITY_FACTOR * float(var["rhop"])
    return ["--wall-particles", "contractionWalls", "--d-w", repr(0.5 * d_p),
            "--wall-density", repr(rho), "--wall-type", "2", "--atom-types", "2",
            "--box-pad", repr(DEM_BOX_PAD)]


def permeable_walls(case: Path, walls: Sequence[str]) -> bool:
    """The case's DEM variable ``permeableWalls`` (default 0): 1 meshes the fluid as the whole
    box, the contraction walls being only the fixed particles, which the fluid sees through
    the void fraction (the paper: "wall permeability in the liquid-solid simulations");
    0 cuts the contraction out of the fluid mesh."""
    var = read(case / COUPLING).get("dem", {}).get("variables", {})
    flag = var.get("permeableWalls", 0)
    if flag not in (0, 1):
        raise ValueError(f"{case / COUPLING}: dem/variables/permeableWalls must be 0 or 1, "
                         f"got {flag!r}")
    if flag == 1 and not walls:
        raise ValueError(f"{case / COUPLING}: dem/variables/permeableWalls 1 needs "
                         "wallParticles 1 (the particles are then the only contraction walls)")
    return flag == 1


#: b_c/b_0 of the fluid mesh with permeable walls: the box (cfddem meshes needs b_c < b_0)
BOX_EXIT_RATIO = 0.999

#: characters of cfddem meshes' output a failure shows (the whole of it is in log.meshes)
OUTPUT_TAIL = 2000


def fluid_box(mesh: Mapping[str, Any]) -> dict[str, Any]:
    """The mesh entries of the permeable-walls fluid mesh: the box, with the contraction's
    stations kept so the cells align with it; past wedges a straight exit of the box's near-full
    width (a wedge's back face of (1 - BOX_EXIT_RATIO) b_0 / 2 would be a sliver of cells)."""
    box = {**mesh, "exit_ratio": BOX_EXIT_RATIO}
    if str(mesh.get("exit", "")).lower() == "wedges":
        box["exit"] = "straight"
    return box


def _meshes(args: list[str], log: Path) -> None:
    """``cfddem meshes <args>``, by this interpreter (the package's own command)."""
    print("  " + " ".join(args))
    proc = subprocess.run([sys.executable, "-m", "cfddem.meshes", *args], capture_output=True,
                          text=True)
    with log.open("a") as f:
        f.write(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"cfddem meshes failed (exit {proc.returncode}), see {log}:\n"
                           f"{(proc.stdout + proc.stderr)[-OUTPUT_TAIL:]}")


def make_mesh(case: Path, mesh: Mapping[str, Any]) -> dict:
    walls = wall_particle_args(case, mesh)
    log = case / "log.meshes"
    log.write_text("")
    make = ["chute"]
    if permeable_walls(case, walls):
        # the fluid: the box (its STLs aside); the DEM's walls, wall particles and geometry:
        # the contraction, meshed in a scratch case whose fluid mesh is dropped
        import tempfile
        _meshes([*make, *mesh_args(fluid_box(mesh)), "--case", str(case),
                 "--dem-dir", str(case / "dem/fluidBox")], log)
        with tempfile.TemporaryDirectory(prefix="chute-walls-") as tmp:
            _meshes([*make, *mesh_args(mesh), "--case", tmp, "--dem-dir",
                     str(case / "dem/mesh"), "--no-check", *walls], log)
    else:
        _meshes([*make, *mesh_args(mesh), "--case", str(case), *walls], log)
    return json.loads((case / "dem/mesh/geometry.json").read_text())


def write_gravity(case: Path, g: Sequence[float]) -> None:
    set_entry(case / "constant/g", "value", [float(x) for x in g])


def sync_geometry(case: Path, geo: Mapping[str, Any]) -> None:
    par = geo["parameters"]
    write_gravity(case, geo["gravity"])
    gate = par["gate_height"] if par["gate_height"] is not None else par["height"]
    # the side walls are the planes x = +-b0/2 unless a narrower exit section follows the
    # contraction (then they are STL faces); past wedges the channel is at b0 again
    chute = Chute(**par)                          # the geometry's own derived positions
    end = chute.z_contraction_end
    side_planar = 1 if chute.side_walls_planar else 0
    values = {"dp": chute.d_p, "b0": chute.width, "hGate": gate,
              "chuteLength": chute.length, "sidePlanar": side_planar,
              "contractionStart": chute.z_contraction_start, "contractionEnd": end,
              "bc": chute.exit_width}
    set_entries(case / COUPLING, {f"dem/variables/{k}": v if isinstance(v, int) else float(v)
                                  for k, v in values.items()})
    p0 = case / "0/p"
    if p0.is_file():
        outlet = read(p0).get("boundaryField", {}).get("outlet", {})
        if outlet.get("type") == "fixedProfile":
            # kinematic hydrostatic pressure on the outlet plane: p = g_y y (p = 0 at the floor)
            gy = float(geo["gravity"][1])
            set_entries(p0, {"boundaryField/outlet/profile": f"polynomial (({gy!r} 1))",
                             "boundaryField/outlet/direction": "(0 1 0)",
                             "boundaryField/outlet/origin": 0})


def numbers(case: Path) -> dict[str, float]:
    """Inflow and dimensionless numbers of a set-up case."""
    geo = json.loads((case / "dem/mesh/geometry.json").read_text())
    cp = read(case / COUPLING)
    var = cp["dem"]["variables"]
    par = geo["parameters"]
    dp, rhop = float(par["d_p"]), float(var["rhop"])
    b0, ratio = float(par["width"]), float(par["exit_ratio"])
    h = float(par["gate_height"] if par["gate_height"] is not None else par["height"])
    uin, alpha_in = float(var["Uin"]), float(var["alphaIn"])
    vp = math.pi / 6 * dp**3
    q = alpha_in * uin * b0 * h                       # solid volume flux [m3/s]
    g = math.sqrt(sum(float(x)**2 for x in geo["gravity"]))
    out = {
        "alpha_in": alpha_in, "U_in": uin, "Q_p": q, "particle_rate": q / vp,
        "mass_rate": q * rhop, "Q_p_over_Vb": q / float(geo["exact"]["volume"]),
        "Fr_gate": uin / math.sqrt(g * h), "b_c/b_0": ratio, "d_p/b_0": dp / b0,
        "h_gate/d_p": h / dp, "inclination": float(par["inclination"]),
    }
    mode = str(cp.get("mode", "coupled"))
    if mode != "dry":
        tp = read(case / "constant/transportProperties")
        rhof, nu = float(tp["rho"]), float(tp["nu"])
        tau_p = rhop * dp**2 / (18 * rhof * nu)       # Stokes relaxation time
        out["Stokes"] = tau_p * uin / dp              # St = tau_p U_in / d_p
        out["Re_p"] = uin * dp / nu
        out["density_ratio"] = rhop / rhof
    # the DEM contact: normal contact time and the overlap at the inflow speed (particle-wall)
    kn = float(var["kn"])
    mp = rhop * vp
    out["t_contact_wall"] = math.pi * math.sqrt(mp / kn)
    out["overlap_at_U_in/r"] = uin * math.sqrt(mp / kn) / (dp / 2)
    return out


DECOMPOSE = "system/decomposeParDict"
# the entries a continued run takes from its preset again (an extended endTime, a closer
# writeInterval); everything else stays as the run was set up, or the checkpoint would not match
RUN_CONTROL = "system/controlDict"


def decomposition(split: Sequence[int], ranks: int) -> list[int]:
    """The preset's ``simple`` split ``(nx ny nz)`` brought to ``ranks`` subdomains: the cuts
    across the width (x) and depth (y) it has, as far as ``ranks`` divides by them, the rest
    along the stream (z). Across the width is what the preset chose where the stream fills the
    chute from its inlet (LIGGGHTS 3.8 does not rebalance: cases/chuteDry/README.md)."""
    if ranks < 1:
        raise ValueError(f"--ranks {ranks}: at least 1")
    nx = math.gcd(int(split[0]), ranks)
    ny = math.gcd(int(split[1]), ranks // nx)
    return [nx, ny, ranks // (nx * ny)]


def set_ranks(case: Path, ranks: int) -> list[int]:
    """numberOfSubdomains and coeffs/n of the case's decomposeParDict (its layer) for ``ranks``."""
    file = case / DECOMPOSE
    n = decomposition(read(file).get("coeffs", {}).get("n", [1, 1, ranks]), ranks)
    set_entries(file, {"numberOfSubdomains": ranks, "coeffs/n": n})
    return n


def subdomains(case: Path, preset_name: str) -> int:
    """The ranks a preset asks for: its decomposeParDict's numberOfSubdomains, else the case's."""
    block = read_preset(preset_path(case, preset_name)).get(DECOMPOSE, {})
    n = block.get("numberOfSubdomains", read(case / DECOMPOSE).get("numberOfSubdomains"))
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"no numberOfSubdomains of at least 1 in {preset_name} nor in "
                         f"{case / DECOMPOSE} (got {n!r})")
    return n


def check_run_length(case: Path) -> None:
    """A fresh run must reach its first coupling step: an endTime below deltaT (one coupling
    interval, 0.01 s in mode dry) ran no step and ended without writing anything."""
    control = read(case / RUN_CONTROL)
    end, dt = float(control["endTime"]), float(control["deltaT"])
    if end < dt * (1 - 1e-9):
        raise ValueError(f"{case / RUN_CONTROL}: endTime {end:g} is shorter than one coupling "
                         f"interval (deltaT {dt:g} = dem/timeStep x dem/stepsPerCoupling in "
                         f"{COUPLING}): no step would run")


def setup(case: Path, preset_name: str, ranks: int | None = None) -> dict[str, float]:
    case = case.resolve()
    path = preset_path(case, preset_name)
    preset = read_preset(path)
    print(f"preset {path.name} ({path}):")
    clean(case)                        # the layer of an earlier preset goes
    apply_preset(case, {k: v for k, v in preset.items() if k != "mesh"}, source=str(path))
    if ranks is not None:
        n = set_ranks(case, ranks)
        print(f"  {DECOMPOSE}: {ranks} ranks, simple ({' '.join(map(str, n))}) (--ranks)")
    check_run_length(case)
    geo = make_mesh(case, preset.get("mesh", {}))
    sync_geometry(case, geo)
    nums = numbers(case)
    (case / "dem").mkdir(exist_ok=True)
    (case / "dem/inflow.json").write_text(json.dumps({"preset": path.name, **nums}, indent=2) + "\n")
    print_numbers(nums)
    return nums


def continue_run(case: Path, preset_name: str, ranks: int | None = None) -> None:
    """Re-apply the run control of the preset to a case that continues from its checkpoint
    (and ``ranks`` to a run not yet decomposed: a serial run continued in parallel)."""
    path = preset_path(case.resolve(), preset_name)
    block = read_preset(path).get(RUN_CONTROL)
    if block:
        apply_preset(case, {RUN_CONTROL: block}, source=str(path))
    if ranks is not None:
        set_ranks(case.resolve(), ranks)


def print_numbers(nums: Mapping[str, float]) -> None:
    print("inflow and dimensionless numbers:")
    for k, v in nums.items():
        print(f"  {k:<20s} {v:.6g}")


def latest_time(case: Path) -> float:
    """The latest written time of a case (serial time folders or processor0's), 0 if none."""
    best = 0.0
    for d in [case, case / "processor0"]:
        if d.is_dir():
            for x in d.iterdir():
                try:
                    if x.is_dir():
                        best = max(best, float(x.name))
                except ValueError:
                    pass
    return best


def prune_to_checkpoint(case: Path) -> float:
    """Remove time folders (serial and processor*) later than the latest complete DEM
    checkpoint (dem/restart/<time>.complete, written by the solver), so that a run cut off
    while writing continues from the last state both sides have; returns that time (0: none)."""
    marks = []
    for m in (case / "dem/restart").glob("*.complete"):
        try:
            marks.append(float(m.name[:-len(".complete")]))
        except ValueError:
            pass
    keep = max(marks, default=0.0)
    for d in [case, *sorted(case.glob("processor*"))]:
        for x in list(d.iterdir()) if d.is_dir() else []:
            try:
                t = float(x.name)
            except ValueError:
                continue
            if x.is_dir() and t > keep * (1 + 1e-12):
                shutil.rmtree(x)
    return keep


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.chutecase", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("setup", help="apply a preset, mesh, sync geometry, print numbers")
    s.add_argument("--case", default=".")
    s.add_argument("--preset", default="small")
    s.add_argument("--ranks", type=int, default=None,
                   help="decompose into this many ranks, not the preset's numberOfSubdomains")
    n = sub.add_parser("numbers", help="print the inflow and dimensionless numbers")
    n.add_argument("--case", default=".")
    lt = sub.add_parser("latest", help="print the latest written time (0 if none)")
    lt.add_argument("--case", default=".")
    pr = sub.add_parser("prune", help="drop time folders past the latest complete checkpoint")
    pr.add_argument("--case", default=".")
    co = sub.add_parser("continue", help="re-apply the preset's run control (system/controlDict)")
    co.add_argument("--case", default=".")
    co.add_argument("--preset", default="small")
    co.add_argument("--ranks", type=int, default=None)
    sd = sub.add_parser("subdomains", help="print the ranks the preset asks for (its "
                        "numberOfSubdomains, else the case's)")
    sd.add_argument("--case", default=".")
    sd.add_argument("--preset", default="small")
    args = ap.parse_args(argv)
    if args.cmd == "setup" and shutil.which("gmshToFoam") is None:
        print("OpenFOAM is not on PATH: source etc/bashrc", file=sys.stderr)
        return 3
    try:
        if args.cmd == "setup":
            setup(Path(args.case), args.preset, args.ranks)
        elif args.cmd == "latest":
            print(f"{latest_time(Path(args.case)):g}")
        elif args.cmd == "prune":
            print(f"{prune_to_checkpoint(Path(args.case)):g}")
        elif args.cmd == "continue":
            continue_run(Path(args.case), args.preset, args.ranks)
        elif args.cmd == "subdomains":
            print(subdomains(Path(args.case), args.preset))
        else:
            print_numbers(numbers(Path(args.case)))
    except (FileNotFoundError, KeyError, ValueError, RuntimeError) as e:
        print(f"chutecase: {e.args[0] if isinstance(e, KeyError) else e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
