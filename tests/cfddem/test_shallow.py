"""Width-averaged shallow granular model (cfddem.shallow) against exact results.

Tables of cases, one runner each: the frictionless steady criterion B_crit(F0) found by
bisection, Belanger's standing jump and the Rankine-Hugoniot speed of a bore, Ritter's dam
break, mass conservation, the lake at rest in a contracting (tilted) chute, the normal depth of
Pouliquen's law, arrest under Coulomb friction, the regimes of cfddem.theory.
"""

import dataclasses
import math
import time

import numpy as np
import pytest

from cfddem import theory
from cfddem.closures import G
from cfddem.compare import read_reference
from cfddem.shallow import (
    CONSTANTS,
    Channel,
    Friction,
    Model,
    classify,
    find_jumps,
    friction_from_constants,
    gate_inflow,
    load_constants,
    main,
    profile_figure,
    solve,
)

# ------------------------------------------------------------------ helpers
UP, L = 5.0, 10.0          # inviscid cases: straight part and contraction, in units of h0


def inviscid(F0, ratio, n=200, initial="dry", **kw):
    """Horizontal frictionless channel, g = 1, h0 = 1, gate state (1, F0), free outlet at the
    end of the contraction."""
    ch = Channel(UP + L, 1.0, ratio, UP, L, 0.0)
    m = Model(ch, n, Friction(), "gate", "free", (1.0, F0), g=1.0, **kw)
    return m.initial(initial)


def choked_upstream(m):
    """Frictionless and horizontal: a subcritical stretch upstream of the contraction can only
    be a bore on its way to the gate."""
    if m.h.min() < 1e-2:                 # the front of the filling has not reached the end
        return None
    fr = np.abs(m.u) / np.sqrt(m.gn * m.h)
    up = m.z < m.channel.z_start
    return "choked" if np.any(fr[up] < 0.95) else None


def smooth_passes(F0, ratio, n=200):
    m = inviscid(F0, ratio, n)
    st = m.run_steady(1e-6, t_max=400.0, stop=choked_upstream)
    regime = classify(m)[0]
    assert regime in ("supercritical", "reservoir") or st.stopped_by == "choked", regime
    return st.stopped_by != "choked" and regime == "supercritical"


# ------------------------------------------------------------------ geometry and laws
@pytest.mark.parametrize("preset", ["chute-dry", "chute-wet", "chute-small"])
def test_channel_from_chute(preset):
    from cfddem.meshes.chute import PRESETS, Chute
    chute = Chute(**PRESETS[preset])
    ch = Channel.preset(preset)
    z = np.linspace(0, chute.length, 1001)
    np.testing.assert_allclose(ch.width(z), 2 * chute.half_width(z), rtol=1e-14)
    assert (ch.z_start, ch.z_end, ch.phi) == pytest.approx(
        (chute.z_contraction_start, chute.z_contraction_end, chute.inclination))
    # exact cell means across the kinks of b(z)
    zf = np.linspace(0, chute.length, 7)
    fine = [np.trapezoid(ch.width(x), x) / (b - a)
            for a, b in zip(zf[:-1], zf[1:]) for x in [np.linspace(a, b, 200001)]]
    np.testing.assert_allclose(ch.mean_width(zf[:-1], zf[1:]), fine, rtol=1e-8)


POULIQUEN = [(0.5e-3, 0.5), (2e-3, 1.0), (5e-3, 2.0), (2e-2, 0.3), (1e-2, 5.0)]


@pytest.mark.parametrize("gamma", [0.0, 0.05])
@pytest.mark.parametrize("h,fr", POULIQUEN)
def test_pouliquen_law_inverts_the_flow_rule(h, fr, gamma):
    law = Friction("pouliquen", gamma=gamma)
    mu = float(law.coefficient(h, fr))
    phi = math.degrees(math.atan(mu))
    if fr + gamma > law.beta:
        # Fr = beta h / h_stop(theta) - gamma on the slope whose tangent is mu
        assert law.beta * h / law.h_stop(phi) - gamma == pytest.approx(fr, rel=1e-10)
    else:
        assert mu == pytest.approx(float(law.mu_stop(h)), rel=1e-12)
    # h_stop inverts tan(theta_stop(h))
    assert law.h_stop(math.degrees(math.atan(float(law.mu_stop(h))))) == pytest.approx(h)


def test_pouliquen_implicit_friction_is_the_root():
    law = Friction("pouliquen")
    gn, dt = G * math.cos(math.radians(19)), 2e-3
    h = np.array([1e-3, 3e-3, 1e-2, 3e-2, 1e-2])
    qs = np.array([1e-3, 2e-3, 5e-3, 2e-2, 1e-6])
    x = law.implicit(qs, h, dt, gn)
    moving = x > 0
    mu = law.coefficient(h, x / (h * np.sqrt(gn * h)))
    np.testing.assert_allclose((x + dt * gn * h * mu)[moving], qs[moving], rtol=1e-12)
    # the static ones are held: even mu(h, 0) stops them within the step
    assert np.all(qs[~moving] <= dt * gn * h[~moving] * law.coefficient(h[~moving], 0.0))


def test_constants_are_marked_uncalibrated():
    c = load_constants()
    assert "uncalibrated literature defaults" in str(c["status"])
    assert "UNCALIBRATED LITERATURE DEFAULTS" in CONSTANTS.read_text()
    f = friction_from_constants("pouliquen", c, 19.0)
    assert (f.delta1, f.delta2, f.beta, f.gamma) == (20.9, 32.76, 0.136, 0.0)
    assert friction_from_constants("coulomb", c, 19.0).mu == pytest.approx(
        math.tan(math.radians(19)))
    assert friction_from_constants("coulomb", c, 19.0, mu=0.4).mu == 0.4
    assert friction_from_constants("pouliquen", c, 19.0, delta1=18.0).delta1 == 18.0


# ------------------------------------------------------------------ well-balancing, mass
LAKES = [(0.0, "none"), (19.0, "none"), (19.0, "coulomb"), (25.0, "pouliquen"),
         (0.0, "pouliquen")]


# the contraction ending at the outlet (300 cells), and the wedges' exit with the width back to b0
# past their blunt ends (301 cells: the step on a face, not a cell centre)
LAKE_CHANNELS = {"outlet": (Channel(0.32, 0.06, 0.417, 0.116, 0.204, 0.0), 300),
                 "wedges": (Channel(0.32, 0.06, 0.417, 0.07, 0.204, 0.0, "wedges"), 301)}


@pytest.mark.parametrize("exit_,phi,law", [("outlet", *r) for r in LAKES]
                         + [("wedges", 0.0, "none"), ("wedges", 19.0, "none"),
                            ("wedges", 19.0, "coulomb")])
def test_lake_at_rest_in_a_contracting_chute(exit_, phi, law):
    """u = 0 with a level surface (h = eta + z tan(phi)) through b0 -> 0.417 b0 (and, with the
    wedges, back to b0) stays at rest to round-off, frictionless or not."""
    base, cells = LAKE_CHANNELS[exit_]
    ch = dataclasses.replace(base, phi=phi)
    fr = {"none": Friction(), "coulomb": Friction("coulomb", mu=0.1),
          "pouliquen": Friction("pouliquen")}[law]
    m = Model(ch, cells, fr, "wall", "wall", h_scale=0.01)
    h0 = 0.01 + m.z * math.tan(math.radians(phi))
    m.set_state(h0)
    for _ in range(2000):
        m.step(2e-4)
    assert np.max(np.abs(m.u)) < 1e-12
    np.testing.assert_allclose(m.h, h0, rtol=1e-12)


def test_static_heap_is_held_by_coulomb_friction():
    """A ramp steeper than nothing but flatter than the friction angle: exactly at rest."""
    ch = Channel(0.3, 0.05, 0.5, 0.1, 0.15, 10.0)
    m = Model(ch, 200, Friction("coulomb", mu=0.6), "wall", "wall", h_scale=0.01)
    h0 = 0.02 - 0.04 * m.z                      # surface slope -0.04 + tan(10 deg) < 0.6
    m.set_state(h0)
    m.run(1.0)
    assert np.all(m.q == 0.0)
    np.testing.assert_allclose(m.h, h0, rtol=1e-12)


@pytest.mark.parametrize("law", ["none", "coulomb", "pouliquen"])
def test_mass_conserved_in_a_closed_chute(law):
    """A column collapsing down a tilted, contracting, closed chute: sum b h dz is constant to
    round-off (wet/dry fronts included)."""
    ch = Channel(0.32, 0.06, 0.417, 0.116, 0.204, 19.0)
    fr = {"none": Friction(), "coulomb": Friction("coulomb", mu=0.3),
          "pouliquen": Friction("pouliquen", delta1=15.0)}[law]
    m = Model(ch, 200, fr, "wall", "wall", h_scale=0.01)
    m.set_state(np.where(m.z < 0.08, 0.015, 0.0))
    v0 = m.volume()
    m.run(1.5)
    assert abs(m.volume() - v0) <= 1e-13 * v0
    assert m.volume_clipped <= 1e-13 * v0
    assert np.max(np.abs(m.u)) > 0 or law != "none"


@pytest.mark.parametrize("law", ["none", "coulomb", "pouliquen"])
def test_mass_balance_through_gate_and_outlet(law):
    """Open chute (the Fig. 4 inflow) during the transient: V(t) - V(0) = inflow - outflow."""
    ch = Channel.preset("chute-wet")
    fr = friction_from_constants(law, load_constants(), ch.phi)
    inflow = gate_inflow(0.011, 0.17, 0.25, 0.6)
    m = Model(ch, 200, fr, "gate", "free", inflow).initial("dry")
    m.run(3.0)
    vin = m.volume_in
    assert vin == pytest.approx(inflow[1] * ch.b0 * 3.0, rel=1e-12)   # the gate flux, exactly
    assert abs(m.volume() - (vin - m.volume_out) - m.volume_clipped) <= 1e-12 * vin


# ------------------------------------------------------------------ exact solutions
def ritter(x, t, x0=0.5):
    xi = (x - x0) / t
    return np.where(xi < -1.0, 1.0, np.where(xi > 2.0, 0.0, (2.0 - xi) ** 2 / 9.0))


def test_dam_break_converges_to_ritter():
    """h0 = 1, g = 1 released onto a dry bed: L1 error (per unit length) small and falling
    with the mesh at first order or better (the dry front and the rarefaction's edge)."""
    errors = []
    for n in (100, 200, 400, 800):
        m = Model(Channel(1.0, 1.0, 1.0, 0.0, 1.0), n, Friction(), "wall", "transmissive",
                  g=1.0, h_scale=1.0)
        m.set_state(np.where(m.z < 0.5, 1.0, 0.0))
        m.run(0.15)
        errors.append(float(np.mean(np.abs(m.h - ritter(m.z, m.t)))))
        assert m.volume_clipped == 0.0
    assert errors[-1] < 1e-3
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 0.9), (errors, orders)


BELANGER = [2.0, 3.0, 4.0]


@pytest.mark.parametrize("F1", BELANGER)
def test_belanger_jump_stands(F1):
    """Supercritical (1, F1) meeting its conjugate depth h2/h1 = (sqrt(1+8F1^2)-1)/2, held by
    that depth at the outlet: the jump stays where it was put."""
    r = float(theory.jump_depth_ratio(F1))
    assert r == pytest.approx((math.sqrt(1 + 8 * F1 ** 2) - 1) / 2)
    ch = Channel(10.0, 1.0, 1.0, 0.0, 10.0)
    m = Model(ch, 200, Friction(), "gate", "depth", (1.0, F1), h_out=r, g=1.0)
    m.set_state(np.where(m.z < 5, 1.0, r), np.where(m.z < 5, F1, F1 / r))
    z0 = find_jumps(m.z, m.profile()["Fr"])[0]
    m.run(30.0)                                      # > 10 passages of the slowest wave
    zj = find_jumps(m.z, m.profile()["Fr"])
    assert len(zj) == 1 and abs(zj[0] - z0) < 2 * m.dz
    assert m.h[-20:] == pytest.approx(r, rel=1e-6)
    assert m.h[:20] == pytest.approx(1.0, rel=1e-12)


@pytest.mark.parametrize("F1", BELANGER)
@pytest.mark.parametrize("strength", [1.1, 1.5])
def test_bore_speed_is_rankine_hugoniot(F1, strength):
    """A bore of depth h2 = strength x the conjugate depth running into the supercritical
    stream (1, F1): the Rankine-Hugoniot state behind it, u1 - s = sqrt(g h2 (h1+h2)/(2 h1)),
    and the bore at z0 + s t after t (within a cell); upstream the stream stays exact, behind
    the bore the state is the RH one on average (a slowly moving captured shock sheds small
    waves behind it, +-1 %: the known start-up/slow-shock noise of shock capturing)."""
    h2 = strength * float(theory.jump_depth_ratio(F1))
    s = F1 - math.sqrt(h2 * (1.0 + h2) / 2.0)
    u2 = s + (F1 - s) / h2
    assert s < 0
    ch = Channel(10.0, 1.0, 1.0, 0.0, 10.0)
    m = Model(ch, 400, Friction(), "gate", "transmissive", (1.0, F1), g=1.0)
    z0 = 8.0
    m.set_state(np.where(m.z < z0, 1.0, h2), np.where(m.z < z0, F1, u2))
    t = 4.0 / abs(s)
    m.run(t)
    zj = find_jumps(m.z, m.profile()["Fr"])
    assert len(zj) == 1 and abs(zj[0] - (z0 + s * t)) < m.dz
    k = np.searchsorted(m.z, zj[0])
    assert m.h[k - 10] == pytest.approx(1.0, rel=1e-9)
    behind = slice(k + 5, k + 45)
    assert np.mean(m.h[behind]) == pytest.approx(h2, rel=1e-2)
    assert np.mean(m.q[behind]) == pytest.approx(h2 * u2, abs=1e-2 * F1)


# ------------------------------------------------------------------ theory
@pytest.mark.parametrize("F0", [2.0, 3.0, 4.0])
def test_critical_ratio_by_bisection(F0):
    """Smooth supercritical flow through b_c/b_0 iff b_c/b_0 >= F0 (3/(2+F0^2))^(3/2): the
    model's critical ratio (empty chute filling, bisection) within 1 %."""
    lo, hi = 0.05, 0.99
    assert smooth_passes(F0, hi) and not smooth_passes(F0, lo)
    while hi - lo > 0.004 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if smooth_passes(F0, mid) else (mid, hi)
    b_model, b_theory = 0.5 * (lo + hi), float(theory.critical_ratio(F0))
    assert b_model == pytest.approx(b_theory, rel=0.01)


# (F0, b_c/b_0 as a fraction between B_crit and B_jump or absolute, start, model regime)
REGIMES = [
    (3.0, 0.9, "dry", "supercritical"),
    (3.0, 0.9, "filled", "supercritical"),
    (3.0, 0.3, "dry", "reservoir"),
    (3.0, 0.3, "filled", "reservoir"),
    (3.0, "mid", "dry", "supercritical"),       # theory: multiple states, smooth one reached
    (2.0, "mid", "dry", "supercritical"),
    (2.0, "mid", "filled", "reservoir"),        # theory: a steady jump; see the next test
    (1.5, 0.5, "dry", "reservoir"),
]


@pytest.mark.parametrize("F0,ratio,initial,expected", REGIMES)
def test_regimes_agree_with_theory(F0, ratio, initial, expected):
    bc, bj = float(theory.critical_ratio(F0)), float(theory.jump_ratio_boundary(F0))
    B = 0.5 * (bc + bj) if ratio == "mid" else ratio
    m = inviscid(F0, B, 200, initial)
    st = m.run_steady(1e-6)
    assert st.converged
    regime = classify(m)[0]
    assert regime == expected
    pred = theory.predict(F0, B)
    allowed = {pred.regime} | ({"supercritical", "reservoir"} if pred.multiple_states else set())
    assert regime in allowed
    if regime == "reservoir":
        # the chute fills to the reservoir of theory: subcritical, critical at the throat
        assert m.h[0] == pytest.approx(theory._reservoir_depth(F0, B), rel=5e-3)
        assert m.flux_out == pytest.approx(m.flux_in, rel=1e-8)


@pytest.mark.parametrize("F0", [2.0, 3.0])
def test_filled_start_boundary_is_b_jump(F0):
    """A chute that starts blocked keeps its reservoir below B_jump and is washed out above."""
    bj = float(theory.jump_ratio_boundary(F0))
    for f, expected in ((0.97, "reservoir"), (1.03, "supercritical")):
        m = inviscid(F0, f * bj, 150, "filled")
        m.run_steady(1e-5, t_max=2000.0)
        assert classify(m)[0] == expected, f


@pytest.mark.parametrize("F0,s", [(3.0, 0.5), (2.0, 0.3)])
def test_steady_jump_stands_where_theory_puts_it_but_is_unstable(F0, s):
    """Theory's jump in the contraction (B between B_crit and B_jump) is a fixed point of the
    model: placed there it stays, with the Belanger ratio across it. Displaced by 3 % of L it
    does not come back: downstream it is washed out, upstream it runs to the gate."""
    bc, bj = float(theory.critical_ratio(F0)), float(theory.jump_ratio_boundary(F0))
    B = bc + s * (bj - bc)
    pred = theory.predict(F0, B)

    def placed(shift, n=400):
        """Theory's profile with the jump at x_j/L + shift: the supercritical branch of the
        inflow's energy before it, the subcritical one critical at the throat after it."""
        m = inviscid(F0, B, n)
        x = np.clip((m.z - UP) / L, 0.0, 1.0)
        b = 1.0 - (1.0 - B) * x
        sup = theory.smooth_depth(F0, b, 1.0 + 0.5 * F0 ** 2, "super")
        sub = theory.smooth_depth(F0, b, 1.5 * (F0 / B) ** (2 / 3), "sub")
        h = np.where((m.z - UP) / L < pred.jump_position + shift, sup, sub)
        h = np.where(np.isfinite(h), h, (F0 / B) ** (2 / 3))          # the throat, critical
        return m.set_state(h, F0 / (h * b))

    m = placed(0.0)
    m.run(3 * (UP + L) / F0)
    zj = find_jumps(m.z, m.profile()["Fr_gcos"])
    assert len(zj) == 1
    assert (zj[0] - UP) / L == pytest.approx(pred.jump_position, abs=0.01)
    k = np.searchsorted(m.z, zj[0])
    ha, hb = m.h[k - 4], m.h[k + 4]
    fa = m.q[k - 4] / ha ** 1.5
    assert hb / ha == pytest.approx(float(theory.jump_depth_ratio(fa)), rel=0.03)
    for shift, fate in ((0.03, "supercritical"), (-0.03, "reservoir")):
        m = placed(shift, 200)
        m.run_steady(1e-6, t_max=3000.0, polish_below=None)
        assert classify(m)[0] == fate


# ------------------------------------------------------------------ friction laws
def test_pouliquen_normal_depth():
    """Subcritical uniform flow on 25 deg: depth where mu(h, Fr) = tan(phi), i.e.
    Fr = beta h/h_stop(phi), to 1e-4 mid-chute (the friction is implicit)."""
    law = Friction("pouliquen")
    phi, h_n = 25.0, 0.01
    gn = G * math.cos(math.radians(phi))
    q = law.beta * math.sqrt(gn) * h_n ** 2.5 / law.h_stop(phi)
    res = solve(Channel(2.0, 0.1, 1.0, 0.0, 2.0, phi), (1.3 * h_n, q), law, 200, "inflow")
    assert res.steady.converged
    mid = (res.profile["z"] > 0.5) & (res.profile["z"] < 1.5)
    np.testing.assert_allclose(res.profile["depth"][mid], h_n, rtol=1e-4)


@pytest.mark.parametrize("wall_mu", [0.1, 0.2])
def test_side_wall_friction_normal_depth(wall_mu):
    """Pouliquen's law plus side walls: the uniform depth solves
    mu(h, Fr) + mu_w h/b = tan(phi) at the flux q (root found here by bisection), to 1e-4."""
    law = Friction("pouliquen")
    phi, b, q = 25.0, 0.2, 2.0e-3
    gn = G * math.cos(math.radians(phi))

    def excess(h):
        return (float(law.coefficient(h, q / h / math.sqrt(gn * h))) + wall_mu * h / b
                - math.tan(math.radians(phi)))
    lo, hi = 1e-4, 0.02          # thin and fast: mu near tan d2; deep and slow: below tan(phi)
    assert excess(lo) > 0 > excess(hi)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) > 0 else (lo, mid)
    h_n = 0.5 * (lo + hi)
    res = solve(Channel(2.0, b, 1.0, 0.0, 2.0, phi), (1.05 * h_n, q), law, 200, "inflow",
                wall_mu=wall_mu)
    assert res.steady.converged
    # subcritical: the free overfall's drawdown reaches upstream from the outlet
    mid = (res.profile["z"] > 0.1) & (res.profile["z"] < 1.0)
    np.testing.assert_allclose(res.profile["depth"][mid], h_n, rtol=1e-4)
    without = solve(Channel(2.0, b, 1.0, 0.0, 2.0, phi), (1.05 * h_n, q), law, 200, "inflow")
    assert np.all(without.profile["depth"][mid] < 0.99 * h_n)   # the walls hold it back


def test_coulomb_friction_arrests_a_released_mass():
    """mu = 0.45 > tan(19 deg): the avalanche stops for good, q exactly zero, mass kept."""
    ch = Channel(1.0, 0.1, 0.5, 0.3, 0.4, 19.0)
    m = Model(ch, 200, Friction("coulomb", mu=0.45), "wall", "wall", h_scale=0.01)
    m.set_state(np.where(m.z < 0.2, 0.01, 0.0))
    v0 = m.volume()
    m.run(0.05)
    assert np.abs(m.q).max() > 0
    m.run(1.0)
    assert np.all(m.q == 0.0)
    h = m.h.copy()
    m.run(1.5)
    np.testing.assert_array_equal(m.h, h)
    assert m.volume() == pytest.approx(v0, rel=1e-13)


# ------------------------------------------------------------------ the chute paper's Fig. 4
FIG4 = [("none", "supercritical"), ("coulomb", "reservoir"), ("pouliquen", "reservoir")]


@pytest.mark.parametrize("law,regime", FIG4)
def test_fig4_chute(law, regime):
    """phi 19 deg, b_c/b_0 0.417, gate 1.1 cm, U_in 0.17 m/s, alpha_in 0.25 (alphaBulk 0.6):
    regime per law, steady, in/out flux balance, and CPU time of the steady profile."""
    ch = Channel.preset("chute-wet")
    c = load_constants()
    inflow = gate_inflow(0.011, 0.17, 0.25, float(c["alphaBulk"]))
    t0 = time.process_time()
    res = solve(ch, inflow, friction_from_constants(law, c, ch.phi), 200, "dry", lid=0.018,
                alpha_bulk=float(c["alphaBulk"]))
    cpu = time.process_time() - t0
    assert res.regime == regime
    assert res.steady.converged
    assert abs(res.mass_balance) < 1e-8
    np.testing.assert_allclose(res.profile["q_solid"], 0.25 * 0.17 * 0.011 * 0.06, rtol=2e-2)
    print(f"{law}: {regime}, {cpu:.2f} s of CPU (its cost is measured in bench: model_levels)")


def test_command_writes_profiles_reference_and_png(tmp_path):
    out = tmp_path / "shallow"
    assert main(["--friction", "none", "coulomb", "--cells", "200", "--out", str(out)]) == 0
    for law in ("none", "coulomb"):
        series = read_reference(out / f"reference_{law}.csv")
        keys = {(s.quantity, s.coordinate) for s in series}
        assert {("depth", "z"), ("u", "z"), ("Fr", "z"), ("Fr_gcos", "x/L"), ("q", "z")} <= keys
        assert (out / f"profile_{law}.csv").is_file()
    assert (out / "profiles.png").stat().st_size > 0
    assert "uncalibrated" in (out / "summary.json").read_text()


def test_figure_has_units_and_contraction_marks():
    ch = Channel.preset("chute-wet")
    res = solve(ch, gate_inflow(0.011, 0.17, 0.25, 0.6), Friction(), 200)
    fig = profile_figure([(res, "none")], ch)
    for ax in fig.axes:
        assert "[" in ax.get_ylabel() and "]" in ax.get_ylabel()
        gids = {ln.get_gid() for ln in ax.get_lines()}
        assert {"contraction start", "contraction end"} <= gids
    assert fig.axes[-1].get_xlabel() == "stream position z [m]"


BAD = [
    (["--ratio", "1.5"], "ratio"),
    (["--contraction-start", "0.2"], "past the chute"),
    (["--alpha-in", "0"], "solid fractions"),
    (["--preset", "nope"], "unknown preset"),
    (["--friction", "pouliquen", "--delta1", "40"], "delta1 < delta2"),
    (["--wall-mu", "-0.1"], "wall_mu"),
]


@pytest.mark.parametrize("args,message", BAD)
def test_bad_inputs_give_clear_errors(args, message, capsys, tmp_path):
    assert main(args + ["--out", str(tmp_path)]) == 2
    assert message in capsys.readouterr().err


def test_model_rejects_bad_set_up():
    ch = Channel(1.0, 0.1, 0.5, 0.2, 0.5)
    with pytest.raises(ValueError, match="gate inlet needs inflow"):
        Model(ch, 50)
    with pytest.raises(ValueError, match="h_out"):
        Model(ch, 50, inlet="wall", outlet="depth")
    with pytest.raises(ValueError, match="friction law"):
        Friction("viscous")
    with pytest.raises(ValueError, match="past the chute"):
        Channel(1.0, 0.1, 0.5, 0.8, 0.5)
