"""Mesh a geometry into a case: gmsh -> OpenFOAM mesh, LIGGGHTS STL walls and wall particles.

``cfddem meshes <name> [key=value ...] [--case DIR]`` (``python -m cfddem.meshes``, the script
``cfddem-meshes``; cfddem/meshes/README.md). <name> is a preset or a family (chute,
constriction) with its defaults; key=value pairs override parameters (SI units, angles in
degrees). ``--list`` prints the presets and families with their parameters; confined-sphere and
confined-sphere-resolved have builders of their own.
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from . import FAMILIES, PRESETS, params
from .build import make
from .foam import FoamError, missing_tools
from .params import coerce

#: geometries with their own builder (not prisms): preset name -> module with main(argv)
STANDALONE: dict[str, str] = {
    "confined-sphere": "cfddem.meshes.confinedsphere",
    "confined-sphere-resolved": "cfddem.meshes.confinedsphere",
}


def parse(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="cfddem meshes", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("name", nargs="?", help="preset or family")
    ap.add_argument("overrides", nargs="*", metavar="key=value")
    ap.add_argument("--case", type=Path, default=Path("."), help="case directory (default .)")
    ap.add_argument("--dem-dir", type=Path, help="STL/data output (default <case>/dem/mesh)")
    ap.add_argument("--stl-edge", type=float, help="longest STL triangle edge [m] (default 4 h)")
    ap.add_argument("--wall-particles", default="",
                    help="comma-separated wall patches to also build of fixed particles")
    ap.add_argument("--d-w", type=float, help="wall particle diameter [m] (default d_p/2)")
    ap.add_argument("--wall-density", type=float, default=2500.0, help="[kg/m3]")
    ap.add_argument("--wall-layers", type=int, default=1)
    ap.add_argument("--wall-type", type=int, default=1,
                    help="LIGGGHTS atom type of the wall particles (default 1)")
    ap.add_argument("--atom-types", type=int, default=1,
                    help="atom types the data file declares (default 1)")
    ap.add_argument("--box-pad", type=float,
                    help="data file box = the domain grown by this [m] (default: the wall "
                         "particles' own box), for an input that starts from read_data")
    ap.add_argument("--no-check", action="store_true", help="skip checkMesh")
    ap.add_argument("--list", action="store_true", help="list presets and parameters")
    ap.add_argument("-v", "--verbose", action="store_true", help="show gmsh's messages")
    return ap.parse_args(argv)


def list_presets() -> None:
    for name, (family, _kw) in sorted(PRESETS.items()):
        p = params(name)
        fields = ", ".join(f"{f.name}={getattr(p, f.name)!r}" for f in dataclasses.fields(p))
        print(f"{name} ({family}): {fields}")


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if args and args[0] in STANDALONE:
        import importlib
        return importlib.import_module(STANDALONE[args[0]]).main(list(args))
    a = parse(args)
    if a.list or not a.name:
        list_presets()
        return 0 if a.list else 2
    try:
        pairs = dict(kv.split("=", 1) for kv in a.overrides if "=" in kv)
        bad = [kv for kv in a.overrides if "=" not in kv]
        if bad:
            raise ValueError(f"expected key=value, got {' '.join(bad)}")
        if a.name not in PRESETS:
            raise ValueError(f"unknown geometry {a.name!r}; known: {', '.join(sorted(PRESETS))}")
        family = FAMILIES[PRESETS[a.name][0]]
        p = params(a.name, **coerce(family, pairs))
    except ValueError as e:
        print(f"cfddem meshes: {e}", file=sys.stderr)
        return 2
    missing = missing_tools()
    if missing:
        print(f"cfddem meshes: OpenFOAM utilities not found: {' '.join(missing)} "
              "(source etc/bashrc)", file=sys.stderr)
        return 3
    walls = tuple(w for w in a.wall_particles.split(",") if w)
    try:
        r = make(p, a.case, a.dem_dir, a.stl_edge, walls, a.d_w, a.wall_density, a.wall_layers,
                 check=not a.no_check, verbosity=5 if a.verbose else 0,
                 wall_type=a.wall_type, n_types=a.atom_types, box_pad=a.box_pad)
    except (FoamError, ValueError, RuntimeError) as e:
        print(f"cfddem meshes: {e}", file=sys.stderr)
        return 1
    s = r.summary
    print(f"cfddem meshes: {a.name} ({s['family']}), cell size {s['cell_size']:.4g} m "
          f"(~{s['particles_per_cell_at_0.55']:.0f} particles per cell at solid fraction 0.55)")
    print(f"  wrote {r.poly_mesh}: " + ", ".join(f"{n} {k}" for k, n in r.cells.items())
          + (", checkMesh OK" if r.check else ", not checked"))
    for name, typ in r.patches.items():
        print(f"    {name:18s} {typ:9s} area {s['mesh']['patch_area'][name]:.6g} m2")
    print(f"  volume {s['mesh']['volume']:.9g} m3 (exact {s['exact']['volume']:.9g})")
    print(f"  gravity (m/s2) in mesh coordinates: ({' '.join(f'{g:.6g}' for g in s['gravity'])})")
    for path in r.stl.values():
        print(f"  wrote {path}")
    if r.wall_data:
        print(f"  wrote {r.wall_data}")
    print(f"  wrote {r.msh.parent / 'geometry.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
