"""Parametric geometries of the project as code: one module per geometry family.

Each family is a frozen dataclass of physical parameters (SI units) with a ``prism()`` method
returning the one :class:`~cfddem.meshes.prism.Prism` from which the OpenFOAM mesh, the LIGGGHTS STL
walls and the wall-particle data file are all produced (:func:`cfddem.meshes.build.make`).
"""
from __future__ import annotations

from typing import Any

from . import chute, constriction
from .chute import Chute
from .constriction import Constriction

FAMILIES: dict[str, type] = {"chute": Chute, "constriction": Constriction}

#: preset name -> (family, parameter overrides); a family name alone means its defaults
PRESETS: dict[str, tuple[str, dict[str, Any]]] = {
    **{name: ("chute", kw) for name, kw in chute.PRESETS.items()},
    **{name: ("constriction", kw) for name, kw in constriction.PRESETS.items()},
    **{name: (name, {}) for name in FAMILIES},
}


def params(name: str, **overrides: Any) -> Chute | Constriction:
    """Parameters of preset or family ``name`` with ``overrides`` applied (validated)."""
    if name not in PRESETS:
        raise ValueError(f"geometry: unknown name {name!r}; known: {', '.join(sorted(PRESETS))}")
    family, kw = PRESETS[name]
    cls = FAMILIES[family]
    # an override of one of a group of alternative parameters replaces the preset's choice
    for group in getattr(cls, "ALTERNATIVES", ()):
        if set(group) & set(overrides):
            kw = {k: v for k, v in kw.items() if k not in group}
    return cls(**{**kw, **overrides})


__all__ = ["Chute", "Constriction", "FAMILIES", "PRESETS", "params"]
