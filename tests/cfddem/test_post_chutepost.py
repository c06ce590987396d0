"""chutePost (cases/chuteShared/chuteFunctions) on a synthetic chute case: the case's rho_p,
the floor, type 1 only, and the comparison with the scene's reference/ folder into post/."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cfddem.dump import write_dump
from cfddem.tables import read_table
from pp_synth import steady_stream

ROOT = Path(__file__).resolve().parents[2]
COUPLING = """FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
mode dry;
dem { timeStep 1e-04; variables { rhop 2500; dp 0.001; } }
"""


@pytest.mark.skipif(shutil.which("foamDictionary") is None, reason="OpenFOAM not installed")
def test_chutepost_on_a_synthetic_case(tmp_path):
    case = tmp_path / "chuteDry"
    (case / "constant").mkdir(parents=True)
    (case / "constant/couplingProperties").write_text(COUPLING)
    (case / "dem/mesh").mkdir(parents=True)
    (case / "dem/out").mkdir()
    par = {"inclination": 19.0, "length": 0.1, "contraction_length": 0.04,
           "contraction_start": 0.04, "exit_ratio": 0.417, "width": 0.01}
    (case / "dem/mesh/geometry.json").write_text(json.dumps({"parameters": par}))
    shutil.copytree(ROOT / "cases/chuteDry/reference", case / "reference")
    pad = 1e-4
    box = [[-pad, 0.01 + pad], [-pad, 0.018 + pad], [-pad, 0.1 + pad]]
    walls = np.column_stack([np.full(400, 2.5e-4), np.tile(np.arange(2.5e-4, 0.01, 5e-4), 20),
                             np.repeat(np.arange(0.04, 0.08, 0.002), 20)])
    n, u, rho, vp = 1500, 0.4, 2500.0, np.pi * 1e-9 / 6
    for fr in steady_stream(20, n, u, [0, 0, 0], [0.01, 0.006, 0.1], mass=2.31e-6,
                            walls=walls, box=box):
        write_dump(case / f"dem/out/dump.{fr.timestep}.liggghts", [fr])
    script = f"""
failed() {{ echo "FAILED: $1"; tail -n 20 "log.$1"; exit 1; }}
. "{ROOT}/etc/bashrc" >/dev/null 2>&1
. "{ROOT}/cases/chuteShared/chuteFunctions"
cd "{case}" && chutePost
"""
    r = subprocess.run(["bash", "-c", script], capture_output=True, text=True, timeout=300)
    print(r.stdout)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    post = case / "post"
    _, meta = read_table(post / "profiles.csv")
    assert float(meta["density"]) == 2500 and float(meta["bed"]) == 0.0
    assert json.loads(meta["types"]) == [1]
    assert float(meta["contraction_start"]) == 0.04
    assert float(meta["contraction_end"]) == pytest.approx(0.08)
    s = json.loads((post / "summary.json").read_text())
    assert s["flux_mean_all_planes"] == pytest.approx(rho * vp * n / 0.1 * u, rel=0.02)
    (row,) = json.loads((post / "norms.json").read_text())
    assert (row["source"], row["quantity"], row["coordinate"], row["n"]) == \
        ("chute paper, section 3.2", "Fr", "x/L", 2)
    assert (post / "overlay_Fr_x_over_L.png").stat().st_size > 5000
    reg = {r["source"]: r for r in json.loads((post / "regime.json").read_text())["regimes"]}
    assert reg["run"]["ratio"] == 0.417 and reg["chute paper, section 3.2"]["fr"] > 2.5
    assert "chute paper, section 3.2" in r.stdout
