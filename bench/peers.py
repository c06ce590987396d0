"""Cases for OpenFOAM's own Lagrangian solvers (DPMFoam, MPPICFoam), written
from scratch (the Debian package ships no tutorials): the settling sphere of
cases/verification/settlingSphere (1 mm glass in water, 1 x 1 x 4 cm column,
2 x 2 x 8 cells, released at rest 2 d below the top), one parcel of one
particle, sphereDrag (Schiller-Naumann) + gravity (with buoyancy), one-way
(`coupled false`, as our prescribedFluid mode)."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}
"""


def _w(case: Path, rel: str, body: str, cls: str = "dictionary") -> None:
    path = case / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER.format(cls=cls, obj=path.name) + body)


def write_settling_case(case: Path, solver: str, d: float, rho_p: float, rho_f: float,
                        nu: float, W: float, H: float, n: int, t_end: float, dt: float,
                        write_every: float) -> None:
    """A DPMFoam or MPPICFoam settling-sphere case in `case`."""
    mppic = solver == "MPPICFoam"
    _w(case, "system/blockMeshDict", f"""
vertices ( (0 0 0) ({W} 0 0) ({W} {W} 0) (0 {W} 0) (0 0 {H}) ({W} 0 {H}) ({W} {W} {H}) (0 {W} {H}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({n} {n} {4 * n}) simpleGrading (1 1 1) );
boundary ( walls {{ type wall; faces ( (0 3 2 1) (4 5 6 7) (0 4 7 3) (2 6 5 1) (1 5 4 0) (3 7 6 2) ); }} );
""")
    _w(case, "system/controlDict", f"""
application     {solver};
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {t_end};
deltaT          {dt};
writeControl    runTime;
writeInterval   {write_every};
writeFormat     ascii;
writePrecision  12;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
""")
    _w(case, "system/fvSchemes", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default         none;
    div(alphaPhi.water,U.water)    Gauss linearUpwindV unlimited;
    div(((alpha.water*nuEff.water)*dev2(T(grad(U.water))))) Gauss linear;
    div(phiGByA,kinematicCloud:alpha) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    _w(case, "system/fvSolution", """
solvers
{
    p { solver GAMG; tolerance 1e-8; relTol 0.01; smoother GaussSeidel; }
    pFinal { $p; relTol 0; }
    "U.water.*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
    kinematicCloud:alpha { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-6; relTol 0; }
}
PIMPLE
{
    nOuterCorrectors 1;
    nCorrectors     2;
    momentumPredictor yes;
    nNonOrthogonalCorrectors 0;
    pRefCell        0;
    pRefValue       0;
}
relaxationFactors {}
""")
    _w(case, "constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n",
       cls="uniformDimensionedVectorField")
    _w(case, "constant/transportProperties", f"""
continuousPhase water;
rho.water       {rho_f};
transportModel  Newtonian;
nu              {nu};
""")
    _w(case, "constant/turbulenceProperties.water", "simulationType laminar;\n")
    _w(case, "0/U.water", """
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField { walls { type noSlip; } }
""", cls="volVectorField")
    _w(case, "0/p", """
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField { walls { type fixedFluxPressure; value uniform 0; } }
""", cls="volScalarField")
    (case / "constant/kinematicCloudPositions").write_text(
        HEADER.format(cls="vectorField", obj="kinematicCloudPositions")
        + f"(\n({W / 2} {W / 2} {H - 2 * d})\n)\n")
    mppic_models = """
    packingModel none;
    dampingModel none;
    isotropyModel none;
""" if mppic else """
    collisionModel none;
"""
    _w(case, "constant/kinematicCloudProperties", f"""
solution
{{
    active          true;
    coupled         false;
    transient       yes;
    cellValueSourceCorrection off;
    maxCo           0.3;
    interpolationSchemes {{ rho.water cell; U.water cellPoint; mu.water cell; alpha.water cell; }}
    averagingMethod dual;
    integrationSchemes {{ U Euler; }}
    sourceTerms {{ schemes {{ U semiImplicit 1; }} }}
}}
constantProperties
{{
    parcelTypeId    1;
    rhoMin          1e-15;
    minParcelMass   1e-15;
    rho0            {rho_p};
    youngsModulus   5e6;
    poissonsRatio   0.45;
    constantVolume  false;
    alphaMax        0.99;
}}
subModels
{{
    particleForces {{ sphereDrag; gravity; }}
    injectionModels
    {{
        model1
        {{
            type            manualInjection;
            massTotal       0;
            parcelBasisType fixed;
            nParticle       1;
            SOI             0;
            positionsFile   "kinematicCloudPositions";
            U0              (0 0 0);
            sizeDistribution {{ type fixedValue; fixedValueDistribution {{ value {d}; }} }}
        }}
    }}
    dispersionModel none;
    patchInteractionModel standardWallInteraction;
    standardWallInteractionCoeffs {{ type rebound; e 0.3; mu 0.5; }}
    heatTransferModel none;
    surfaceFilmModel none;
    stochasticCollisionModel none;
    radiation off;
{mppic_models}
}}
cloudFunctions {{}}
""")


_VEC = re.compile(r"\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\s*\)")


def parcel_history(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, downward velocity) of the single parcel at every written time."""
    ts, vs = [], []
    for tdir in case.iterdir():
        try:
            t = float(tdir.name)
        except ValueError:
            continue
        f = tdir / "lagrangian/kinematicCloud/U"
        if t == 0 or not f.exists():
            continue
        text = f.read_text().split("FoamFile", 1)[-1].split("}", 1)[-1]
        m = _VEC.search(text)
        if m:
            ts.append(t)
            vs.append(-float(m.group(3)))
    order = np.argsort(ts)
    return np.asarray(ts)[order], np.asarray(vs)[order]
