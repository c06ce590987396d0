"""OpenFOAM side: gmshToFoam conversion, patch types, checkMesh, and mesh measures.

Conversion runs in a private scratch case whose controlDict asks for 17 significant digits
(gmshToFoam would otherwise write the points rounded to 6), then ``constant/polyMesh`` is copied
into the target case. Patch types are set with ``foamDictionary``; nothing is edited by hand.
The mesh is read back with foamlib (points, faces, owner, boundary) for the measures.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .prism import Patch

PROJECT = Path(__file__).resolve().parents[2]
TOOLS = ("gmshToFoam", "foamDictionary", "checkMesh")

_HEADER = "FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class dictionary;\n" \
          "    object {};\n}}\n"
_DICTS = {
    "controlDict": "application none;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\n"
                   "endTime 0;\ndeltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n"
                   "writeFormat ascii;\nwritePrecision 17;\nwriteCompression off;\n"
                   "timeFormat general;\ntimePrecision 6;\nrunTimeModifiable false;\n",
    "fvSchemes": "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
                 "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
                 "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n",
    "fvSolution": "",
}


class FoamError(RuntimeError):
    """An OpenFOAM utility failed; the message carries the tail of its log."""


def missing_tools() -> list[str]:
    """The OpenFOAM utilities this module needs that are not on PATH."""
    return [t for t in TOOLS if shutil.which(t) is None]


def foam_env() -> dict[str, str]:
    """Environment for the utilities: the caller's, completed with WM_PROJECT_DIR if unset.

    Debian's binaries only need WM_PROJECT_DIR to find their etc/; the project's source tree
    (set by ``. etc/bashrc``) is preferred, Debian's /usr/share/openfoam is the fallback.
    """
    env = dict(os.environ)
    if not env.get("WM_PROJECT_DIR"):
        tree = PROJECT / "build" / "OpenFOAM-v1912"
        env["WM_PROJECT_DIR"] = str(tree if (tree / "etc").is_dir() else "/usr/share/openfoam")
    env.setdefault("FOAM_SIGFPE", "false")
    return env


def run(args: Sequence[str], case: Path, log: Path | None = None) -> str:
    """Run one utility in ``case``; return its output, raise :class:`FoamError` on failure."""
    proc = subprocess.run([*args, "-case", str(case)], cwd=case, env=foam_env(),
                          capture_output=True, text=True)
    out = proc.stdout + proc.stderr
    if log is not None:
        log.write_text(out)
    if proc.returncode != 0 or "FOAM FATAL" in out:
        tail = "\n".join(out.strip().splitlines()[-15:])
        raise FoamError(f"{' '.join(args)} failed (exit {proc.returncode}):\n{tail}")
    return out


def scratch_case(root: Path) -> Path:
    """Write the minimal system/ of a case under ``root`` and return it."""
    (root / "system").mkdir(parents=True, exist_ok=True)
    for name, body in _DICTS.items():
        (root / "system" / name).write_text(_HEADER.format(name) + body)
    return root


def convert(msh: Path, patches: Sequence[Patch], case: Path, log_dir: Path | None = None) -> Path:
    """gmshToFoam ``msh`` and set the patch types; install constant/polyMesh into ``case``.

    Raises :class:`FoamError` if the converted patches are not exactly the declared ones.
    """
    case = Path(case).resolve()
    with tempfile.TemporaryDirectory(prefix="meshes-") as tmp:
        work = scratch_case(Path(tmp))
        shutil.copy(msh, work / "mesh.msh")
        run(["gmshToFoam", "mesh.msh"], work, log_dir and log_dir / "log.gmshToFoam")
        boundary = work / "constant" / "polyMesh" / "boundary"
        found = {name: d for name, d in read_boundary(work).items() if d["nFaces"] > 0}
        if set(found) != {p.name for p in patches}:
            raise FoamError(f"gmshToFoam produced patches {sorted(found)}, "
                            f"declared {sorted(p.name for p in patches)}")
        for p in patches:
            run(["foamDictionary", str(boundary), "-entry", f"entry0/{p.name}/type",
                 "-set", p.type], work)
            run(["foamDictionary", str(boundary), "-entry", f"entry0/{p.name}/physicalType",
                 "-set", p.type], work)
        shutil.rmtree(work / "constant" / "polyMesh" / "sets", ignore_errors=True)
        dest = case / "constant" / "polyMesh"
        if dest.exists():
            shutil.rmtree(dest)
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copytree(work / "constant" / "polyMesh", dest)
    return dest


def read_boundary(case: Path) -> dict[str, dict]:
    """The boundary file as {patch name: entries}, in file order."""
    from foamlib import FoamFile

    return {name: dict(d) for name, d in FoamFile(Path(case) / "constant/polyMesh/boundary")[None]}


@dataclass(frozen=True)
class CheckMesh:
    ok: bool
    cells: int
    output: str


def check_mesh(case: Path) -> CheckMesh:
    """Run checkMesh on a case (needs its system/controlDict); ``ok`` iff it says "Mesh OK."."""
    out = run(["checkMesh"], Path(case))
    m = re.search(r"^\s*cells:\s*(\d+)", out, re.M)
    return CheckMesh("Mesh OK." in out, int(m.group(1)) if m else -1, out)


@dataclass(frozen=True)
class Measures:
    volume: float
    patch_area: Mapping[str, float]
    bounds: np.ndarray


def measure(case: Path) -> Measures:
    """Volume (divergence theorem over the boundary) and patch areas of a case's polyMesh.

    Faces are split into triangles about their vertex mean, as OpenFOAM does; for the planar
    faces of these meshes the results are exact up to rounding.
    """
    from foamlib import FoamFile

    poly = Path(case) / "constant" / "polyMesh"
    points = np.asarray(FoamFile(poly / "points")[None], dtype=float)
    faces = FoamFile(poly / "faces")[None]
    boundary = read_boundary(case)
    area: dict[str, float] = {}
    flux = 0.0
    for name, d in boundary.items():
        start, n = int(d["startFace"]), int(d["nFaces"])
        S, C = _face_vectors(points, faces[start:start + n])
        area[name] = float(np.linalg.norm(S, axis=1).sum())
        flux += float(np.einsum("ij,ij->", S, C))
    return Measures(flux / 3.0, area, np.array([points.min(axis=0), points.max(axis=0)]))


def _face_vectors(points: np.ndarray, faces: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Area vectors and centroids of polygonal faces, grouped by vertex count (vectorised)."""
    S = np.zeros((len(faces), 3))
    C = np.zeros((len(faces), 3))
    sizes = np.array([len(f) for f in faces])
    for k in np.unique(sizes):
        idx = np.flatnonzero(sizes == k)
        v = points[np.array([faces[i] for i in idx])]            # (m, k, 3)
        mid = v.mean(axis=1, keepdims=True)
        a, b = v, np.roll(v, -1, axis=1)
        tri_s = 0.5 * np.cross(a - mid, b - mid)                   # (m, k, 3)
        tri_c = (a + b + mid) / 3.0
        s = tri_s.sum(axis=1)
        mag = np.linalg.norm(tri_s, axis=2)
        S[idx] = s
        C[idx] = (tri_c * mag[..., None]).sum(axis=1) / mag.sum(axis=1)[:, None]
    return S, C
