"""plots: every axis of every PNG of the chute post-processing has a unit; the contraction's
start and end are marked (read back from the matplotlib figures)."""

import re

import numpy as np
import pytest

from cfddem import compare as C
from cfddem import plots as PL
from cfddem import profiles as P
from cfddem.dump import write_dump
from cfddem.tables import read_table
from pp_synth import steady_stream

UNIT = re.compile(r"\[(m|mm|m/s|-|s|kg/s|m\$\^3\$/s|m\$\^2\$)\]$")
Z0, LC = 0.04, 0.05                      # contraction start and length of the synthetic run


def assert_units(fig, name):
    labels = PL.axis_labels(fig)
    assert labels, name
    for xl, yl in labels:
        assert UNIT.search(xl), f"{name}: x label {xl!r} has no unit"
        assert UNIT.search(yl), f"{name}: y label {yl!r} has no unit"


def marks(ax):
    return sorted((ln.get_gid(), float(ln.get_xdata()[0])) for ln in ax.lines
                  if ln.get_gid() in ("contraction start", "contraction end"))


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("plots")
    dump = d / "stream.dump"
    write_dump(dump, steady_stream(12, 600, 0.4, [0, 0, 0], [0.01, 0.006, 0.1]))
    res = P.compute_profiles(str(dump), P.ProfileConfig(
        dt=1e-4, density=2500.0, t_start=0.0, progress=False, cg_widths=(1.0,),
        ref_origin=Z0, ref_length=LC))
    P.write_outputs(res, d / "post")
    return res, d / "post"


def test_profiles_pngs_have_units_and_contraction_marks(run):
    res, _ = run
    figs = P.figures(res, "t")
    assert set(figs) == {"fig3.png", "fig5.png", "timeseries.png"}
    for name, fig in figs.items():
        assert_units(fig, name)
    for name in ("fig3.png", "fig5.png"):
        for ax in figs[name].axes:
            assert marks(ax) == [("contraction end", pytest.approx(Z0 + LC)),
                                 ("contraction start", pytest.approx(Z0))], name
    ylabels = [yl for _, yl in PL.axis_labels(figs["timeseries.png"])]
    assert ylabels[0] == "particles (type 1) [-]"
    assert all(yl.endswith("[kg/s]") and "mass flux" in yl for yl in ylabels[1:])
    # no contraction given: no marks, units all the same
    res2 = P.ProfileResult(res.profile, res.series, res.steady, res.t_steady, res.window,
                           res.fields, meta={k: v for k, v in res.meta.items()
                                             if not k.startswith("contraction")})
    fig = P.figures(res2)["fig5.png"]
    assert_units(fig, "fig5 without contraction")
    assert all(marks(ax) == [] for ax in fig.axes)


def test_dry_vs_wet_figure_reads_units_and_marks_from_the_csvs(run, tmp_path):
    _, post = run
    f = post / "profiles.csv"
    fig = PL.runs_figure([f, f], ["dry", "wet"])
    assert_units(fig, "fig5-dry-vs-wet")
    assert marks(fig.axes[0]) == [("contraction end", pytest.approx(Z0 + LC)),
                                  ("contraction start", pytest.approx(Z0))]
    fig = PL.runs_figure([f], coord="x/L")
    assert_units(fig, "vs x/L")
    assert marks(fig.axes[-1]) == [("contraction end", 1.0), ("contraction start", 0.0)]
    out = tmp_path / "fig.png"
    assert PL.main([str(f), str(f), "--labels", "dry", "wet", "-o", str(out)]) == 0
    assert out.stat().st_size > 5000


def test_overlay_figures_have_units_and_marks(run):
    res, post = run
    prof, meta = read_table(post / "profiles.csv")
    for q, c in (("Fr", "x/L"), ("depth", "z"), ("u", "z"), ("alpha", "x/L"),
                 ("mass_flux", "z"), ("q", "z")):
        ref = C.Series("ref", q, c, np.array([0.0, 1.0]), np.array([1.0, 2.0]), None, 0)
        fig = PL.overlay_figure(prof[c], prof[q], [vars(ref)], q, c, "run",
                                PL.contraction_marks(meta, c))
        assert_units(fig, f"overlay {q} vs {c}")
        assert len(marks(fig.axes[0])) == 2, (q, c)


def test_every_profile_column_has_a_unit(run):
    res, _ = run
    for k in res.profile:
        assert PL.unit(k) != "?", k
    assert PL.unit("omegax") == "1/s" and PL.unit("fz") == "N" and PL.unit("foo") == "?"
