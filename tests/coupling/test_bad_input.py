"""Bad input ends with a clear message and a non-zero exit, never a crash, a
hang or silent garbage, and leaves earlier results alone. One table (the
catalogue): the edit made to a copy of the settling case and the words the
error must contain."""
from __future__ import annotations

import shutil

import pytest

from cfddem.foamcase import copy_case, remove_entry, run, set_entry

CP = "constant/couplingProperties"

# id, edits [(file, entry, value) or (file, "text", (old, new))], expected fragments
TABLE = [
    ("unknown-voidFractionModel", [(CP, "voidFractionModel", "nonsense")],
     ["Unknown voidFractionModel", "nonsense", "divided", "bigParticle", "centre"]),
    ("unknown-locateModel", [(CP, "locateModel", "nonsense")],
     ["Unknown locateModel", "cachedWalk", "meshSearch"]),
    ("unknown-force", [(CP, "forceModels/drag/type", "nonsense")],
     ["Unknown type", "SchillerNaumann", "GidaspowErgunWenYu", "archimedes"]),
    ("unknown-mode", [(CP, "mode", "nonsense")], ["nonsense", "coupled", "prescribedFluid"]),
    ("missing-floor", [(CP, "voidFractionFloor", None)],
     ["voidFractionFloor", "couplingProperties"]),
    ("missing-dem-timeStep", [(CP, "dem/timeStep", None)], ["timeStep", "couplingProperties"]),
    ("floor-above-1", [(CP, "voidFractionFloor", 1.5)], ["voidFractionFloor", "(0, 1)"]),
    ("floor-zero", [(CP, "voidFractionFloor", 0)], ["voidFractionFloor", "(0, 1)"]),
    ("cfd-step-longer-than-coupling", [("system/controlDict", "deltaT", 5e-4)],
     ["coupling interval", "deltaT", "not a whole multiple"]),
    ("dem-timestep-typed-twice",
     [("dem/in.liggghts", "text", ("timestep        ${dt_dem}", "timestep 1e-6"))],
     ["differs from the LIGGGHTS time step", "dt_dem"]),
    ("input-defines-coupling-fix",
     [("dem/in.liggghts", "text", ("fix integr", "fix mine all couple/cfd couple_every 10 mpi\nfix integr"))],
     ["defines a couple/cfd fix itself"]),
    ("missing-dem-input", [(CP, "dem/input", '"dem/none.liggghts"')], ["none.liggghts", "not found"]),
    ("negative-diameter", [(CP, "dem/variables/dp", -0.001)], ["LIGGGHTS stopped the run"]),
    ("zero-density", [(CP, "dem/variables/rhop", 0)], ["LIGGGHTS stopped the run"]),
    ("particle-outside-mesh",
     [("dem/in.liggghts", "text", ("${mesh_zmax} units box\nif", "$(v_mesh_zmax+0.01) units box\nif")),
      ("dem/in.liggghts", "text", ("$(v_mesh_zmax-2*v_dp) units box", "$(v_mesh_zmax+0.005) units box"))],
     ["outside the fluid mesh", "ignoreOutsideParticles"]),
    ("bad-radiusFactor", [(CP, "voidFractionModel", "bigParticle"), (CP, "radiusFactor", -1)],
     ["radiusFactor", "positive"]),
    ("broken-dictionary-syntax",
     [(CP, "text", ("mode                prescribedFluid;", "mode prescribedFluid"))],
     ["couplingProperties"]),
    ("missing-couplingProperties", [(CP, "delete", None)], ["couplingProperties"]),
    ("wrong-dimensions",
     [("constant/transportProperties", "text", ("nu              1e-6;", "nu [0 3 -1 0 0 0 0] 1e-6;"))],
     ["dimensions", "nu"]),
    ("negative-viscosity", [("constant/transportProperties", "nu", -1e-6)], ["rho and nu must be positive"]),
    ("uncoupled-type-zero", [(CP, "dem/uncoupledTypes", "(2 0)")], ["uncoupledTypes", "start at 1"]),
    ("zero-stepsPerCoupling", [(CP, "dem/stepsPerCoupling", 0)], ["stepsPerCoupling", "at least 1"]),
    ("negative-dem-timeStep", [(CP, "dem/timeStep", -1e-5)], ["timeStep", "must be positive"]),
    ("unknown-formulation", [(CP, "formulation", "C")], ["formulation", "A", "B"]),
    ("unknown-voidFractionModel", [(CP, "voidFractionModel", "blob")], ["voidFractionModel", "blob"]),
    ("missing-U-field", [("0/U", "delete", None)], ["0/U", "mode dry"]),
    ("force-entry-not-a-dict", [(CP, "forceModels", "{ drag SchillerNaumann; }")],
     ["forceModels", "must be a dictionary with a 'type'"]),
    ("lubrication-gaps-reversed",
     [(CP, "forceModels", "{ lub { type lubrication; cutoff 0.01; minGap 0.5; } }")],
     ["minGap", "cutoff"]),
    ("addedMass-unknown-law", [(CP, "forceModels", "{ am { type addedMass; coefficient magic; } }")],
     ["coefficient", "magic", "constant, Zuber"]),
    ("addedMass-negative-Ca", [(CP, "forceModels", "{ am { type addedMass; Ca -0.5; } }")],
     ["Ca", "must not be negative"]),
    ("non-numeric-dem-variable", [(CP, "dem/variables/dp", "big")], ["dp", "couplingProperties"]),
    ("empty-liggghts-input", [("dem/in.liggghts", "write", "")],
     ["creates no simulation box", "in.liggghts"]),
    ("field-for-a-missing-patch",
     [("0/U", "text", ("walls       { type noSlip; }", "wallz       { type noSlip; }"))],
     ["walls", "U"]),
    ("restart-without-checkpoint",
     [("system/controlDict", "startFrom", "latestTime"), ("0", "copyto", "0.0002")],
     ["no complete DEM checkpoint", "Allrun -restart"]),
]


def apply(case, edits):
    for file, entry, value in edits:
        path = case / file
        if entry == "text":
            old, new = value
            text = path.read_text()
            assert old in text, f"{file} no longer holds {old!r}"
            path.write_text(text.replace(old, new))
        elif entry == "delete":
            path.unlink()
        elif entry == "write":
            path.write_text(value)
        elif entry == "copyto":
            shutil.copytree(path, case / value)
        elif value is None:
            remove_entry(case, file, entry)
        else:
            set_entry(case, file, entry, value)


@pytest.mark.parametrize("row", TABLE, ids=[r[0] for r in TABLE])
def test_bad_input_is_a_clear_error(tmp_path, row):
    _, edits, fragments = row
    case = copy_case("verification/settlingSphere", tmp_path)
    (case / "dem/out").mkdir(parents=True, exist_ok=True)
    run(["blockMesh"], cwd=case)
    keep = case / "dem/out/earlier-result.txt"      # results already there stay
    keep.write_text("an earlier run's result\n")
    apply(case, edits)
    proc = run(["vansDemFoam"], cwd=case, check=False, timeout=120)   # no hang
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0, text[-2000:]
    assert proc.returncode not in (-11, 139, -6, 134), "crashed"
    for f in fragments:
        assert f in text, f"missing {f!r} in:\n{text[-2500:]}"
    assert keep.read_text() == "an earlier run's result\n"
