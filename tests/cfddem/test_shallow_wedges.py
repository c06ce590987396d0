"""The shallow model's exits (cfddem.shallow.Channel ``exit``), the wedges' sudden widening above
all: the plan against cfddem.meshes.chute, the geometry a chute case writes, and the flow through the
step (mass, a lake at rest, the widening's momentum balance and its energy loss)."""

import dataclasses
import json
import re

import numpy as np
import pytest

from cfddem.chutecase import PROJECT, read_preset
from cfddem.meshes.chute import EXITS as MESH_EXITS
from cfddem.meshes.chute import PRESETS, Chute
from cfddem.shallow import (
    EXITS,
    Channel,
    Friction,
    Model,
    classify,
    main,
    read_chute,
)

PAPER = PROJECT / "cases/chuteSlurry/presets/paper"

#: chute-wet with each exit: the contraction at the outlet, or 4.6 cm before it
EXIT_CHUTES = {
    "outlet": dict(PRESETS["chute-wet"]),
    "straight": {**PRESETS["chute-wet"], "contraction_start": 0.07, "exit": "straight"},
    "wedges": {**PRESETS["chute-wet"], "contraction_start": 0.07, "exit": "wedges"},
}


def write_geometry(case, chute):
    """dem/mesh/geometry.json as cfddem.meshes.build.make writes it (family and parameters)."""
    (case / "dem/mesh").mkdir(parents=True)
    (case / "dem/mesh/geometry.json").write_text(json.dumps(
        {"family": type(chute).__name__, "parameters": dataclasses.asdict(chute)}))
    return case / "dem/mesh/geometry.json"


# ------------------------------------------------------------------ the plan
def test_exits_are_the_meshes():
    assert EXITS == MESH_EXITS


@pytest.mark.parametrize("exit", EXITS)
def test_width_is_the_meshes_chute(exit):
    chute = Chute(**EXIT_CHUTES[exit])
    ch = Channel.from_chute(chute)
    assert ch.exit == exit == chute.exit_kind
    z = np.linspace(0, chute.length, 3201)       # holds the contraction's end exactly
    assert np.any(z == ch.z_end)
    np.testing.assert_allclose(ch.width(z), 2 * chute.half_width(z), rtol=1e-14)
    # exact cell means across the kinks and the step (the fine sum split at the step)
    zf = np.linspace(0, chute.length, 7)
    past = ch.z_end + 1e-12                    # just past the step (ROUND_OFF * length)
    fine = [sum(np.trapezoid(ch.width(x), x) for x in
                [np.linspace(a, min(b, ch.z_end), 100001), np.linspace(max(a, past), b, 100001)]
                if x[-1] > x[0]) / (b - a) for a, b in zip(zf[:-1], zf[1:])]
    np.testing.assert_allclose(ch.mean_width(zf[:-1], zf[1:]), fine, rtol=1e-8)


def test_exit_defaults_to_the_contractions_end():
    assert Channel(1.0, 0.1, 0.5, 0.5, 0.5).exit == "outlet"
    assert Channel(1.0, 0.1, 0.5, 0.2, 0.5).exit == "straight"


@pytest.mark.parametrize("kw,message", [
    (dict(contraction_start=0.2, exit="outlet"), "exit: outlet ends the contraction"),
    (dict(contraction_start=0.5, exit="wedges"), "exit: wedges needs a section past"),
    (dict(contraction_start=0.5, exit="straight"), "exit: straight needs a section past"),
    (dict(contraction_start=0.2, exit="funnel"), "exit: must be one of outlet, straight, wedges"),
])
def test_channel_rejects_an_exit_that_does_not_fit(kw, message):
    with pytest.raises(ValueError, match=message):
        Channel(1.0, 0.1, 0.5, contraction_length=0.5, **kw)


# ------------------------------------------------------------------ the case's geometry
def test_geometry_of_the_slurry_paper_preset(tmp_path):
    """The paper preset's mesh entries, as the case writes them: exit wedges, 0.07-0.274 m."""
    chute = Chute(**read_preset(PAPER)["mesh"])
    write_geometry(tmp_path, chute)
    ch = Channel.from_geometry(tmp_path)
    assert (ch.exit, ch.z_start, ch.z_end, ch.b0, ch.bc, ch.phi) == pytest.approx(
        ("wedges", 0.07, 0.274, 0.06, 0.417 * 0.06, 19.0))
    assert ch.width(0.3) == 0.06 and ch.width(0.274) == pytest.approx(0.417 * 0.06)


def test_geometry_that_meshes_build_writes(tmp_path):
    """The real writer: a small wedges chute meshed by cfddem.meshes.build.make."""
    from cfddem.meshes import foam
    from cfddem.meshes.build import make
    missing = foam.missing_tools()
    if missing:
        pytest.skip(f"OpenFOAM utilities not on PATH: {' '.join(missing)}")
    chute = Chute(**{**PRESETS["chute-small"], "contraction_start": 0.02, "exit": "wedges"})
    make(chute, tmp_path, check=False)
    assert Channel.from_geometry(tmp_path / "dem/mesh/geometry.json") == Channel.from_chute(chute)


def test_geometry_without_an_exit_key(tmp_path):
    """A geometry written before the exit was a parameter: the exit from the contraction."""
    par = dataclasses.asdict(Chute(**PRESETS["chute-wet"]))
    del par["exit"]
    (tmp_path / "geometry.json").write_text(json.dumps({"family": "Chute", "parameters": par}))
    assert Channel.from_geometry(tmp_path / "geometry.json").exit == "outlet"


@pytest.mark.parametrize("content,message", [
    (None, "no chute geometry"),
    ("{", "not JSON"),
    ({"family": "Chute"}, "parameters: missing"),
    ({"family": "Constriction", "parameters": {}}, "family: 'Constriction' is not a chute"),
    ({"family": "Chute", "parameters": {"length": 0.3, "funnel": 1}},
     "parameters: unknown key(s) funnel"),
    ({"family": "Chute", "parameters": {**EXIT_CHUTES["wedges"], "exit": "funnel"}},
     "parameters/exit: must be one of"),
])
def test_bad_geometry_names_file_and_key(tmp_path, capsys, content, message):
    path = tmp_path / "dem/mesh/geometry.json"
    if content is not None:
        path.parent.mkdir(parents=True)
        path.write_text(content if isinstance(content, str) else json.dumps(content))
    with pytest.raises((ValueError, FileNotFoundError), match=re.escape(message)) as err:
        read_chute(tmp_path)
    assert str(path) in str(err.value)
    assert main(["--geometry", str(tmp_path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert message in err and str(path) in err


def test_command_on_a_case_geometry(tmp_path, capsys):
    """--geometry: the case's chute (exit and gate included) instead of the preset."""
    chute = Chute(**{**read_preset(PAPER)["mesh"], "gate_height": 0.009})
    write_geometry(tmp_path / "case", chute)
    out = tmp_path / "out"
    assert main(["--geometry", str(tmp_path / "case"), "--friction", "none", "--cells", "160",
                 "--no-plot", "--out", str(out)]) == 0
    inputs = json.loads((out / "summary.json").read_text())["inputs"]
    assert (inputs["exit"], inputs["contraction_start"], inputs["h_gate"]) == ("wedges", 0.07, 0.009)
    assert "exit wedges" in inputs["title"]
    from cfddem.tables import read_table
    prof, _ = read_table(out / "profile_none.csv")
    np.testing.assert_allclose(prof["b"][prof["z"] > 0.275], 0.06, rtol=1e-14)


# ------------------------------------------------------------------ flow through the step
def wedges(F0, ratio, n, outlet="free", h_out=None, initial="dry"):
    """Horizontal frictionless channel, g = 1, gate state (1, F0): 5 straight, the contraction
    over 10, 5 at the full width past the wedges (lengths in units of the gate depth)."""
    ch = Channel(20.0, 1.0, ratio, 5.0, 10.0, 0.0, "wedges")
    return Model(ch, n, Friction(), "gate", outlet, (1.0, F0), g=1.0, h_out=h_out).initial(initial)


#: (F0, b_c/b_0, outlet, h_out, the regime): a subcritical flow held by a deep outlet, and a
#: supercritical one leaving freely
THROUGH = [(0.3, 0.7, "depth", 1.0, "subcritical"), (3.0, 0.7, "free", None, "supercritical")]


def step_states(m):
    """(h, u) of the throat's last cell and of the full-width flow past the step."""
    k = m.step_cell
    return (m.h[k - 1], m.u[k - 1]), (m.h[-3], m.u[-3])


def test_step_sits_on_the_nearest_face():
    m = wedges(3.0, 0.7, 203)                  # the contraction's end, z = 15, is no face
    k = m.step_cell
    assert abs(m.zf[k] - 15.0) <= 0.5 * m.dz
    assert np.all(m.b[k:] == 1.0) and np.all(m.bf[k + 1:] == 1.0)
    assert m.bf[k] == pytest.approx(0.7, abs=0.5 * m.dz * 0.3 / 10.0)   # the wall's slope


# the lake at rest behind the wedges: tests/cfddem/test_shallow.py, with the other lakes


def test_mass_conserved_through_the_step_in_a_closed_chute():
    """A column collapsing down the tilted chute, over the step and back off the end wall."""
    ch = Channel(0.32, 0.06, 0.417, 0.07, 0.204, 19.0, "wedges")
    m = Model(ch, 200, Friction(), "wall", "wall", h_scale=0.01)
    m.set_state(np.where(m.z < 0.08, 0.015, 0.0))
    v0 = m.volume()
    m.run(1.0)
    assert m.h[m.step_cell:].sum() > 0            # it has passed the step
    assert abs(m.volume() - v0) <= 1e-13 * v0
    assert m.volume_clipped <= 1e-13 * v0


@pytest.mark.parametrize("F0,ratio,outlet,h_out,regime", THROUGH)
def test_mass_balance_through_the_step(F0, ratio, outlet, h_out, regime):
    """Open chute: V(t) - V(0) = inflow - outflow during the transient, and Q_out = Q_in once
    steady, subcritical and supercritical through the step."""
    m = wedges(F0, ratio, 200, outlet, h_out, "inflow" if outlet == "depth" else "dry")
    v0 = m.volume()
    m.run(10.0)
    assert m.volume_out > 0
    assert abs(m.volume() - v0 - (m.volume_in - m.volume_out) - m.volume_clipped) \
        <= 1e-12 * m.volume_in
    st = m.run_steady(1e-9, t_max=2000.0)
    assert st.converged and classify(m)[0] == regime
    assert m.flux_out / m.flux_in - 1 == pytest.approx(0.0, abs=1e-10)


@pytest.mark.regression
@pytest.mark.parametrize("F0,ratio,outlet,h_out,regime", THROUGH)
def test_widening_momentum_and_energy(F0, ratio, outlet, h_out, regime):
    """Steady through the step: the momentum balance of the module docstring, with the back
    faces at the throat's depth (subcritical: Borda-Carnot) or at the wide side's
    (supercritical), and not the other; energy lost in both. Regression tolerance: the relation
    holds for the throat's face state, its cell differs by the reconstruction and predictor,
    measured 1.3e-4 (subcritical) and 1.3e-3 (supercritical) on 200 cells; the other choice
    misses it by 2 %."""
    m = wedges(F0, ratio, 200, outlet, h_out, "inflow" if outlet == "depth" else "dry")
    assert m.run_steady(1e-9, t_max=2000.0).converged and classify(m)[0] == regime
    (h1, u1), (h2, u2) = step_states(m)
    wide = h2 * u2 ** 2 + 0.5 * h2 ** 2                  # b_0 = 1, g_n = 1
    borda = ratio * h1 * u1 ** 2 + 0.5 * h1 ** 2
    jet = ratio * (h1 * u1 ** 2 + 0.5 * h1 ** 2) + 0.5 * (1 - ratio) * h2 ** 2
    held, other = (borda, jet) if regime == "subcritical" else (jet, borda)
    assert wide == pytest.approx(held, rel=2e-3)
    assert abs(wide / other - 1) > 1e-2
    assert (h2 > h1) == (regime == "subcritical")     # deepens, or the jet drops
    assert h1 + 0.5 * u1 ** 2 > h2 + 0.5 * u2 ** 2    # energy lost at the step
