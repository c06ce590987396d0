"""Inclined chute with a linear contraction (the slurry-contraction chute paper, Fig. 1, Table 1).

Chute coordinates, as in the paper: **z streamwise along the floor** (inlet at z = 0), **x across
the width** (centred, x = 0 on the centreline), **y normal to the bed** (floor at y = 0). The
channel is ``width`` (b_0) wide up to ``contraction_start``, narrows linearly over
``contraction_length`` (L) to ``exit_ratio * width`` (b_c); what follows is ``exit``:

* ``outlet``: nothing, the contraction ends at the outlet z = ``length`` (the default when
  ``contraction_start`` is None);
* ``straight``: a straight exit of width b_c from the contraction's end to the outlet (the
  default when ``contraction_start`` puts the end upstream of the outlet);
* ``wedges``: the converging walls are the slanted faces of a wedge on each side, whose blunt
  back face (a wall normal to z, part of ``contractionWalls``) ends the contraction; past it the
  channel is at the full width b_0 again, as in Vreman et al.'s set-up, the one the chute
  paper's dry runs were validated against (two wedges at 0.30-0.50 m of its 0.70 m chute).

The inclination phi is *not* built into the geometry: gravity is rotated instead,
``g = |g| (0, -cos phi, sin phi)`` (:meth:`Chute.gravity`). The mesh stays aligned with the bed,
so the hexahedra are exact boxes along the floor and the walls, the floor is exactly y = 0, the
paper's averaging boxes (Delta x, Delta y, Delta z) and profiles along z are mesh-aligned, and a
different phi needs no new mesh or STL.

Patches: ``inlet`` (the opening below the sluice gate, type patch), ``gate`` (the inlet plane
above ``gate_height``, wall), ``floor``, ``sideWalls`` (straight walls), ``contractionWalls``
(the converging walls), ``lid`` (closed channel, wall) or ``top`` (open channel, patch) and
``outlet`` (patch).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cfddem.closures import G

from .params import Sizing, require, require_finite, require_positive
from .prism import Block, Prism


@dataclass(frozen=True)
class Chute(Sizing):
    """Parameters of the contraction chute (SI units; angles in degrees)."""

    length: float = 0.70               # chute length along z [m]
    width: float = 0.13                # b_0, width along x [m]
    height: float = 0.018              # channel height along y (lid to floor) [m]
    contraction_length: float = 0.204  # L, streamwise length of the converging walls [m]
    exit_ratio: float = 0.38           # b_c / b_0
    contraction_start: float | None = None  # z where the walls start to converge; None: length - L
    exit: str | None = None            # after the contraction: outlet | straight | wedges (above)
    gate_height: float | None = 0.011  # sluice-gate opening at the inlet; None: whole inlet open
    lid: bool = True                   # closed channel (lid wall) or open top (patch)
    inclination: float = 19.0          # phi, applied by rotating gravity [deg]

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("length", "width", "height", "contraction_length", "exit_ratio"):
            require_positive(name, getattr(self, name))
        require(self.exit_ratio < 1.0, "exit_ratio",
                f"b_c/b_0 must be < 1 (b_c = {self.exit_width:g} m >= b_0 = {self.width:g} m)")
        require(self.exit_width > self.d_p, "exit_ratio",
                f"contraction exit b_c = {self.exit_width:g} m is not wider than a particle "
                f"(d_p = {self.d_p:g} m)")
        require(self.height > self.d_p, "height",
                f"{self.height:g} m is not larger than a particle (d_p = {self.d_p:g} m)")
        if self.contraction_start is not None:
            require_finite("contraction_start", self.contraction_start)
            require(self.contraction_start >= 0.0, "contraction_start",
                    f"must be >= 0, got {self.contraction_start!r}")
        require(self.contraction_length <= self.length, "contraction_length",
                f"L = {self.contraction_length:g} m is longer than the chute ({self.length:g} m)")
        require(self.z_contraction_end <= self.length * (1 + 1e-12), "contraction_start",
                f"contraction ends at z = {self.z_contraction_end:g} m, past the outlet "
                f"(length {self.length:g} m)")
        self._check_exit()
        if self.gate_height is not None:
            require_positive("gate_height", self.gate_height)
            require(self.gate_height <= self.height, "gate_height",
                    f"{self.gate_height:g} m is above the lid (height {self.height:g} m)")
            require(self.gate_height > self.d_p, "gate_height",
                    f"gate opening {self.gate_height:g} m is not larger than a particle "
                    f"(d_p = {self.d_p:g} m)")
        require_finite("inclination", self.inclination)
        require(0.0 <= self.inclination < 90.0, "inclination",
                f"must be in [0, 90) degrees, got {self.inclination!r}")

    def _check_exit(self) -> None:
        if self.exit is None:
            return
        require(isinstance(self.exit, str) and self.exit in EXITS, "exit",
                f"must be one of {', '.join(EXITS)}, got {self.exit!r}")
        downstream = self.length - self.z_contraction_end
        if self.exit == "outlet":
            require(downstream <= 1e-12 * self.length, "contraction_start",
                    f"exit outlet ends the contraction at the outlet (contraction_start none or "
                    f"length - L = {self.length - self.contraction_length:g} m), got "
                    f"{self.contraction_start!r}: it ends {downstream:g} m upstream of it")
        else:
            require(self.contraction_start is not None, "contraction_start",
                    f"exit {self.exit} needs a section downstream of the contraction: give "
                    f"contraction_start (none ends the contraction at the outlet)")
            require(downstream >= self.d_p, "contraction_start",
                    f"exit {self.exit} needs a section downstream of the contraction at least "
                    f"d_p = {self.d_p:g} m long; the contraction ends at z = "
                    f"{self.z_contraction_end:g} m, the outlet is at {self.length:g} m")
        if self.exit == "wedges":
            back = 0.5 * (self.width - self.exit_width)
            require(back >= self.d_p, "exit_ratio",
                    f"exit wedges: each wedge's back face (b_0 - b_c)/2 = {back:g} m is "
                    f"narrower than a particle (d_p = {self.d_p:g} m)")

    # ------------------------------------------------------------------ derived
    @property
    def exit_kind(self) -> str:
        """What follows the contraction: ``outlet``, ``straight`` or ``wedges``."""
        if self.exit is not None:
            return self.exit
        return "straight" if self.length - self.z_contraction_end > 1e-12 * self.length \
            else "outlet"

    @property
    def side_walls_planar(self) -> bool:
        """Whether every side wall lies on the planes x = +-b_0/2 (no narrower exit section)."""
        return self.exit_kind != "straight"

    @property
    def exit_width(self) -> float:
        """b_c [m]."""
        return self.exit_ratio * self.width

    @property
    def z_contraction_start(self) -> float:
        if self.contraction_start is None:
            return self.length - self.contraction_length
        return self.contraction_start

    @property
    def z_contraction_end(self) -> float:
        return self.z_contraction_start + self.contraction_length

    @property
    def has_gate(self) -> bool:
        return self.gate_height is not None and self.gate_height < self.height

    @property
    def wall_angle(self) -> float:
        """Angle of each converging wall to the z axis [deg]."""
        return math.degrees(math.atan2(0.5 * (self.width - self.exit_width),
                                       self.contraction_length))

    def gravity(self, g: float = G) -> tuple[float, float, float]:
        """Gravity in chute coordinates: (0, -g cos phi, g sin phi)."""
        phi = math.radians(self.inclination)
        return (0.0, -g * math.cos(phi), g * math.sin(phi))

    def half_width(self, z: np.ndarray) -> np.ndarray:
        """b(z)/2, the half width of the channel at streamwise positions z."""
        z = np.asarray(z, dtype=float)
        z0, z1 = self.z_contraction_start, self.z_contraction_end
        s = np.clip((z - z0) / (z1 - z0), 0.0, 1.0)
        b = 0.5 * (self.width + s * (self.exit_width - self.width))
        if self.exit_kind == "wedges":         # past the wedges' back faces: full width again
            b = np.where(z > z1, 0.5 * self.width, b)
        return b

    # ------------------------------------------------------------------ geometry
    def prism(self) -> Prism:
        """Floor plan in (u, v) = (z, x), extruded along y (axes ``zxy``)."""
        wedges = self.exit_kind == "wedges"
        stations = [0.0, self.z_contraction_start, self.z_contraction_end]
        if not wedges:
            stations.append(self.length)
        z = np.array([s for i, s in enumerate(stations)
                      if i == 0 or s - stations[i - 1] > 1e-12 * self.length])
        if not wedges:
            z[-1] = self.length
        b = self.half_width(z)
        points = np.column_stack([np.repeat(z, 2), np.ravel(np.column_stack([-b, b]))])
        blocks, groups = [], {}
        for i in range(len(z) - 1):
            lo, hi = 2 * i, 2 * i + 2
            blocks.append(Block((lo, hi, hi + 1, lo + 1)))
            converging = abs(b[i + 1] - b[i]) > 1e-12 * self.width
            wall = "contractionWalls" if converging else "sideWalls"
            groups[frozenset((lo, hi))] = wall
            groups[frozenset((lo + 1, hi + 1))] = wall
        groups[frozenset((0, 1))] = "inlet"
        if wedges:
            points, more, extra = self._downstream_of_wedges(points)
            blocks += more
            groups.update(extra)
        else:
            groups[frozenset((len(points) - 2, len(points) - 1))] = "outlet"
        if self.has_gate:
            levels, layers = [0.0, self.gate_height, self.height], ["opening", "gate"]
        else:
            levels, layers = [0.0, self.height], ["opening"]
        top = "lid" if self.lid else "top"
        return Prism(
            points=points, blocks=blocks, edge_groups=groups, levels=np.array(levels),
            layer_names=layers, bottom="floor", top=top, axes="zxy",
            lateral={("inlet", "gate"): "gate"}, cell_size=self.cell_size,
            patch_types={"inlet": "patch", "outlet": "patch", "top": "patch", "gate": "wall",
                         "floor": "wall", "lid": "wall", "sideWalls": "wall",
                         "contractionWalls": "wall"},
        )

    def _downstream_of_wedges(self, points: np.ndarray):
        """The full-width section past the wedges: three blocks across (beside each wedge's
        back face, and behind the contraction's exit), so the mesh is conformal with the
        contraction's last block; its last two points are the exit (z1, -+b_c/2)."""
        z1, L = self.z_contraction_end, self.length
        b0, bc = 0.5 * self.width, 0.5 * self.exit_width
        c_lo, c_hi = len(points) - 2, len(points) - 1      # (z1, -b_c/2), (z1, +b_c/2)
        n = len(points)
        a, b = n, n + 1                                    # (z1, -+b_0/2): the back faces' outer ends
        o0, o1, o2, o3 = n + 2, n + 3, n + 4, n + 5        # the outlet at -b0, -bc, +bc, +b0
        new = np.array([[z1, -b0], [z1, b0], [L, -b0], [L, -bc], [L, bc], [L, b0]])
        blocks = [Block((a, o0, o1, c_lo)), Block((c_lo, o1, o2, c_hi)), Block((c_hi, o2, o3, b))]
        groups = {frozenset((a, o0)): "sideWalls", frozenset((b, o3)): "sideWalls",
                  frozenset((a, c_lo)): "contractionWalls", frozenset((c_hi, b)): "contractionWalls",
                  frozenset((o0, o1)): "outlet", frozenset((o1, o2)): "outlet",
                  frozenset((o2, o3)): "outlet"}
        return np.vstack([points, new]), blocks, groups


#: what may follow the contraction (``exit``)
EXITS = ("outlet", "straight", "wedges")

#: the paper's boxes, and one that meshes in well under a second
PRESETS: dict[str, dict[str, object]] = {
    # Table 1 (dry granular): (x, y, z) = (13, 1.8, 70) cm = (width, height, length)
    "chute-dry": dict(length=0.70, width=0.13, height=0.018, contraction_length=0.204,
                      exit_ratio=0.38, gate_height=0.011, inclination=19.0, d_p=1.0e-3),
    # Fig. 4 (glass in water, closed channel): (6, 1.8, 32) cm, b_c/b_0 = 0.417; L is not given
    # there and "the parameters are the same as in Table 1", so L = 20.4 cm is kept
    "chute-wet": dict(length=0.32, width=0.06, height=0.018, contraction_length=0.204,
                      exit_ratio=0.417, gate_height=0.011, inclination=19.0, d_p=1.0e-3),
    "chute-small": dict(length=0.08, width=0.03, height=0.01, contraction_length=0.04,
                        exit_ratio=0.4, gate_height=0.006, inclination=19.0, d_p=1.0e-3),
}
