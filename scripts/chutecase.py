"""Set up a chute case (cases/chuteDry, cases/chuteSlurry) from a preset dictionary.

A preset is an OpenFOAM dictionary in the case's ``presets/`` folder::

    mesh                         // meshes/make chute key=value ... (meshes/README.md)
    {
        length 0.16; width 0.03; exit_ratio 0.417; gate_height 0.011; d_p 1e-3; ...
    }
    "system/controlDict"          { endTime 2; writeInterval 0.5; }
    "constant/couplingProperties" { dem { variables { alphaIn 0.25; } } }

``python -m scripts.chutecase setup --case DIR --preset NAME``

1. sets every entry of every file block in the case's dictionaries, in place, keeping their
   comments (so the case's own files show the values that run);
2. meshes the chute: ``meshes/make chute <mesh entries> --case DIR``;
3. copies what the geometry fixes into the case, so that no value is typed twice:
   ``constant/g`` (the gravity rotated by the inclination, from ``geometry.json``), the DEM
   variables ``dp b0 hGate chuteLength`` and, where ``0/p`` has an outlet of type
   ``fixedProfile``, the hydrostatic outlet pressure ``p = g_y y`` (kinematic);
4. prints (and writes to ``dem/inflow.json``) the inflow and the dimensionless numbers:
   inflow solid fraction, particle rate, Fr at the gate, b_c/b_0, d_p/b_0, Stokes number.

``python -m scripts.chutecase numbers --case DIR`` prints step 4 for a set-up case;
``python -m scripts.chutecase set FILE a/b/c VALUE`` sets one entry in place.
"""
from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any, Iterator, Mapping, Sequence

from meshes.chute import Chute

PROJECT = Path(__file__).resolve().parents[1]
COUPLING = "constant/couplingProperties"
#: the DEM box is the fluid mesh's grown by this on every side (in.liggghts: variable pad)
DEM_BOX_PAD = 1e-4
#: the fixed wall particles' density over the beads': so heavy that a bead-wall contact has the
#: bead's own effective mass, as against a plane (the restitution e_n of Table 1 holds)
WALL_DENSITY_FACTOR = 1e3


def foam_token(value: Any) -> str:
    """A Python value (as foamlib reads it) back as OpenFOAM dictionary text."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "(" + " ".join(foam_token(v) for v in value) + ")"
    if hasattr(value, "tolist"):
        return foam_token(value.tolist())
    if isinstance(value, float):
        return repr(value)
    return str(value)


def flatten(d: Mapping[str, Any], prefix: str = "") -> Iterator[tuple[str, Any]]:
    """Nested dictionary -> (a/b/c, value) pairs, in order."""
    for k, v in d.items():
        path = f"{prefix}/{k}" if prefix else str(k)
        if isinstance(v, Mapping):
            yield from flatten(v, path)
        else:
            yield path, v


def read_dict(path: Path) -> dict[str, Any]:
    from foamlib import FoamFile
    if not path.is_file():
        raise FileNotFoundError(f"no such preset/dictionary: {path}")
    return FoamFile(path).as_dict()


def preset_path(case: Path, preset: str) -> Path:
    p = Path(preset)
    if p.is_file():
        return p
    p = case / "presets" / preset
    if not p.is_file():
        avail = sorted(x.name for x in (case / "presets").glob("*")) if (case / "presets").is_dir() else []
        raise FileNotFoundError(f"preset '{preset}' not found (have: {' '.join(avail) or 'none'})")
    return p


_TOKEN = re.compile(r'"[^"]*"|//[^\n]*|/\*.*?\*/|[{};]|[^\s{};"/]+|/', re.S)


def _find_entry(text: str, path: Sequence[str]) -> tuple[int, int] | tuple[None, int]:
    """Span of the value of entry a/b/c in dictionary text (keyword and ';' excluded), or
    (None, insert_position) inside the deepest existing parent (before its closing brace)."""
    depth, want, parents = 0, 0, [len(text)]
    tokens = list(_TOKEN.finditer(text))
    i = 0
    expect_key = True
    while i < len(tokens):
        t = tokens[i].group()
        if t.startswith("//") or t.startswith("/*"):
            i += 1
            continue
        if t == "}":
            if depth == want and want > 0:
                return None, tokens[i].start()
            depth -= 1
            expect_key = True
        elif t == "{":
            depth += 1
            expect_key = True
        elif t == ";":
            expect_key = True
        elif expect_key:
            expect_key = False
            if depth == want and t.strip('"') == path[want]:
                # value: the tokens up to ';' (leaf) or a '{' block (parent)
                j = i + 1
                while j < len(tokens) and tokens[j].group().startswith(("//", "/*")):
                    j += 1
                if want == len(path) - 1:
                    k = j
                    while k < len(tokens) and tokens[k].group() != ";":
                        k += 1
                    return tokens[j].start(), tokens[k].start()
                if j < len(tokens) and tokens[j].group() == "{":
                    want += 1
                    depth += 1
                    i = j + 1
                    expect_key = True
                    continue
        i += 1
    return None, len(text)


def set_text_entry(file: Path, entry: str, value: Any) -> None:
    """Set entry a/b/c of an OpenFOAM dictionary file in place, keeping its comments and
    layout (foamDictionary -set would rewrite the file, drop comments and round numbers);
    a missing leaf is added to its parent block."""
    text = file.read_text()
    path = entry.split("/")
    lo, hi = _find_entry(text, path)
    tok = foam_token(value)
    if lo is not None:
        text = text[:lo] + tok + text[hi:]
    else:
        # add the missing part of the path at the insertion point
        depth_found = 0
        for n in range(len(path) - 1, 0, -1):
            if _find_entry(text, path[:n])[0] is not None:
                depth_found = n
                break
        rest = path[depth_found:]
        _, pos = _find_entry(text, path[:depth_found] + ["\0"]) if depth_found else (None, len(text))
        ind = "    " * depth_found
        add = ""
        for d, k in enumerate(rest[:-1]):
            add += f"{ind}{'    ' * d}{k}\n{ind}{'    ' * d}{{\n"
        add += f"{ind}{'    ' * (len(rest) - 1)}{rest[-1]} {tok};\n"
        for d in range(len(rest) - 2, -1, -1):
            add += f"{ind}{'    ' * d}}}\n"
        if pos < len(text):
            # before the parent's closing brace, at the start of its line
            line = text.rfind("\n", 0, pos) + 1
            if text[line:pos].strip() == "":
                pos = line
            else:
                add = "\n" + add
        elif not text.endswith("\n"):
            add = "\n" + add
        text = text[:pos] + add + text[pos:]
    file.write_text(text)


def set_entry(case: Path, file: str, entry: str, value: Any) -> None:
    target = case / file
    if not target.is_file():
        raise FileNotFoundError(f"preset names {file}, which the case does not have")
    set_text_entry(target, entry, value)


def mesh_args(mesh: Mapping[str, Any]) -> list[str]:
    args = []
    for k, v in mesh.items():
        if v is None or (isinstance(v, str) and v.lower() == "none"):
            args.append(f"{k}=none")
        else:
            args.append(f"{k}={foam_token(v)}")
    return args


def apply_preset(case: Path, preset: Mapping[str, Any], verbose: bool = True) -> None:
    for file, block in preset.items():
        if file == "mesh":
            continue
        file = file.strip('"')
        if not isinstance(block, Mapping):
            raise ValueError(f"preset entry '{file}' must be a dictionary of entries to set")
        for entry, value in flatten(block):
            set_entry(case, file, entry, value)
            if verbose:
                print(f"  {file}: {entry} = {foam_token(value)}")


def wall_particle_args(case: Path, mesh: Mapping[str, Any]) -> list[str]:
    """meshes/make options for the contraction walls built of fixed particles of d_w = d_p/2
    (Table 1), when the case's DEM variable ``wallParticles`` is 1."""
    var = read_dict(case / COUPLING).get("dem", {}).get("variables", {})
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


def make_mesh(case: Path, mesh: Mapping[str, Any]) -> dict:
    cmd = [str(PROJECT / "meshes/make"), "chute", *mesh_args(mesh), "--case", str(case),
           *wall_particle_args(case, mesh)]
    print("  " + " ".join(cmd[1:]))
    proc = subprocess.run(cmd, capture_output=True, text=True)
    (case / "log.meshes").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"meshes/make failed (exit {proc.returncode}), see {case}/log.meshes:\n"
                           f"{(proc.stdout + proc.stderr)[-2000:]}")
    return json.loads((case / "dem/mesh/geometry.json").read_text())


def write_gravity(case: Path, g: Sequence[float]) -> None:
    set_entry(case, "constant/g", "value", tuple(float(x) for x in g))


def sync_geometry(case: Path, geo: Mapping[str, Any]) -> None:
    par = geo["parameters"]
    write_gravity(case, geo["gravity"])
    gate = par["gate_height"] if par["gate_height"] is not None else par["height"]
    # the side walls are the planes x = +-b0/2 unless a narrower exit section follows the
    # contraction (then they are STL faces)
    chute = Chute(**par)                          # the geometry's own derived positions
    end = chute.z_contraction_end
    side_planar = 1 if end >= chute.length * (1 - 1e-12) else 0
    values = {"dp": chute.d_p, "b0": chute.width, "hGate": gate,
              "chuteLength": chute.length, "sidePlanar": side_planar,
              "contractionStart": chute.z_contraction_start, "contractionEnd": end,
              "bc": chute.exit_width}
    for k, v in values.items():
        set_entry(case, COUPLING, f"dem/variables/{k}", v if isinstance(v, int) else float(v))
    p0 = case / "0/p"
    if p0.is_file():
        pdict = read_dict(p0)
        outlet = pdict.get("boundaryField", {}).get("outlet", {})
        if outlet.get("type") == "fixedProfile":
            # kinematic hydrostatic pressure on the outlet plane: p = g_y y (p = 0 at the floor)
            gy = float(geo["gravity"][1])
            set_entry(case, "0/p", "boundaryField/outlet/profile", f"polynomial (({gy!r} 1))")
            set_entry(case, "0/p", "boundaryField/outlet/direction", "(0 1 0)")
            set_entry(case, "0/p", "boundaryField/outlet/origin", 0)


def numbers(case: Path) -> dict[str, float]:
    """Inflow and dimensionless numbers of a set-up case."""
    geo = json.loads((case / "dem/mesh/geometry.json").read_text())
    cp = read_dict(case / COUPLING)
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
        tp = read_dict(case / "constant/transportProperties")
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


def setup(case: Path, preset_name: str) -> dict[str, float]:
    case = case.resolve()
    path = preset_path(case, preset_name)
    preset = read_dict(path)
    print(f"preset {path.name} ({path}):")
    apply_preset(case, preset)
    geo = make_mesh(case, preset.get("mesh", {}))
    sync_geometry(case, geo)
    nums = numbers(case)
    (case / "dem").mkdir(exist_ok=True)
    (case / "dem/inflow.json").write_text(json.dumps({"preset": path.name, **nums}, indent=2) + "\n")
    print_numbers(nums)
    return nums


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


def last_dump_time(case: Path, dt: float) -> float:
    steps = [int(m.group(1)) for f in (case / "dem/out").glob("dump.*.liggghts")
             if (m := re.match(r"dump\.(\d+)\.liggghts$", f.name))]
    return max(steps, default=0) * dt


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m scripts.chutecase", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("setup", help="apply a preset, mesh, sync geometry, print numbers")
    s.add_argument("--case", default=".")
    s.add_argument("--preset", default="small")
    n = sub.add_parser("numbers", help="print the inflow and dimensionless numbers")
    n.add_argument("--case", default=".")
    lt = sub.add_parser("latest", help="print the latest written time (0 if none)")
    lt.add_argument("--case", default=".")
    pr = sub.add_parser("prune", help="drop time folders past the latest complete checkpoint")
    pr.add_argument("--case", default=".")
    ld = sub.add_parser("lastdump", help="print the time of the last DEM dump")
    ld.add_argument("--case", default=".")
    ld.add_argument("--dt", type=float, required=True)
    e = sub.add_parser("set", help="set one entry of a dictionary in place (comments kept)")
    e.add_argument("file")
    e.add_argument("entry", help="a/b/c")
    e.add_argument("value")
    args = ap.parse_args(argv)
    if args.cmd == "setup" and shutil.which("gmshToFoam") is None:
        print("OpenFOAM is not on PATH: source etc/bashrc", file=sys.stderr)
        return 3
    try:
        if args.cmd == "setup":
            setup(Path(args.case), args.preset)
        elif args.cmd == "latest":
            print(f"{latest_time(Path(args.case)):g}")
        elif args.cmd == "prune":
            print(f"{prune_to_checkpoint(Path(args.case)):g}")
        elif args.cmd == "lastdump":
            print(f"{last_dump_time(Path(args.case), args.dt):g}")
        elif args.cmd == "set":
            set_text_entry(Path(args.file), args.entry, args.value)
        else:
            print_numbers(numbers(Path(args.case)))
    except (FileNotFoundError, ValueError, RuntimeError) as e:
        print(f"chutecase: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
