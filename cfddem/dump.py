"""Streaming readers (and a writer) for particle snapshots.

* LIGGGHTS/LAMMPS ``dump custom`` text files (optionally ``.gz``), one or many frames per file,
  read frame by frame: memory is bounded by one frame. The body of a frame is parsed in one
  vectorised call (``numpy.loadtxt`` on the frame's block of lines, ~1.5e6 particles/s per core).
* Particle VTK files (``dump custom/vtk``, or any point cloud meshio reads), one frame per file.

A :class:`Frame` holds the columns as one float array plus their names; ``frame["x"]`` returns a
column. Times: LIGGGHTS writes timesteps, not times; pass ``dt`` to get ``frame.time``.
"""

from __future__ import annotations

import contextlib
import glob
import gzip
import io
import itertools
import re
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

PathLike = str | Path


class DumpFormatError(ValueError):
    """A dump file does not follow the ``dump custom`` layout; the message names file and line."""


@dataclass
class Frame:
    """One particle snapshot.

    Attributes:
        timestep: the integer timestep from the dump header.
        columns: column names, e.g. ``["id", "type", "x", "y", "z", "vx", ...]``.
        data: array of shape ``(n, len(columns))``.
        box: ``(3, 2)`` array of box bounds (lo, hi) per axis, or ``None``.
        time: physical time ``timestep * dt`` if ``dt`` was given to the reader, else ``None``.
        source: file the frame came from.
    """

    timestep: int
    columns: list[str]
    data: np.ndarray
    box: np.ndarray | None = None
    time: float | None = None
    source: str = ""
    _index: dict[str, int] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self._index = {c: i for i, c in enumerate(self.columns)}

    def __len__(self) -> int:
        return int(self.data.shape[0])

    def __contains__(self, name: str) -> bool:
        return name in self._index

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"{self.source}: frame at timestep {self.timestep} has no column "
                           f"'{name}' (columns: {' '.join(self.columns)})") from None

    def positions(self) -> np.ndarray:
        """``(n, 3)`` array of particle centres."""
        return np.column_stack([self["x"], self["y"], self["z"]])

    def radius(self, default_diameter: float | None = None) -> np.ndarray:
        """Particle radii from ``radius`` or ``diameter`` columns, else ``default_diameter / 2``."""
        if "radius" in self:
            return self["radius"]
        if "diameter" in self:
            return 0.5 * self["diameter"]
        if default_diameter is None:
            raise KeyError(f"{self.source}: no 'radius' or 'diameter' column; give the particle "
                           "diameter explicitly (e.g. --dp)")
        return np.full(len(self), 0.5 * default_diameter)

    def volume(self, default_diameter: float | None = None) -> np.ndarray:
        """Particle volumes 4/3 pi r^3."""
        return (4.0 / 3.0) * np.pi * self.radius(default_diameter) ** 3

    def mass(self, density: float | None = None, default_diameter: float | None = None) -> np.ndarray:
        """Particle masses: ``density * volume`` when a density is given, else the ``mass`` column.

        A given density wins over the dump's ``mass`` column: under LIGGGHTS' added mass (the
        coupled chute) that column holds the *apparent* mass ``(rho_p + C_a rho_f) V_p``
        (2.31e-6 kg for a 1 mm glass bead whose solid mass is 1.31e-6 kg), not the solid mass.
        """
        if density is not None:
            return density * self.volume(default_diameter)
        if "mass" in self:
            return self["mass"]
        raise KeyError(f"{self.source}: no 'mass' column; give the particle density")

    def subset(self, mask: np.ndarray) -> Frame:
        """The frame with only the rows where ``mask`` is true (same columns, box, time)."""
        return Frame(self.timestep, list(self.columns), self.data[np.asarray(mask, bool)],
                     self.box, self.time, self.source)

    def of_types(self, types: Sequence[int] | None) -> Frame:
        """Only the particles whose ``type`` column is one of ``types`` (None: all of them).

        A frame without a ``type`` column is returned whole (every particle counts).
        """
        if types is None or "type" not in self or len(self) == 0:
            return self
        t = np.rint(self["type"]).astype(np.int64)
        keep = np.isin(t, np.asarray(list(types), np.int64))
        return self if keep.all() else self.subset(keep)


#: a case's DEM dumps, one file per written step (the chute and bridging inputs' dump command)
STEP_DUMP = re.compile(r"^dump\.(\d+)\.liggghts$")


def step_dumps(folder: PathLike) -> list[tuple[int, Path]]:
    """(step, path) of the ``dump.<step>.liggghts`` files in ``folder``, in step order."""
    found = [(int(m.group(1)), f) for f in Path(folder).glob("dump.*.liggghts")
             if (m := STEP_DUMP.match(f.name))]
    return sorted(found)


def expand_paths(paths: PathLike | Sequence[PathLike]) -> list[str]:
    """Expand globs; multi-file dumps are ordered by the number in their name (natural sort)."""
    if isinstance(paths, (str, Path)):
        paths = [paths]
    out: list[str] = []
    for p in paths:
        matches = glob.glob(str(p))
        out.extend(matches if matches else [str(p)])

    def natural(s: str) -> list:
        return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)]

    return sorted(dict.fromkeys(out), key=natural)


def _open(path: str):
    return gzip.open(path, "rb") if path.endswith(".gz") else open(path, "rb")


def _next_item(f, path: str, lineno: list[int]) -> bytes | None:
    """Return the next non-empty line (stripped) or None at EOF; counts lines in ``lineno``."""
    while True:
        line = f.readline()
        if not line:
            return None
        lineno[0] += 1
        s = line.strip()
        if s:
            return s


def _expect_int(f, path: str, lineno: list[int], what: str) -> int:
    line = _next_item(f, path, lineno)
    try:
        return int(line.split()[0])  # type: ignore[union-attr]
    except (AttributeError, ValueError, IndexError):
        raise DumpFormatError(f"{path}:{lineno[0]}: expected {what} (an integer), got "
                              f"{line!r}") from None


def iter_dump(paths: PathLike | Sequence[PathLike], dt: float | None = None,
              select: Callable[[int], bool] | None = None, strict: bool = False
              ) -> Iterator[Frame]:
    """Stream the frames of one or more LIGGGHTS ``dump custom`` files.

    Args:
        paths: file, glob pattern, or list of them (``.gz`` allowed).
        dt: timestep size; sets ``Frame.time = timestep * dt``.
        select: predicate on the timestep; frames for which it is false are skipped without
            being parsed (their lines are read but not converted).
        strict: raise on a truncated last frame; by default it is dropped with a warning (the
            file of a running simulation usually ends in a partly written frame).

    Yields:
        :class:`Frame` objects in file order.

    Raises:
        DumpFormatError: with ``file:line`` for malformed headers or bodies.
    """
    for path in expand_paths(paths):
        with _open(path) as f:
            lineno = [0]
            while True:
                line = _next_item(f, path, lineno)
                if line is None:
                    break
                if not line.startswith(b"ITEM: TIMESTEP"):
                    raise DumpFormatError(f"{path}:{lineno[0]}: expected 'ITEM: TIMESTEP', got "
                                          f"{line[:60]!r}")
                timestep = _expect_int(f, path, lineno, "the timestep")
                line = _next_item(f, path, lineno)
                if line is None or not line.startswith(b"ITEM: NUMBER OF ATOMS"):
                    raise DumpFormatError(f"{path}:{lineno[0]}: expected 'ITEM: NUMBER OF ATOMS'")
                natoms = _expect_int(f, path, lineno, "the number of atoms")
                line = _next_item(f, path, lineno)
                box = None
                if line is not None and line.startswith(b"ITEM: BOX BOUNDS"):
                    rows = []
                    for _ in range(3):
                        bl = _next_item(f, path, lineno)
                        try:
                            rows.append([float(v) for v in bl.split()[:2]])  # type: ignore
                        except (AttributeError, ValueError):
                            raise DumpFormatError(f"{path}:{lineno[0]}: bad box bound line "
                                                  f"{bl!r}") from None
                    box = np.array(rows)
                    line = _next_item(f, path, lineno)
                if line is None or not line.startswith(b"ITEM: ATOMS"):
                    raise DumpFormatError(f"{path}:{lineno[0]}: expected 'ITEM: ATOMS <columns>'")
                columns = line.decode().split()[2:]
                body_start = lineno[0] + 1
                block = list(itertools.islice(f, natoms))
                lineno[0] += len(block)
                if len(block) < natoms:
                    msg = (f"{path}:{lineno[0]}: frame at timestep {timestep} truncated: "
                           f"{len(block)} of {natoms} particle lines")
                    if strict:
                        raise DumpFormatError(msg)
                    warnings.warn(msg + " (dropped)", stacklevel=2)
                    break
                if select is not None and not select(timestep):
                    continue
                data = _parse_block(block, len(columns), path, body_start)
                yield Frame(timestep, columns, data, box,
                            None if dt is None else timestep * dt, path)


def _parse_block(block: list[bytes], ncol: int, path: str, first_line: int) -> np.ndarray:
    if not block:
        return np.empty((0, ncol))
    try:
        data = np.loadtxt(block, ndmin=2, dtype=np.float64)
    except ValueError as exc:
        bad = next((i for i, ln in enumerate(block) if len(ln.split()) != ncol), None)
        if bad is None:
            for i, ln in enumerate(block):
                try:
                    [float(v) for v in ln.split()]
                except ValueError:
                    bad = i
                    break
        where = f"{path}:{first_line + (bad or 0)}"
        raise DumpFormatError(f"{where}: cannot parse particle line ({exc})") from None
    if data.shape[1] != ncol:
        raise DumpFormatError(f"{path}:{first_line}: {data.shape[1]} values per line but "
                              f"{ncol} column names")
    return data


def write_dump(path: PathLike, frames: Iterable[Frame], precision: int = 10) -> None:
    """Write frames as a LIGGGHTS ``dump custom`` text file (used by tests and converters)."""
    with open(path, "w") as f:
        for fr in frames:
            box = fr.box if fr.box is not None else np.array([[0.0, 1.0]] * 3)
            f.write(f"ITEM: TIMESTEP\n{fr.timestep}\nITEM: NUMBER OF ATOMS\n{len(fr)}\n")
            f.write("ITEM: BOX BOUNDS ff ff ff\n")
            for lo, hi in box:
                f.write(f"{lo:.{precision}g} {hi:.{precision}g}\n")
            f.write("ITEM: ATOMS " + " ".join(fr.columns) + "\n")
            fmt = " ".join("%d" if c in ("id", "type") else f"%.{precision}g" for c in fr.columns)
            np.savetxt(f, fr.data, fmt=fmt)


_STEP_RE = re.compile(r"(\d+)(?!.*\d)")


def iter_vtk(paths: PathLike | Sequence[PathLike], dt: float | None = None,
             select: Callable[[int], bool] | None = None) -> Iterator[Frame]:
    """Stream particle VTK files (one frame per file) through meshio.

    Point coordinates become ``x, y, z``; point data arrays become columns (vectors are split
    into ``<name>x, <name>y, <name>z``, except ``v``/``vel`` -> ``vx, vy, vz``). The timestep is
    the last integer in the file name.
    """
    import meshio  # local import: only needed for VTK input

    for path in expand_paths(paths):
        m = _STEP_RE.search(Path(path).stem)
        timestep = int(m.group(1)) if m else 0
        if select is not None and not select(timestep):
            continue
        mesh = meshio.read(path)
        cols = ["x", "y", "z"]
        arrays = [mesh.points[:, i] for i in range(3)]
        for name, arr in mesh.point_data.items():
            arr = np.asarray(arr, dtype=float)
            if arr.ndim == 1:
                cols.append(name)
                arrays.append(arr)
            else:
                base = "v" if name.lower() in ("v", "vel", "velocity") else name
                for i in range(arr.shape[1]):
                    cols.append(base + "xyz"[i] if arr.shape[1] <= 3 else f"{base}{i}")
                    arrays.append(arr[:, i])
        data = np.column_stack(arrays) if arrays[0].size else np.empty((0, len(cols)))
        lo, hi = mesh.points.min(axis=0), mesh.points.max(axis=0)
        yield Frame(timestep, cols, data, np.column_stack([lo, hi]),
                    None if dt is None else timestep * dt, path)


def write_vtk(path: PathLike, frame: Frame, binary: bool = False, vectors: bool = False) -> None:
    """Write a frame as a VTK point cloud (vertex cells) with every non-coordinate column.

    The format follows the extension (``.vtk`` legacy, ``.vtu`` XML). ``binary``: compressed
    binary (zlib for ``.vtu``) instead of ASCII; an empty frame is always written ASCII (meshio
    cannot read an empty compressed array back). ``vectors``: component columns ``<b>x <b>y
    <b>z`` (``vx vy vz``, ``fx fy fz``, ``omegax ...``) become one 3-vector ``<b>`` (what
    ParaView glyphs and colours by; :func:`iter_vtk` splits them again) and ``id``/``type``
    integers.
    """
    import meshio

    pts = frame.positions()
    cells = [("vertex", np.arange(len(frame)).reshape(-1, 1))]
    names = [c for c in frame.columns if c not in ("x", "y", "z")]
    pdata: dict[str, np.ndarray] = {}
    for c in names:
        base = c[:-1]
        if vectors and c.endswith("x") and base and base + "y" in frame and base + "z" in frame:
            pdata[base] = np.column_stack([frame[base + a] for a in "xyz"])
        elif vectors and c[-1:] in ("y", "z") and c[:-1] and all(
                c[:-1] + a in frame for a in "xyz"):
            continue                                # part of the vector above
        elif vectors and c in ("id", "type"):
            pdata[c] = np.rint(frame[c]).astype(np.int64)
        else:
            pdata[c] = frame[c]
    mesh = meshio.Mesh(pts, cells, point_data=pdata)
    if binary and len(frame) > 0:
        meshio.write(str(path), mesh, binary=True)
    else:                       # without meshio's "ASCII only for debugging" note on stderr
        with contextlib.redirect_stderr(io.StringIO()):
            meshio.write(str(path), mesh, binary=False)


def iter_frames(paths: PathLike | Sequence[PathLike], dt: float | None = None,
                select: Callable[[int], bool] | None = None) -> Iterator[Frame]:
    """Dispatch on the extension: ``.vtk/.vtu/.vtp`` through meshio, anything else as dump text."""
    files = expand_paths(paths)
    if not files:
        raise FileNotFoundError(f"no particle files match {paths}")
    missing = [p for p in files if not Path(p).exists()]
    if missing:
        raise FileNotFoundError(f"particle file(s) not found: {', '.join(missing)}")
    if all(Path(p).suffix.lower() in (".vtk", ".vtu", ".vtp") for p in files):
        return iter_vtk(files, dt, select)
    return iter_dump(files, dt, select)
