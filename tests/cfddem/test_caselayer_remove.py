"""cfddem.caselayer's remove command: the one way a case script takes an entry out of a copied
dictionary (confinedSphere's Allrun drops the penalty's beta when the drag becomes a law)."""
from __future__ import annotations

from pathlib import Path

from cfddem import caselayer

ROOT = Path(__file__).resolve().parents[2]
DICT = """FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
// a comment that stays
forceModels { drag { type constantDrag; beta 1e-3; } }
radiusFactor 1;
"""


def test_remove_takes_out_nested_entries_and_keeps_the_rest(tmp_path, capsys):
    f = tmp_path / "couplingProperties"
    f.write_text(DICT)
    assert caselayer.main(["remove", str(f), "forceModels/drag/beta", "radiusFactor"]) == 0
    d = caselayer.read(f)
    assert d["forceModels"]["drag"] == {"type": "constantDrag"}
    assert "radiusFactor" not in d
    assert "a comment that stays" in f.read_text()


def test_removing_a_missing_entry_names_the_file_and_the_entry(tmp_path, capsys):
    f = tmp_path / "couplingProperties"
    f.write_text(DICT)
    assert caselayer.main(["remove", str(f), "forceModels/drag/gamma"]) == 1
    err = capsys.readouterr().err
    assert str(f) in err and "forceModels/drag/gamma" in err


def test_a_tracked_dictionary_is_refused(capsys):
    tracked = ROOT / "cases/verification/confinedSphere/represented/constant/couplingProperties"
    before = tracked.read_text()
    assert caselayer.main(["remove", str(tracked), "radiusFactor"]) == 1
    assert "is tracked" in capsys.readouterr().err
    assert tracked.read_text() == before
