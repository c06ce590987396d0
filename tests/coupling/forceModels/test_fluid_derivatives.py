"""The fluid fields the force models sample (coupling/forceModels/fluidDerivatives):
grad(p), laplacian(nu,U) and ddt(U) + (U & grad(U)) from libcoupling's fused face
passes against OpenFOAM's own fvc operators, through the test application
fluidDerivativesCheck, on a skewed, graded block (non-orthogonality up to 34 deg),
serial and on 2 ranks (processor faces). A scheme the fused passes do not
reproduce must select fvc itself."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from cfddem.foamcase import run

SCHEMES = {
    "corrected": "laplacianSchemes { default Gauss linear corrected; }\n",
    "uncorrected": "laplacianSchemes { default Gauss linear uncorrected; }\n",
    "limitedGradU": "laplacianSchemes { default Gauss linear corrected; }\n"
                    "gradSchemes { default Gauss linear; grad(U) cellLimited Gauss linear 1; }\n",
}

# schemes, ranks, fields asked for, path expected ("fused" or "fvc"), tolerance
# (relative to the field)
ALL, DUDT = ("gradP", "divTau", "DUDt"), ("DUDt",)
TABLE = [
    ("corrected", 1, ALL, "fused", 1e-13),
    ("corrected", 2, ALL, "fused", 1e-13),
    ("corrected", 2, DUDT, "fused", 1e-13),
    ("uncorrected", 1, ALL, "fused", 1e-13),
    ("limitedGradU", 1, ALL, "fvc", 1e-13),
]

HEAD = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
BLOCK = """scale 0.01;
vertices ( (0 0 0) (2 0.3 0) (2.4 1.5 0.2) (0.3 1.2 0)
           (0.5 0.2 1.5) (2.6 0.4 1.3) (2.9 1.9 1.8) (0.7 1.4 1.6) );
blocks ( hex (0 1 2 3 4 5 6 7) (9 7 6) simpleGrading (2 0.5 1.5) );
boundary ( walls { type wall; faces ( (0 3 2 1) (4 5 6 7) (0 1 5 4) (3 7 6 2)
                                      (0 4 7 3) (1 2 6 5) ); } );
"""


def write_case(case: Path, schemes: str) -> None:
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    files = {
        "controlDict": "application fluidDerivativesCheck; startFrom startTime; startTime 0;\n"
                       "stopAt endTime; endTime 1; deltaT 0.01; writeControl timeStep;\n"
                       "writeInterval 1;\n",
        "fvSchemes": "ddtSchemes { default Euler; }\ndivSchemes { default Gauss linear; }\n"
                     "interpolationSchemes { default linear; }\n"
                     "snGradSchemes { default corrected; }\n"
                     + ("" if "gradSchemes" in SCHEMES[schemes]
                        else "gradSchemes { default Gauss linear; }\n")
                     + SCHEMES[schemes],
        "fvSolution": "",
        "blockMeshDict": BLOCK,
        "decomposeParDict": "numberOfSubdomains 2; method simple; coeffs { n (2 1 1); }\n",
    }
    for name, body in files.items():
        (case / "system" / name).write_text(HEAD % name + body)


@pytest.mark.parametrize("row", TABLE, ids=[f"{r[0]}-np{r[1]}-{len(r[2])}" for r in TABLE])
def test_fused_passes_equal_fvc(tmp_path, row):
    schemes, ranks, wanted, path, tol = row
    extra = ["-DUDtOnly"] if wanted == DUDT else []
    case = tmp_path / "block"
    write_case(case, schemes)
    run(["blockMesh"], cwd=case)
    if ranks > 1:
        run(["decomposePar", "-force"], cwd=case)
        out = run(["mpirun", "-np", str(ranks), "fluidDerivativesCheck", "-parallel"] + extra,
                  cwd=case).stdout
    else:
        out = run(["fluidDerivativesCheck"] + extra, cwd=case).stdout
    took = re.search(r"^path (.*)$", out, re.M).group(1)
    assert took.startswith("fused" if path == "fused" else "OpenFOAM's fvc"), took
    fields = {m.group(1): (float(m.group(2)), float(m.group(3)))
              for m in re.finditer(r"field (\w+) diff (\S+) size (\S+)", out)}
    assert set(fields) == set(wanted), out
    for name, (diff, size) in fields.items():
        assert size > 1.0, (name, size)          # the fields are not trivially zero
        assert diff <= tol, (name, diff)
