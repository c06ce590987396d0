"""Reference tables for the compiled force models: each row's expected value
was computed by hand from the published formula (Beetstra's five values are
the issue's own), and is compared with what the real model in libcoupling
returns through the test application forceModelTable."""
from __future__ import annotations

import math
import re

import pytest

from cfddem.closures import G
from cfddem.foamcase import run

RHO, NU, D = 1000.0, 1e-6, 1e-3
MU = RHO * NU

# model type, extra entries, eps, Re, expected, what is compared, tolerance
#   Fnorm_eps: beta/(3 pi mu d eps), Re = rho eps |u| d/mu       (Beetstra, Di Felice)
#   Fnorm:     beta/(3 pi mu d),     Re = rho |u| d/mu            (Schiller-Naumann, Gidaspow)
#   beta:      beta [kg/s]; addedMass: carried mass / (rho V); Fz: explicit z-force / (rho V g)
TABLE = [
    ("Beetstra", "", 0.6, 1, 11.843, "Fnorm_eps", 1e-4),
    ("Beetstra", "", 0.6, 10, 13.464, "Fnorm_eps", 1e-4),
    ("Beetstra", "", 0.6, 100, 30.742, "Fnorm_eps", 1e-4),
    ("Beetstra", "", 0.9, 10, 3.218, "Fnorm_eps", 1e-4),
    ("Beetstra", "", 0.4, 50, 64.771, "Fnorm_eps", 1e-4),
    # Di Felice (1994): f = 1/2 Cd(Re) rho pi d^2/4 Us^2 eps^-chi, Us = eps|u|, Dallavalle
    # Cd = (0.63 + 4.8/sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2):
    # F = Cd Re eps^-chi / 24 (the one eps dependence is eps^-chi, no further factor eps)
    ("DiFelice", "", 0.6, 1, 7.3015, "Fnorm_eps", 1e-4),
    ("DiFelice", "", 0.6, 10, 9.4929, "Fnorm_eps", 1e-4),
    ("DiFelice", "", 0.6, 100, 25.3523, "Fnorm_eps", 1e-4),
    ("DiFelice", "", 0.9, 10, 2.6722, "Fnorm_eps", 1e-4),
    ("DiFelice", "", 0.4, 50, 59.0618, "Fnorm_eps", 1e-4),
    ("SchillerNaumann", "", 1.0, 0.1, 1.03084, "Fnorm", 1e-5),
    ("SchillerNaumann", "", 1.0, 1, 1.15, "Fnorm", 1e-6),
    ("SchillerNaumann", "", 1.0, 10, 1.72961, "Fnorm", 1e-5),
    ("SchillerNaumann", "", 1.0, 100, 4.54888, "Fnorm", 1e-5),
    ("SchillerNaumann", "", 1.0, 2000, 36.66667, "Fnorm", 1e-5),
    ("GidaspowErgunWenYu", "", 0.45, 1, 10.28241, "Fnorm", 1e-5),
    ("GidaspowErgunWenYu", "", 0.45, 100, 19.90741, "Fnorm", 1e-5),
    ("GidaspowErgunWenYu", "", 0.6, 10, 6.52778, "Fnorm", 1e-5),
    ("GidaspowErgunWenYu", "", 0.85, 10, 2.54208, "Fnorm", 1e-5),
    ("GidaspowErgunWenYu", "", 0.95, 1, 1.31149, "Fnorm", 1e-5),
    ("constantDrag", "beta 0.0123;", 0.5, 10, 0.0123, "beta", 1e-12),
    ("addedMass", "", 0.6, 1, 0.5, "addedMass", 1e-12),
    ("addedMass", "coefficient Zuber;", 0.6, 1, 1.5, "addedMass", 1e-12),   # 0.5 (1 + 0.8)/0.6
    ("addedMass", "coefficient Zuber;", 1.0, 1, 0.5, "addedMass", 1e-12),
    ("addedMass", "Ca 0.3;", 0.6, 1, 1.0, "Fz", 1e-12),   # C_a m_f (DU/Dt - g), per C_a
    ("archimedes", "", 0.6, 1, 1.0, "Fz", 1e-12),
]


def write_case(case, model, extra, samples):
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    head = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
    (case / "system/controlDict").write_text(head % "controlDict" + (
        "application forceModelTable; startFrom startTime; startTime 0; stopAt endTime;"
        " endTime 1; deltaT 1e-3; writeControl timeStep; writeInterval 1;\n"))
    # couplingControl (which the app builds) reads the case's gravity, constant/g
    (case / "constant/g").write_text(
        "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }\n"
        f"dimensions [0 1 -2 0 0 0 0]; value (0 0 {-G!r});\n")
    (case / "constant/transportProperties").write_text(
        head % "transportProperties" + f"transportModel Newtonian; nu {NU}; rho {RHO};\n")
    (case / "constant/couplingProperties").write_text(head % "couplingProperties" + (
        "mode prescribedFluid; formulation B; voidFractionFloor 0.3; voidFractionModel centre;\n"
        "dem { input \"none\"; timeStep 1e-5; stepsPerCoupling 100; }\n"
        f"forceModels {{ m {{ type {model}; {extra} }} }}\n"))
    rows = " ".join(f"({eps!r} {ur!r} {D!r} 2500)" for eps, ur in samples)
    (case / "system/forceSamples").write_text(head % "forceSamples" + f"samples ({rows});\n")


@pytest.mark.parametrize("row", TABLE, ids=[f"{r[0]}-{r[1]}-{r[2]}-{r[3]}" for r in TABLE])
def test_force_model_reference(tmp_path, row):
    model, extra, eps, re_, expected, what, tol = row
    ur = re_ * MU / (RHO * D * (eps if what == "Fnorm_eps" else 1.0))
    case = tmp_path / "case"
    write_case(case, model, extra, [(eps, ur)])
    out = run(["forceModelTable", "-case", str(case)], cwd=tmp_path).stdout
    m = re.search(r"sample 0 model m beta (\S+) Fx (\S+) Fz (\S+) addedMass (\S+)", out)
    assert m, out[-2000:]
    beta, fx, fz, added = (float(v) for v in m.groups())
    V = math.pi / 6 * D**3
    value = {
        "Fnorm_eps": beta / (3 * math.pi * MU * D * eps),
        "Fnorm": beta / (3 * math.pi * MU * D),
        "beta": beta,
        "addedMass": added / (RHO * V),
        "Fz": fz / (RHO * V * G) / (0.3 if model == "addedMass" else 1.0),
    }[what]
    assert value == pytest.approx(expected, rel=tol)


def test_model_description_is_printed(tmp_path):
    case = tmp_path / "case"
    write_case(case, "Beetstra", "", [(0.6, 0.001)])
    out = run(["forceModelTable", "-case", str(case)], cwd=tmp_path).stdout
    assert "Coupling: force m (Beetstra): Beetstra et al. (2007)" in out
