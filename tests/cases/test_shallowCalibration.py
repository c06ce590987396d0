"""cases/shallowCalibration, small: four uniform-chute DEM runs (17 and 21 deg, 3 and 8 mm
layers, 1 s), the fit, and the calibrated shallow model against the committed dry Fig. 4 DEM run.

What must hold whatever the fit's details: on the smooth plane the beads roll, so the
effective friction lies below their sliding friction (0.344) and above zero; it rises with
the Froude number (the faster layer at 21 deg resists more); the calibrated dictionary is
read back by the model; and the model's entrance Froude number is within 0.3 of the DEM's
(measured 0.03 with the full sweep: a regression bound, not a verification).
"""
from __future__ import annotations

import csv
import json
import shutil

import pytest

from cfddem.basalfriction import law
from cfddem.foamcase import CASES, run


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory):
    case = tmp_path_factory.mktemp("calib") / "shallowCalibration"
    shutil.copytree(CASES / "shallowCalibration", case, ignore=shutil.ignore_patterns("results"))
    out = run('ANGLES="17 21" DEPTHS="0.003 0.008" WALLMU=0.344 ./Allrun 1.0', cwd=case,
              timeout=900).stdout
    print(out)
    return case / "post"


def test_friction_below_sliding_and_rising_with_fr(calibrated):
    fit = json.loads((calibrated / "fit.json").read_text())
    assert fit["runs_flowing"] == 4 and fit["samples"] >= 40
    assert not fit["c_at_grid_edge"]          # two depths fix the law's depth scale
    with (calibrated / "samples.csv").open() as f:
        mu = [float(r["mu_eff"]) for r in csv.DictReader(f)]
    assert 0.0 < min(mu) and max(mu) < 0.344 + 0.02     # window noise of du/dt
    lo, hi = fit["Fr_range"]
    for h in (0.003, 0.008):
        assert float(law(fit, h, lo, fit["d_p"])) < float(law(fit, h, hi, fit["d_p"]))
    assert float(law(fit, 0.003, 2.0, fit["d_p"])) > float(law(fit, 0.008, 2.0, fit["d_p"]))
    assert fit["rms_residual"] < 0.03


def test_model_against_the_dem(calibrated):
    with (calibrated / "modelerror.csv").open() as f:
        rows = {r["level"]: r for r in csv.DictReader(f)}
    assert set(rows) == {"DEM", "inviscid theory", "shallow, calibrated, mu_w 0.344 (pouliquen)"}
    m = rows["shallow, calibrated, mu_w 0.344 (pouliquen)"]
    assert abs(float(m["dFr_entrance"])) < 0.3
    assert (calibrated / "friction.png").stat().st_size > 10_000
    assert list(calibrated.glob("compare/overlay_Fr_x_over_L.png"))
