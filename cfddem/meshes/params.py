"""Parameter validation and mesh sizing shared by every geometry family.

Every geometry is described by a frozen dataclass of physical parameters in SI units. Its
``__post_init__`` calls the helpers below, which raise :class:`ValueError` with the offending
parameter's name, so a bad ``cfddem meshes`` call fails before gmsh is even started.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, ClassVar


def require(condition: bool, name: str, message: str) -> None:
    """Raise ``ValueError("<name>: <message>")`` unless ``condition`` holds."""
    if not condition:
        raise ValueError(f"{name}: {message}")


def require_finite(name: str, value: float) -> None:
    require(isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value),
            name, f"must be a finite number, got {value!r}")


def require_positive(name: str, value: float) -> None:
    require_finite(name, value)
    require(value > 0.0, name, f"must be > 0, got {value!r}")


def require_nonnegative(name: str, value: float) -> None:
    require_finite(name, value)
    require(value >= 0.0, name, f"must be >= 0, got {value!r}")


@dataclass(frozen=True)
class Sizing:
    """Fluid-cell size set from the particle size, for unresolved CFD-DEM.

    The target cell edge is ``h = cell_to_particle * d_p``. Each edge of the block structure gets
    ``floor(length / h)`` divisions (at least one), so cells are never smaller than ``h`` in the
    structured directions: with ``cell_to_particle = 2.5`` a cell holds about
    ``0.55 * 2.5**3 / (pi/6) ~ 16`` particles at a solid fraction of 0.55, the O(10) of the chute
    paper. ``cell_to_particle`` below ``MIN_CELL_TO_PARTICLE`` is refused: by default 1, since a
    cell smaller than a particle breaks the volume-averaged model with point-like kernels; a
    family meant for the big-particle void fraction (particles spread over the cells they cover,
    so cells *smaller* than particles are the point) lowers it.
    """

    d_p: float = 1.0e-3
    cell_to_particle: float = 2.5

    #: smallest accepted cell_to_particle (a class constant, not a parameter)
    MIN_CELL_TO_PARTICLE: ClassVar[float] = 1.0

    def __post_init__(self) -> None:
        require_positive("d_p", self.d_p)
        require_positive("cell_to_particle", self.cell_to_particle)
        lo = self.MIN_CELL_TO_PARTICLE
        require(self.cell_to_particle >= lo, "cell_to_particle",
                f"must be >= {lo:g} (cells this much smaller than a particle), got "
                f"{self.cell_to_particle!r}")

    @property
    def cell_size(self) -> float:
        """Target cell edge h [m]."""
        return self.cell_to_particle * self.d_p


def coerce(cls: type, values: dict[str, str]) -> dict[str, Any]:
    """Convert ``key=value`` strings of the command line to the field types of dataclass ``cls``.

    Unknown keys raise ``ValueError`` listing the valid ones; numbers accept any float syntax,
    booleans accept true/false/yes/no/1/0/on/off, ``none`` gives ``None`` for optional fields.
    """
    fields = {f.name: f for f in dataclasses.fields(cls)}
    out: dict[str, Any] = {}
    for key, text in values.items():
        require(key in fields, key, f"unknown parameter; valid: {', '.join(sorted(fields))}")
        ftype = str(fields[key].type)
        low = text.strip().lower()
        if "None" in ftype and low == "none":
            out[key] = None
        elif "bool" in ftype:
            require(low in _BOOLS, key, f"expected a boolean, got {text!r}")
            out[key] = _BOOLS[low]
        elif "float" in ftype:
            try:
                out[key] = float(text)
            except ValueError:
                raise ValueError(f"{key}: expected a number, got {text!r}") from None
        elif "int" in ftype:
            try:
                out[key] = int(text)
            except ValueError:
                raise ValueError(f"{key}: expected an integer, got {text!r}") from None
        else:
            out[key] = text
    return out


_BOOLS = {"true": True, "yes": True, "on": True, "1": True,
          "false": False, "no": False, "off": False, "0": False}
