"""cfddem.foamcase.copy_case copies a case's sources only: the initial 0/ and every source file or
folder (a preset named 2d too), not the written times, logs, processor folders, meshes or DEM
output of a run made in the case folder."""
from __future__ import annotations

from cfddem import foamcase


def test_copy_case_keeps_sources_and_drops_outputs(tmp_path, monkeypatch):
    cases = tmp_path / "cases"
    src = cases / "scene"
    for d in ("0", "0.5", "1", "1e-05", "processor0", "constant/polyMesh", "dem/out",
              "dem/restart", "presets", "system"):
        (src / d).mkdir(parents=True)
    for f in ("Allrun", "0/U", "0.5/U", "1/U", "log.vansDemFoam", "presets/2d", "presets/small",
              "system/controlDict", "constant/polyMesh/points", "dem/in.liggghts",
              "dem/out/dump.0.liggghts", "dem/restart/0.5.restart"):
        (src / f).write_text("x\n")
    monkeypatch.setattr(foamcase, "CASES", cases)
    target = foamcase.copy_case("scene", tmp_path / "copy")
    got = sorted(str(p.relative_to(target)) for p in target.rglob("*") if p.is_file())
    assert got == ["0/U", "Allrun", "dem/in.liggghts", "presets/2d", "presets/small",
                   "system/controlDict"]
