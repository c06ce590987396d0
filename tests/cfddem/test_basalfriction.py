"""cfddem.basalfriction: the basal friction law recovered from uniform-chute runs.

Synthetic runs integrate du/dt = g sin(phi) - mu(h, Fr) g cos(phi) exactly (fine Euler steps)
for a known law; the fit must give the law back, the bootstrap must be finite, the constants
dictionary must be one the shallow model reads, and bad input must name the file.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cfddem.basalfriction import law, main
from cfddem.closures import G
from cfddem.shallow import friction_from_constants, load_constants

TRUE = {"tan_delta1": 0.12, "tan_delta2": 0.40, "c": 0.6}
DP, AREA, N = 1e-3, 2.88e-4, 1500


def write_run(folder, phi, H, t_end=2.0, dt=1e-4):
    """A fix ave/time file (step, t, u, <y>, count) every 0.01 s of the exact momentum balance,
    the layer depth H (<y> = H/2), starting at 0.05 m/s."""
    g, c, s = G, math.cos(math.radians(phi)), math.sin(math.radians(phi))
    u, t, rows, nxt = 0.05, 0.0, [], 0.0
    while t <= t_end + 1e-12:
        if t >= nxt - 1e-12:
            rows.append(f"{round(t / 2.5e-5)} {t:.6g} {u:.10g} {H / 2:.10g} {N}")
            nxt += 0.01
        fr = u / math.sqrt(g * c * H)
        u += dt * (g * s - float(law(TRUE, H, fr, DP)) * g * c)
        t += dt
    p = folder / f"phi{phi:g}_H{H:g}.dat"
    p.write_text("# Time-averaged data\n# TimeStep v_t c_uz c_ym v_n\n" + "\n".join(rows) + "\n")
    return p


@pytest.fixture(scope="module")
def fitted(tmp_path_factory):
    d = tmp_path_factory.mktemp("bf")
    files = [write_run(d, phi, H) for phi in (15, 19, 23) for H in (0.003, 0.006)]
    out = d / "out"
    assert main([str(f) for f in files] + ["--dp", str(DP), "--area", str(AREA),
                                           "--bootstrap", "20", "--out", str(out)]) == 0
    return out, json.loads((out / "fit.json").read_text())


def test_the_law_is_recovered(fitted):
    _, fit = fitted
    for h in (0.003, 0.006):
        for fr in (1.0, 2.0, 3.0):
            assert float(law(fit, h, fr, DP)) == pytest.approx(float(law(TRUE, h, fr, DP)),
                                                               abs=2e-3)
    assert fit["rms_residual"] < 2e-3
    assert all(math.isfinite(v) for v in fit["bootstrap_std"].values())


def test_solid_fraction_of_the_layer(fitted):
    _, fit = fitted
    expected = N * math.pi / 6 * DP ** 3 / (AREA * 0.003)
    assert min(fit["alpha_layer_range"]) == pytest.approx(N * math.pi / 6 * DP ** 3
                                                          / (AREA * 0.006), rel=1e-6)
    assert max(fit["alpha_layer_range"]) == pytest.approx(expected, rel=1e-6)


def test_the_model_reads_the_calibrated_dictionary(fitted):
    out, fit = fitted
    const = load_constants(out / "shallowProperties")
    assert str(const["status"]).strip('"').startswith("calibrated")
    f = friction_from_constants("pouliquen", const, 19.0)
    assert f.tan1 == pytest.approx(fit["tan_delta1"], rel=1e-5)
    assert float(f.coefficient(0.004, 2.0)) == pytest.approx(float(law(fit, 0.004, 2.0, DP)),
                                                             rel=1e-5)
    assert float(const["alphaBulk"]) == pytest.approx(fit["alpha_layer_median"], rel=1e-3)
    assert (out / "friction.png").stat().st_size > 10_000
    header = (out / "samples.csv").read_text().splitlines()[0]
    assert header == "phi_deg,H_m,t_s,u_m_s,h_m,Fr,mu_eff,alpha"


def test_bad_input_names_the_file(tmp_path, capsys):
    bad = tmp_path / "floor_0.dat"
    bad.write_text("1 2 3 4 5\n")
    assert main([str(bad), "--dp", "1e-3", "--area", "1e-4", "--out", str(tmp_path)]) == 2
    assert "floor_0.dat: name must be phi<deg>_H<m>.dat" in capsys.readouterr().err
    short = tmp_path / "phi19_H0.005.dat"
    short.write_text("1 0.01 0.1 0.002 10\n")
    assert main([str(short), "--dp", "1e-3", "--area", "1e-4", "--out", str(tmp_path)]) == 2
    assert "fewer than 10 samples" in capsys.readouterr().err


def test_samples_are_the_momentum_balance(tmp_path):
    """A layer in uniform acceleration a: mu = tan(phi) - a/(g cos(phi)) in every window."""
    from cfddem.basalfriction import samples
    t = np.arange(0, 2.001, 0.01)
    a, phi = 0.3, 20.0
    series = np.column_stack([t, 0.1 + a * t, np.full_like(t, 0.002), np.full_like(t, 100)])
    s = samples(phi, series, DP, 0.0, 0.3, 0.1, 0.02, AREA)
    expected = math.tan(math.radians(phi)) - a / (G * math.cos(math.radians(phi)))
    np.testing.assert_allclose(s[:, 4], expected, rtol=1e-9)
    np.testing.assert_allclose(s[:, 2], 0.004, rtol=1e-12)
