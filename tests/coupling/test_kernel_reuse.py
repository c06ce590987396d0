"""The particle cache (coupling/particleCloud/particleCache.H) reuses a particle's cell and
kernel while it stays within the margin its locate and void-fraction models returned. It is
an optimisation only: the same run with `reuseKernels false` (every kernel rebuilt at every
step) must give bit-identical fields and DEM output, while the cached run must really have
reused kernels. One row per void-fraction model, serial and on 2 ranks (guests from the
other rank are never cached)."""
from __future__ import annotations

import filecmp
import shutil
from pathlib import Path

import pytest

from cfddem import diagnostics
from cfddem.foamcase import copy_case, run, set_entry

HARD = Path(__file__).resolve().parents[1] / "solvers" / "hardCases" / "column"
CP = "constant/couplingProperties"

# name, base case, edits, Allrun arguments, end time, final time folder
TABLE = [
    ("divided_serial", "smokeBox", [(CP, "voidFractionModel", "divided")], [], 0.005, "0.005"),
    ("centre_2ranks", "smokeBox", [(CP, "voidFractionModel", "centre")], ["parallel"],
     0.003, "0.003"),
    ("divided_2ranks", "smokeBox", [(CP, "voidFractionModel", "divided")], ["parallel"],
     0.003, "0.003"),
    # the periodic box at phi 0.4, Re_t 100: the beads fall through the periodic z faces, their
    # positions wrapped and their parts found across the faces
    ("divided_periodic", "verification/homogeneousSettling", [
        (CP, "voidFractionModel", "divided"), ("constant/transportProperties", "nu", 1.2619e-6),
        ("system/blockMeshDict", "scale", 0.0010939048394478879)], [], 0.03, "0.03"),
    # the same on 2 ranks cut normal to z: the beads cross the cut and the processorCyclic faces
    ("divided_periodic_2ranks", "verification/homogeneousSettling", [
        (CP, "voidFractionModel", "divided"), ("constant/transportProperties", "nu", 1.2619e-6),
        ("system/blockMeshDict", "scale", 0.0010939048394478879)], ["parallel"], 0.02, "0.02"),
    # 6 mm spheres in 3 mm cells, fluidized: the staircase changes as they move
    ("bigParticle_serial", "column", [
        (CP, "voidFractionModel", "bigParticle"), (CP, "dem/variables/dp", 0.006),
        (CP, "dem/variables/spacing", 0.0065), (CP, "dem/variables/zlo", 0.006),
        (CP, "dem/variables/zhi", 0.045),
        ("0/U", "boundaryField/inlet/value", "uniform (0 0 0.05)")], [], 0.02, "0.02"),
]


def make_case(base: str, dest: Path) -> Path:
    if base == "column":
        case = dest / "column"
        shutil.copytree(HARD, case)
        (case / "system" / "blockMeshDict").write_text(
            (case / "system" / "blockMeshDict").read_text()
            .replace("W   0.009;", "W   0.018;").replace("L   0.06;", "L   0.09;")
            .replace("nx  3;", "nx  6;").replace("nz  20;", "nz  30;"))
        return case
    return copy_case(base, dest)


def same_tree(a: Path, b: Path) -> list[str]:
    """Files that differ (or exist on one side only) between two folders; the ParaView
    converter's index (modification times of the dumps it read, not simulation output) is not
    compared."""
    cmp = filecmp.dircmp(a, b, ignore=filecmp.DEFAULT_IGNORES + ["index.json"])
    bad = [f"{a.name}/{n}" for n in cmp.diff_files + cmp.left_only + cmp.right_only]
    for sub in cmp.common_dirs:
        bad += same_tree(a / sub, b / sub)
    return bad


@pytest.mark.parametrize("name,base,edits,args,end,final", TABLE, ids=[r[0] for r in TABLE])
def test_reuse_is_exact(tmp_path, name, base, edits, args, end, final):
    logs = {}
    for reuse in ("true", "false"):
        case = make_case(base, tmp_path / reuse)
        for file, entry, value in edits:
            set_entry(case, file, entry, value)
        set_entry(case, "system/controlDict", "endTime", end)
        if base == "column":
            set_entry(case, "system/controlDict", "writeInterval", end)
        with open(case / CP, "a") as f:
            f.write(f"\nreuseKernels {reuse};\n")
        run(["./Allrun", *args], cwd=case, timeout=300)
        logs[reuse] = (case, diagnostics.table(case))

    (cached, steps_c), (rebuilt, steps_r) = logs["true"], logs["false"]
    n = steps_c["particles"]
    assert list(steps_r["particles"]) == list(n)
    assert not any(steps_r["reused"]), "reuseKernels false must rebuild every kernel at every step"
    reused = sum(steps_c["reused"]) / sum(n)
    print(f"{name}: {int(max(n))} particles, kernels reused {100 * reused:.1f} % of "
          f"particle-steps")
    assert reused > 0.1, "the cache never reused a kernel"

    assert same_tree(cached / final, rebuilt / final) == []
    dem_c, dem_r = cached / "dem" / "out", rebuilt / "dem" / "out"
    if dem_c.is_dir() and any(dem_c.iterdir()):
        assert same_tree(dem_c, dem_r) == []
