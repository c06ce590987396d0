"""OpenFOAM fields through foamlib: binning of a fake case written with foamlib itself."""

import numpy as np
import pytest

pytest.importorskip("foamlib")
from foamlib import FoamFieldFile  # noqa: E402

from cfddem import foam  # noqa: E402
from cfddem.grid import Grid  # noqa: E402


def write_field(path, value, dims):
    path.parent.mkdir(parents=True, exist_ok=True)
    f = FoamFieldFile(path)
    f.dimensions = dims
    f.internal_field = value


@pytest.fixture
def case(tmp_path):
    (tmp_path / "system").mkdir()
    (tmp_path / "system" / "controlDict").write_text(
        "FoamFile{version 2.0; format ascii; class dictionary; object controlDict;}\n"
        "application pimpleFoam;\n")
    # 4 x 1 x 2 cells of 1 cm, two cells per 2 cm grid cell along x
    c = np.array([[i + 0.5, 0.5, k + 0.5] for i in range(4) for k in range(2)]) * 0.01
    for t, scale in (("0.1", 1.0), ("0.2", 3.0)):
        write_field(tmp_path / t / "C", c, [0, 1, 0, 0, 0, 0, 0])
        write_field(tmp_path / t / "V", np.full(len(c), 1e-6), [0, 3, 0, 0, 0, 0, 0])
        write_field(tmp_path / t / "voidfraction", scale * c[:, 0], [0, 0, 0, 0, 0, 0, 0])
        write_field(tmp_path / t / "U", np.array([0.0, 0.0, scale]), [0, 1, -1, 0, 0, 0, 0])
    return tmp_path


def test_read_and_bin(case):
    assert foam.times(case) == [0.1, 0.2]
    assert foam.cell_centres(case, 0.1).shape == (8, 3)
    u = foam.read_field(case, "U", 0.2)           # uniform vector broadcast to the cells
    assert u.shape == (8, 3) and np.all(u[:, 2] == 3.0)
    grid = Grid.from_bounds((0, 0, 0), (0.04, 0.01, 0.02), (0.02, 0.01, 0.02))
    b = foam.bin_field(grid, foam.cell_centres(case, 0.1), foam.read_field(case, "voidfraction",
                                                                            0.1))
    np.testing.assert_allclose(b[:, 0, 0], [0.01, 0.03])        # mean of x over each bin
    avg = foam.time_average(case, "voidfraction", grid, foam.times(case))
    np.testing.assert_allclose(avg[:, 0, 0], [0.02, 0.06])       # (1 + 3)/2 times that
    uv = foam.time_average(case, "U", grid, [0.1, 0.2])
    assert uv.shape == (2, 1, 1, 3) and np.allclose(uv[..., 2], 2.0)


def test_missing_field_is_a_clear_error(case):
    with pytest.raises(FileNotFoundError, match="alpha.water"):
        foam.read_field(case, "alpha.water", 0.1)
