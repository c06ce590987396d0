"""Fixtures of the geometry tests: OpenFOAM detection, a cache of built meshes (each geometry
is meshed once per session)."""
from __future__ import annotations

import pytest

from cfddem.meshes import foam


@pytest.fixture(scope="session")
def openfoam() -> None:
    """Skip (with the reason) only when the OpenFOAM utilities are genuinely absent."""
    missing = foam.missing_tools()
    if missing:
        pytest.skip(f"OpenFOAM utilities not on PATH: {' '.join(missing)}")


@pytest.fixture(scope="session")
def built(openfoam, tmp_path_factory):
    """built(name, **overrides) -> (params, cfddem.meshes.build.Result, case dir), cached."""
    from cfddem.meshes import params
    from cfddem.meshes.build import make

    cache: dict = {}

    def get(name: str, **overrides):
        key = (name, tuple(sorted(overrides.items())))
        if key not in cache:
            p = params(name, **overrides)
            case = tmp_path_factory.mktemp(name)
            cache[key] = (p, make(p, case), case)
        return cache[key]

    return get
