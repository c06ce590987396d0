"""Every verification Allrun ends with its run against its reference (cfddem.verification,
from the reference functions the tests use): post/verification.csv with the case's columns and
its summary as '# key: value' lines, and post/verification.png. The four cheapest cases run for
real (a few seconds each), their reported errors within the tolerances of their own tests;
confinedSphere's report is made from a results.txt of its README's rows (its runs are minutes)."""
from __future__ import annotations

import pytest

from cfddem import verification
from cfddem.foamcase import copy_case, run
from cfddem.tables import read_table

PNG = b"\x89PNG\r\n\x1a\n"

# case, columns, summary key, its bound (the case's test tolerance)
TABLE = [
    ("settlingSphere", ["t [s]", "v_run [m/s]", "v_reference [m/s]"],
     "history error (of u_t)", 0.02),
    ("ergunBed", ["z [m]", "p_run [Pa]", "p_reference [Pa]"], "error", 0.02),
    ("lubricationPair", ["t [s]", "gap [m]", "v_run [m/s]", "v_reference [m/s]"],
     "max error (of v0, while v > 0.05 v0)", 0.05),
    ("homogeneousSettling", ["t [s]", "slip_run [m/s]", "slip_drag_law [m/s]",
                             "slip_richardson_zaki [m/s]"], "error vs drag law", 1e-4),
]


@pytest.mark.parametrize("name,columns,key,bound", TABLE, ids=[r[0] for r in TABLE])
def test_allrun_writes_its_comparison(tmp_path, name, columns, key, bound):
    case = copy_case(f"verification/{name}", tmp_path)
    out = run(["./Allrun"], cwd=case).stdout
    csv, png = case / "post/verification.csv", case / "post/verification.png"
    assert f"{name}: compared with its reference in {csv}, {png}" in out
    cols, meta = read_table(csv)
    assert list(cols) == columns
    n = len(cols[columns[0]])
    assert n >= 8 and all(len(v) == n for v in cols.values())
    assert abs(float(meta[key])) < bound, meta
    assert png.read_bytes()[:8] == PNG and png.stat().st_size > 10_000
    run(["./Allclean"], cwd=case)
    assert not (case / "post").exists()


def test_confined_sphere_report_from_results(tmp_path):
    # regime method n cells wall_s Cd reference, as the Allrun appends them
    (tmp_path / "results.txt").write_text(
        "lowRe represented 2 1536 0.9 347.3 455.476\n"
        "lowRe represented 4 10240 4.1 295.0 455.476\n"
        "lowRe resolved 12 8907 8.0 432.4 455.476\n"
        "re400 represented 4 7680 18.5 1.017 0.593133\n")
    assert verification.main(["confinedSphere", "--case", str(tmp_path)]) == 0
    rows = (tmp_path / "verification.csv").read_text().splitlines()
    assert rows[0].startswith("# reference:")
    assert rows[1] == ",".join(verification.CONFINED_COLUMNS)
    last = rows[-1].split(",")
    assert last[:3] == ["re400", "represented", "4"]
    assert float(last[-1]) == pytest.approx(1.017 / 0.593133 - 1, rel=1e-5)
    assert float(rows[2].split(",")[-1]) == pytest.approx(347.3 / 455.476 - 1, rel=1e-5)
    assert (tmp_path / "verification.png").read_bytes()[:8] == PNG
