"""Reading what cfddem.particlevtk writes, independently of it: VTU files through a VTK
reader (the ``vtk`` module when installed, else meshio) and the .pvd collection's XML, and the
check of a case's collection against its LIGGGHTS dumps (tests/cfddem, tests/cases)."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from cfddem.dump import iter_dump


def read_vtu(path: Path) -> tuple[int, np.ndarray, dict[str, np.ndarray]]:
    """(number of points, points, point data) through a VTK reader."""
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        vtk = None
    if vtk is not None:
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(str(path))
        r.Update()
        g = r.GetOutput()
        n = g.GetNumberOfPoints()
        pts = vtk_to_numpy(g.GetPoints().GetData()) if n else np.empty((0, 3))
        pd = g.GetPointData()
        return n, pts, {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i))
                        for i in range(pd.GetNumberOfArrays())}
    import meshio
    # meshio cannot read an empty piece back: its size from the XML
    n = int(ET.parse(path).getroot().find("UnstructuredGrid/Piece").get("NumberOfPoints"))
    if n == 0:
        return 0, np.empty((0, 3)), {}
    m = meshio.read(path)
    return len(m.points), m.points, dict(m.point_data)


def read_pvd(path: Path) -> list[tuple[float, Path]]:
    root = ET.parse(path).getroot()
    assert root.get("type") == "Collection"
    return [(float(d.get("timestep")), path.parent / d.get("file"))
            for d in root.find("Collection").iter("DataSet")]


def check_against_dumps(case: Path, dt: float) -> list[tuple[float, Path]]:
    """Every frame of the case's dumps (dem/out/dump*.liggghts*) is in dem/out/particles.pvd at
    step x dt, with the dump's particles (count, ids, types, positions, velocity, radius)."""
    frames = {fr.timestep: fr for fr in iter_dump(str(case / "dem/out/dump*.liggghts*"))}
    coll = read_pvd(case / "dem/out/particles.pvd")
    assert [t for t, _ in coll] == sorted(t for t, _ in coll)
    assert len(coll) == len(frames)
    for (t, vtu), step in zip(coll, sorted(frames)):
        fr = frames[step]
        assert t == pytest.approx(step * dt, rel=1e-12, abs=1e-15)
        n, pts, pdata = read_vtu(vtu)
        assert n == len(fr)
        if n:
            np.testing.assert_array_equal(pts, fr.positions())
            np.testing.assert_array_equal(pdata["id"], fr["id"])
            np.testing.assert_array_equal(pdata["type"], fr["type"])
            np.testing.assert_array_equal(pdata["v"], np.column_stack([fr["vx"], fr["vy"],
                                                                        fr["vz"]]))
            np.testing.assert_array_equal(pdata["radius"], fr["radius"])
    return coll
