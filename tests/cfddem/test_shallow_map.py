"""Regime map (cfddem.shallowmap): the model's regimes on a grid against theory's curves, the
CSV/PNG, and DEM runs placed on it."""

import math

import pytest

from cfddem import theory
from cfddem.shallowmap import (
    Run,
    compute_map,
    main,
    map_figure,
    model_point,
    normalise_regime,
    place_runs,
    read_map,
    read_runs,
    to_gcos,
    write_map,
)

GRID_FR = [2.0, 4.0]
GRID_B = [0.2, 0.6, 0.95]


def expected(F0, B, history):
    """The model's regime from theory's curves: a dry start chokes below B_crit, a filled
    start stays choked below B_jump."""
    bound = theory.critical_ratio(F0) if history == "dry" else theory.jump_ratio_boundary(F0)
    return "supercritical" if B >= bound else "reservoir"


@pytest.fixture(scope="module")
def grid():
    return compute_map(GRID_FR, GRID_B, settings=("none",), n=100)


def test_grid_follows_theory_curves(grid):
    assert len(grid) == len(GRID_FR) * len(GRID_B) * 2
    for p in grid:
        bc, bj = theory.critical_ratio(p.F0), theory.jump_ratio_boundary(p.F0)
        assert min(abs(p.ratio / bc - 1), abs(p.ratio / bj - 1)) > 0.03   # away from curves
        assert p.regime == expected(p.F0, p.ratio, p.history), p
        assert p.steady
        assert p.theory == theory.predict(p.F0, p.ratio).regime


@pytest.mark.parametrize("F0,B", [(2.0, 0.6), (4.0, 0.2)])
def test_balanced_coulomb_matches_frictionless(F0, B):
    """mu = tan(19 deg) on 19 deg: friction cancels the slope wherever the flow moves."""
    for h in ("dry", "filled"):
        assert model_point(F0, B, "coulomb", 19.0, h, 100).regime == \
            model_point(F0, B, "none", 19.0, h, 100).regime


def test_map_csv_round_trip_and_figure(grid, tmp_path):
    path = write_map(grid, tmp_path / "map.csv")
    back = read_map(path)
    assert [(p.F0, p.ratio, p.history, p.regime) for p in back] == \
        [(p.F0, p.ratio, p.history, p.regime) for p in grid]
    fig = map_figure(back, [Run(2.5, 0.38, "reservoir", "dry DEM")])
    for ax in fig.axes:
        assert ax.get_xlabel().endswith("[-]") and ax.get_ylabel().endswith("[-]")
    labels = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert "dry DEM: reservoir" in labels


def test_place_runs():
    f = to_gcos(2.5, "g", 19.0)                     # the paper's Fr = u/sqrt(g h) = 2.5
    assert f == pytest.approx(2.5 / math.sqrt(math.cos(math.radians(19))))
    rows = place_runs([Run(f, 0.38, "reservoir", "chuteDry paper"),
                       Run(3.0, 0.9, normalise_regime("smooth"), "fast")], n=100)
    assert rows[0]["theory"] == "reservoir" and rows[0]["theory_agrees"]
    assert rows[0]["model_none_dry"] == "reservoir" and rows[0]["model_none_agrees"]
    assert rows[1]["observed"] == "supercritical" and rows[1]["model_none_agrees"]


def test_runs_file_and_errors(tmp_path):
    p = tmp_path / "runs.csv"
    p.write_text("# DEM runs\nF0,ratio,regime,label\n2.0,0.3,choked,a\n3.0,0.9,supercritical,\n")
    runs = read_runs(p)
    assert [(r.regime, r.label) for r in runs] == [("reservoir", "a"), ("supercritical", "run 2")]
    p.write_text("F0,regime\n2,jump\n")
    with pytest.raises(ValueError, match="missing column"):
        read_runs(p)
    with pytest.raises(ValueError, match="unknown regime"):
        normalise_regime("sideways")


def test_command(tmp_path, capsys):
    out = tmp_path / "map"
    assert main(["--fr", "3", "--ratios", "0.3", "0.9", "--settings", "none", "--cells", "100",
                 "--dem", "2.5", "0.38", "reservoir", "paper dry", "--fr-convention", "g",
                 "--out", str(out)]) == 0
    assert (out / "regime_map.png").stat().st_size > 0
    rows = (out / "regime_map.csv").read_text().splitlines()
    assert sum(not r.startswith("#") for r in rows) == 1 + 2 * 2
    assert "paper dry" in (out / "dem_runs.csv").read_text()
    # replot from the CSV; a bad run gives exit status 2
    assert main(["--from-csv", str(out / "regime_map.csv"), "--out", str(out)]) == 0
    assert main(["--dem", "2", "1.5", "reservoir", "x", "--from-csv",
                 str(out / "regime_map.csv"), "--out", str(out)]) == 2
    assert "ratio" in capsys.readouterr().err
