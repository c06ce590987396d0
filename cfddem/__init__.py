"""The CFD-DEM project's Python package: post-processing, the case layer, the chute's models,
the sweeps and the process runner.

Each module is usable as a library; the commands also as ``cfddem <name>``, ``cfddem-<name>``
or ``python -m cfddem.<name>``. ``cfddem`` (``python -m cfddem``) lists the commands and the
library modules, generated from the modules themselves; ``cfddem/README.md`` describes each.
"""

__all__ = [
    "dump", "foam", "grid", "averaging", "coarse", "steady",
    "profiles", "plots", "compare", "theory", "bridging", "tables", "shallow", "shallowmap",
]
