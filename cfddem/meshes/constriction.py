"""Conduit with a constriction, for the bridging scenes (Parry, accumulation upstream of conduit
constrictions).

Coordinates: **x across the conduit** (centred), **y along its axis**, **z through the
thickness** (z in [0, thickness]). The flow enters at the top, y = ``upstream_length +
taper + downstream_length`` (patch ``inlet``), through a conduit of ``width`` W, which narrows
symmetrically to the ``opening`` w over walls at ``taper_angle`` theta to the axis (90 degrees:
a sudden step), and leaves through a throat of width w at y = 0 (patch ``outlet``). For a
vertical conduit gravity is (0, -g, 0) (:meth:`Constriction.gravity`). The sweep parameter of
the paper is w/d_p (:attr:`Constriction.opening_to_particle`); give ``opening_to_particle``
instead of ``opening`` to set it directly.

* ``dimension=2``: one cell through the thickness; the fluid sees ``frontAndBack`` as ``empty``
  (or ``symmetry``), while the particles live in a slab of ``thickness`` (default 1.2 d_p, a
  monolayer) bounded by the front and back planes, which the STL output includes as walls.
* ``dimension=3``: ``thickness`` (default W) meshed with cells of the target size,
  ``frontAndBack`` a ``wall`` (or ``symmetry``).

The straight parts are transfinite blocks; the tapered part is filled with unstructured
quadrilaterals so that the cell size stays uniform although W/w may be large. Every cell is a
hexahedron. Patches: ``inlet``, ``outlet`` (patch), ``walls`` (straight), ``constrictionWalls``
(taper or step), ``frontAndBack``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from cfddem.closures import G

from .params import Sizing, require, require_finite, require_positive
from .prism import Block, Prism

FRONT_BACK_TYPES = ("empty", "symmetry", "wall")


@dataclass(frozen=True)
class Constriction(Sizing):
    """Parameters of the constricted conduit (SI units; angles in degrees)."""

    width: float = 0.12                  # W, conduit width upstream [m]
    opening: float | None = None         # w, opening width; None: from opening_to_particle
    opening_to_particle: float | None = None  # w/d_p; None: from opening (default 0.024 m)
    taper_angle: float = 30.0            # theta, wall angle to the axis, (0, 90] [deg]
    upstream_length: float = 0.24        # straight conduit of width W above the taper [m]
    downstream_length: float = 0.04      # straight throat of width w below the taper [m]
    dimension: int = 2                   # 2: one cell thick; 3: resolved thickness
    thickness: float | None = None       # z extent; None: 1.2 d_p (2-D) or W (3-D) [m]
    front_back: str | None = None        # empty | symmetry | wall; None: empty (2-D), wall (3-D)
    d_p: float = 4.0e-3

    #: give one of these; overriding one drops a preset's value of the other
    ALTERNATIVES: ClassVar[tuple[tuple[str, ...], ...]] = (("opening", "opening_to_particle"),)
    #: the bridging scenes' coupled mode uses the big-particle void fraction (particles larger
    #: than the cells, spread over the cells they cover): cells down to d_p/5 are allowed
    MIN_CELL_TO_PARTICLE: ClassVar[float] = 0.2

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.opening is None and self.opening_to_particle is None:
            object.__setattr__(self, "opening", 0.024)
        if self.opening_to_particle is not None:
            require_positive("opening_to_particle", self.opening_to_particle)
            w = self.opening_to_particle * self.d_p
            if self.opening is not None:
                require(math.isclose(w, self.opening, rel_tol=1e-9), "opening_to_particle",
                        f"w/d_p = {self.opening_to_particle:g} contradicts opening = "
                        f"{self.opening:g} m with d_p = {self.d_p:g} m; give one of them")
            object.__setattr__(self, "opening", w)
        object.__setattr__(self, "opening_to_particle", self.opening / self.d_p)
        for name in ("width", "opening", "upstream_length"):
            require_positive(name, getattr(self, name))
        require_finite("downstream_length", self.downstream_length)
        require(self.downstream_length >= 0.0, "downstream_length",
                f"must be >= 0, got {self.downstream_length!r}")
        require(self.opening > self.d_p, "opening",
                f"w = {self.opening:g} m is not larger than a particle (d_p = {self.d_p:g} m, "
                f"w/d_p = {self.opening_to_particle:g})")
        require(self.opening < self.width, "opening",
                f"w = {self.opening:g} m must be smaller than the conduit width W = {self.width:g} m")
        require_finite("taper_angle", self.taper_angle)
        require(0.0 < self.taper_angle <= 90.0, "taper_angle",
                f"must be in (0, 90] degrees, got {self.taper_angle!r}")
        require(self.taper_angle < 90.0 or self.downstream_length > 0.0, "downstream_length",
                "must be > 0 for a sudden step (taper_angle=90): the throat needs a length")
        require(self.dimension in (2, 3), "dimension", f"must be 2 or 3, got {self.dimension!r}")
        if self.thickness is None:
            object.__setattr__(self, "thickness", 1.2 * self.d_p if self.dimension == 2
                               else self.width)
        require_positive("thickness", self.thickness)
        require(self.thickness > self.d_p, "thickness",
                f"{self.thickness:g} m is not larger than a particle (d_p = {self.d_p:g} m)")
        if self.front_back is None:
            object.__setattr__(self, "front_back", "empty" if self.dimension == 2 else "wall")
        require(self.front_back in FRONT_BACK_TYPES, "front_back",
                f"must be one of {', '.join(FRONT_BACK_TYPES)}, got {self.front_back!r}")
        require(not (self.front_back == "empty" and self.dimension == 3), "front_back",
                "empty is for dimension=2 only")

    # ------------------------------------------------------------------ derived
    @property
    def taper_length(self) -> float:
        """Axial length of the converging walls [m] (0 for a sudden step)."""
        if self.taper_angle == 90.0:
            return 0.0
        return 0.5 * (self.width - self.opening) / math.tan(math.radians(self.taper_angle))

    @property
    def total_length(self) -> float:
        return self.downstream_length + self.taper_length + self.upstream_length

    def gravity(self, g: float = G) -> tuple[float, float, float]:
        """Gravity for a vertical conduit, flow downwards: (0, -g, 0)."""
        return (0.0, -g, 0.0)

    # ------------------------------------------------------------------ geometry
    def prism(self) -> Prism:
        """Outline in (u, v) = (x, y), extruded along z (axes ``xyz``)."""
        W, w = 0.5 * self.width, 0.5 * self.opening
        y_throat = self.downstream_length
        y_taper = y_throat + self.taper_length
        y_in = self.total_length
        pts: list[tuple[float, float]] = []

        def row(y: float, xs: list[float]) -> list[int]:
            pts.extend((x, y) for x in xs)
            return list(range(len(pts) - len(xs), len(pts)))

        blocks: list[Block] = []
        groups: dict[frozenset, str] = {}

        def wall(a: int, b: int, name: str) -> None:
            groups[frozenset((a, b))] = name

        if self.taper_angle < 90.0:
            top = row(y_taper, [-W, W])
            inlet = row(y_in, [-W, W])
            if y_throat > 0.0:
                out = row(0.0, [-w, w])
                thr = row(y_throat, [-w, w])
                blocks.append(Block((out[0], out[1], thr[1], thr[0])))
                wall(out[0], thr[0], "walls"), wall(out[1], thr[1], "walls")
            else:
                thr = out = row(0.0, [-w, w])
            blocks.append(Block((thr[0], thr[1], top[1], top[0]), structured=False))
            wall(thr[0], top[0], "constrictionWalls"), wall(thr[1], top[1], "constrictionWalls")
            blocks.append(Block((top[0], top[1], inlet[1], inlet[0])))
            wall(top[0], inlet[0], "walls"), wall(top[1], inlet[1], "walls")
            wall(inlet[0], inlet[1], "inlet")
        else:  # sudden step: upstream split into three columns, all structured
            step = row(y_throat, [-W, -w, w, W])
            inlet = row(y_in, [-W, -w, w, W])
            for i in range(3):
                blocks.append(Block((step[i], step[i + 1], inlet[i + 1], inlet[i])))
                wall(inlet[i], inlet[i + 1], "inlet")
            wall(step[0], inlet[0], "walls"), wall(step[3], inlet[3], "walls")
            wall(step[0], step[1], "constrictionWalls"), wall(step[2], step[3], "constrictionWalls")
            if y_throat > 0.0:
                out = row(0.0, [-w, w])
                blocks.append(Block((out[0], out[1], step[2], step[1])))
                wall(out[0], step[1], "walls"), wall(out[1], step[2], "walls")
        wall(out[0], out[1], "outlet")
        return Prism(
            points=np.array(pts), blocks=blocks, edge_groups=groups,
            levels=np.array([0.0, self.thickness]), layer_names=["slab"],
            bottom="frontAndBack", top="frontAndBack", axes="xyz", cell_size=self.cell_size,
            layer_cells=[1] if self.dimension == 2 else None,
            patch_types={"inlet": "patch", "outlet": "patch", "walls": "wall",
                         "constrictionWalls": "wall", "frontAndBack": self.front_back},
        )


PRESETS: dict[str, dict[str, object]] = {
    # d_p = 4 mm as in the bridging paper's first animation, w/d_p = 6
    "constriction-2d": dict(dimension=2, d_p=4.0e-3, opening_to_particle=6.0),
    "constriction-3d": dict(dimension=3, d_p=4.0e-3, opening_to_particle=6.0,
                            thickness=0.04),
    "constriction-small": dict(dimension=2, d_p=4.0e-3, width=0.06, opening=0.016,
                               upstream_length=0.06, downstream_length=0.02, taper_angle=45.0),
}
