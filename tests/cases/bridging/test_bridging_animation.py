"""The bridging scene's film (cases/bridging/Allrun, bridgingAnimate): a tiny real run (dry, 2-D
slab, 20 particles, 0.05 s) ends with post/particles.mp4 when ffmpeg is on PATH, else
post/particles.gif (CFDDEM_ANIMATION auto, the default), one frame per dump from t = 0 to the
end time, the conduit's walls drawn; CFDDEM_ANIMATION gif forces the GIF, none makes no film."""
from __future__ import annotations

import re
import shutil
import subprocess

import pytest
from PIL import Image

from cfddem.foamcase import CASES, copy_case, run, set_entry

END, N_DUMPS = 0.05, 11          # dumps every 5 ms (dumpEvery 2000 x 2.5e-6 s), t = 0 included


@pytest.mark.parametrize("choice", ["auto", "gif", "none"])
def test_bridging_run_ends_with_its_film(tmp_path, choice):
    case = copy_case("bridging", tmp_path)
    # copy_case leaves out names that start with a digit (time folders): presets/2d, 3d too
    shutil.copytree(CASES / "bridging/presets", case / "presets", dirs_exist_ok=True)
    run(["./Allrun", "dry", "2d", "--presets-only"], cwd=case)
    set_entry(case, "constant/couplingProperties", "dem/variables/nParticles", 20)
    set_entry(case, "system/controlDict", "endTime", END)
    proc = run(f"CFDDEM_ANIMATION={choice} ./Allrun", cwd=case, timeout=600)
    assert len(list((case / "dem/out").glob("dump*.liggghts"))) == N_DUMPS

    films = sorted(p.name for p in (case / "post").glob("particles.*")) \
        if (case / "post").is_dir() else []
    if choice == "none":
        assert films == [] and not (case / "log.animate").exists()
        return
    fmt = "mp4" if choice == "auto" and shutil.which("ffmpeg") else "gif"
    assert films == [f"particles.{fmt}"], proc.stdout[-2000:]
    line = (case / "log.animate").read_text().strip().splitlines()[-1]
    assert line in proc.stdout
    m = re.search(r"\((\d+) frame\(s\), t = (\S+) \.\. (\S+) s, view (\w+), walls: (\w+)", line)
    assert m, line
    assert int(m[1]) == N_DUMPS
    assert float(m[2]) == 0 and float(m[3]) == pytest.approx(END, rel=1e-9)
    assert m[4] == "xy" and m[5] == "constriction"
    film = case / "post" / films[0]
    if fmt == "gif":
        with Image.open(film) as im:
            assert im.format == "GIF" and im.n_frames == N_DUMPS
    else:
        probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                "v:0", "-show_entries", "stream=nb_read_frames", "-of",
                                "csv=p=0", str(film)], capture_output=True, text=True,
                               check=True)
        assert int(probe.stdout.strip()) == N_DUMPS
