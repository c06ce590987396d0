"""Particle dumps -> ParaView: a VTU file per frame and a .pvd collection with the simulated time.

``python -m cfddem.particlevtk --case DIR`` converts a case's LIGGGHTS ``dump custom`` text
files (``dem/out/dump*.liggghts``, one or many frames per file, ``.gz`` too) into
``dem/out/vtk/particles_<step>.vtu`` (a point per particle, every dump column as point data,
``v``/``f``/``omega`` as 3-vectors, ``id``/``type`` as integers; :func:`cfddem.dump.write_vtk`)
and lists them in ``dem/out/particles.pvd`` at time = step x DEM time step (``dem/timeStep`` of
``constant/couplingProperties``, or ``--dt``), the time axis of the OpenFOAM fluid, so that
ParaView shows particles and fluid of the same instant. It also creates the empty
``<case>.foam`` that ParaView opens the fluid with (its built-in OpenFOAM reader).

Incremental: ``dem/out/vtk/index.json`` records per dump file its size, modification time,
checksum and the steps it held; an unchanged file is skipped without being read, a grown one
whose old bytes are still its start (frames appended, or a frame that was being written) gets
only its new frames converted, one that changed otherwise (a rerun) is converted again, and the
frames of dumps that are gone are removed. Every file is written under a temporary name and
renamed, so a ParaView reading the collection, or a conversion that is killed, never sees half
a file. ``--force`` converts everything again.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .dump import expand_paths, iter_dump, write_vtk

DUMPS = "dem/out/dump*.liggghts*"
VTK_DIR = "dem/out/vtk"
PVD = "dem/out/particles.pvd"
INDEX = "index.json"


@dataclass
class Summary:
    """What one conversion did (``frames``: (step, time, vtu path) of the whole collection)."""

    dumps: int = 0
    unchanged: int = 0
    converted_files: int = 0
    converted_frames: int = 0
    incomplete: int = 0
    removed_frames: int = 0
    frames: list[tuple[int, float, Path]] = field(default_factory=list)
    pvd: Path | None = None
    foam: Path | None = None


def case_time_step(case: Path) -> float:
    """The DEM time step ``dem/timeStep`` of ``<case>/constant/couplingProperties`` (with
    its generated layer, as the solver reads it)."""
    from .caselayer import get

    path = case / "constant/couplingProperties"
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found: give the DEM time step with --dt")
    try:
        return float(get(path, "dem/timeStep"))
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: no number dem/timeStep ({exc}); give --dt") from None


def vtu_name(step: int) -> str:
    return f"particles_{step}.vtu"


def write_pvd(path: Path, frames: list[tuple[int, float, Path]]) -> None:
    """A ParaView collection: one ``DataSet`` per frame, its time and file (relative paths)."""
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
             "  <Collection>"]
    for step, t, f in frames:
        rel = os.path.relpath(f, path.parent).replace(os.sep, "/")
        lines.append(f'    <DataSet timestep="{t!r}" group="" part="0" file={quoteattr(rel)}/>'
                     f"<!-- step {step} -->")
    lines += ["  </Collection>", "</VTKFile>", ""]
    _write_atomic(path, "\n".join(lines))


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def _load_index(path: Path) -> dict:
    try:
        data = json.loads(path.read_text())
        return data["files"] if isinstance(data.get("files"), dict) else {}
    except (OSError, ValueError, KeyError, AttributeError):
        return {}


def _digest(path: Path, nbytes: int) -> str:
    """SHA-1 of the first ``nbytes`` bytes of a file (as stored: gzip files compressed)."""
    h = hashlib.sha1()
    with open(path, "rb") as f:
        while nbytes > 0:
            block = f.read(min(nbytes, 1 << 20))
            if not block:
                break
            h.update(block)
            nbytes -= len(block)
    return h.hexdigest()


def touch_foam(case: Path) -> Path:
    """``<case>/<case folder name>.foam``, empty: what ParaView opens an OpenFOAM case with."""
    foam = case / f"{case.resolve().name}.foam"
    if not foam.exists():
        foam.touch()
    return foam


def convert(case: str | Path = ".", dumps: str = DUMPS, vtk_dir: str | Path = VTK_DIR,
            pvd: str | Path = PVD, dt: float | None = None, force: bool = False,
            binary: bool = True, foam: bool = True) -> Summary:
    """Convert the dumps not converted yet; rewrite the collection. Paths relative to ``case``.

    Returns a :class:`Summary`. Without any dump, no ``vtk`` folder or collection is made (one
    left from earlier dumps is emptied of their frames and removed).
    """
    case = Path(case)
    out = case / vtk_dir
    pvd_path = case / pvd
    index_path = out / INDEX
    s = Summary(foam=touch_foam(case) if foam else None)
    files = [Path(f) for f in expand_paths(str(case / dumps)) if Path(f).is_file()]
    s.dumps = len(files)
    prev = _load_index(index_path)
    old = {} if force else prev
    if not files and not prev and not index_path.exists():
        return s
    if files:
        if dt is None:
            dt = case_time_step(case)
        out.mkdir(parents=True, exist_ok=True)

    new: dict[str, dict] = {}
    for f in files:
        key = os.path.relpath(f, case).replace(os.sep, "/")
        st = f.stat()
        rec = old.get(key)
        have = {int(k) for k in rec.get("steps", []) if (out / vtu_name(int(k))).is_file()} \
            if rec else set()
        if rec and rec.get("size") == st.st_size and rec.get("mtime_ns") == st.st_mtime_ns \
                and len(have) == len(rec.get("steps", [])):
            new[key] = rec
            s.unchanged += 1
            continue
        # frames appended since (or a frame that was being written: the file's old bytes are
        # its start now): convert only the new ones; otherwise the file was rewritten
        grown = bool(rec) and st.st_size > rec.get("size", 0) \
            and _digest(f, rec.get("size", 0)) == rec.get("sha1")
        keep = have if grown else set()
        steps = set(keep)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            for fr in iter_dump(str(f), select=lambda k, keep=keep: k not in keep):
                target = out / vtu_name(fr.timestep)
                tmp = target.with_name(f".{target.stem}.tmp.vtu")
                write_vtk(tmp, fr, binary=binary, vectors=True)
                os.replace(tmp, target)
                steps.add(fr.timestep)
                s.converted_frames += 1
        s.incomplete += sum("truncated" in str(w.message) for w in caught)
        new[key] = {"size": st.st_size, "mtime_ns": st.st_mtime_ns,
                    "sha1": _digest(f, st.st_size), "steps": sorted(steps)}
        s.converted_files += 1

    wanted = {k for rec in new.values() for k in rec["steps"]}
    for rec in prev.values():
        for k in rec.get("steps", []):
            if int(k) not in wanted and (out / vtu_name(int(k))).exists():
                (out / vtu_name(int(k))).unlink()
                s.removed_frames += 1
    s.frames = [(k, float(f"{k * dt:.12g}"), out / vtu_name(k)) for k in sorted(wanted)]
    if files:
        write_pvd(pvd_path, s.frames)
        s.pvd = pvd_path
        _write_atomic(index_path, json.dumps({"dt": dt, "files": new}, indent=1))
    else:                                   # every dump is gone: so is their collection
        index_path.unlink(missing_ok=True)
        pvd_path.unlink(missing_ok=True)
        try:
            out.rmdir()
        except OSError:
            pass
    return s


def report(s: Summary, case: Path) -> str:
    """One line: what was converted and what to open in ParaView."""
    foam = f" and {s.foam.name} (fluid)" if s.foam else ""
    if not s.frames:
        return (f"particlevtk: no particle dumps ({DUMPS}) in {case.resolve()}; ParaView: "
                f"{s.foam.name if s.foam else case} (fluid only)")
    t0, t1 = s.frames[0][1], s.frames[-1][1]
    extra = "".join([f", {s.incomplete} incomplete frame(s) left for the next call"
                     if s.incomplete else "",
                     f", {s.removed_frames} stale frame(s) removed" if s.removed_frames else ""])
    return (f"particlevtk: {s.converted_frames} frame(s) converted from {s.converted_files} "
            f"dump file(s), {s.unchanged} unchanged{extra}; ParaView: "
            f"{os.path.relpath(s.pvd, case)} ({len(s.frames)} frame(s), t = {t0:.6g} .. {t1:.6g} s)"
            f"{foam}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cfddem.particlevtk", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--case", type=Path, default=Path("."), help="case folder (default .)")
    p.add_argument("--dumps", default=DUMPS, help=f"dump files, a glob in the case (default "
                   f"{DUMPS})")
    p.add_argument("--dt", type=float, help="DEM time step [s] (default: dem/timeStep of "
                   "constant/couplingProperties)")
    p.add_argument("--vtk-dir", default=VTK_DIR, help=f"folder of the VTU files (default "
                   f"{VTK_DIR})")
    p.add_argument("--pvd", default=PVD, help=f"the collection (default {PVD})")
    p.add_argument("--force", action="store_true", help="convert every dump again")
    p.add_argument("--ascii", action="store_true", help="ASCII VTU (default: zlib binary)")
    p.add_argument("--no-foam", action="store_true", help="do not create <case>.foam")
    a = p.parse_args(argv)
    if not a.case.is_dir():
        p.error(f"no case folder {a.case}")
    try:
        s = convert(a.case, a.dumps, a.vtk_dir, a.pvd, a.dt, a.force, not a.ascii,
                    not a.no_foam)
    except (OSError, ValueError) as exc:
        print(f"particlevtk: {exc}", file=sys.stderr)
        return 1
    print(report(s, a.case))
    return 0


if __name__ == "__main__":
    sys.exit(main())
