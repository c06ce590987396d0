"""Cases for OpenFOAM's own Lagrangian solvers (DPMFoam, MPPICFoam), written
from scratch (the Debian package ships no tutorials).

1. The settling sphere of cases/verification/settlingSphere (1 mm glass in water,
   1 x 1 x 4 cm column, 2 x 2 x 8 cells, released at rest 2 d below the top), one
   parcel of one particle, sphereDrag (Schiller-Naumann) + gravity (with
   buoyancy), one-way (`coupled false`, as our prescribedFluid mode):
   write_settling_case, parcel_history.

2. The liquid-fluidized bed of cases/verification/fluidizedBed on DPMFoam with
   pairCollision (cost per particle-step at equal error):
   write_bed_case, run_dpmfoam_bed, and the references terminal_velocity_sn,
   bed_eps_richardson_zaki, bed_eps_drag_balance, bed_dp_theory. See
   run_dpmfoam_bed for what DPMFoam's p is and how the numbers are taken."""
from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np

from cfddem.closures import (
    GIDASPOW_SWITCH,
    G,
    gidaspow_beta,
    richardson_zaki_void_fraction,
    richardson_zaki_wall_velocity,
    rz_exponent_garside_al_dibouni,
)
from cfddem.fluidbed import buoyant_weight_per_area
from cfddem.foamcase import project_env
from cfddem.settling import terminal_velocity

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


def _injection(d: float) -> str:
    """The injectionModels entry of both clouds: one particle per parcel, at rest, at t = 0,
    from constant/kinematicCloudPositions."""
    return f"""    injectionModels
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
    }}"""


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
    _w(case, "constant/g", f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 {-G});\n",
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
{_injection(d)}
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


# ----------------------------------------------------------------------------
# 2. the liquid-fluidized bed on DPMFoam (pairCollision)

#: the peers' dense moving-particle case (the same numbers as cases/verification/fluidizedBed)
BED = dict(
    W=0.010, L=0.060, cell=0.002,            # column [m], cubic cells 5 x 5 x 30
    U_in=0.03, rho_f=1000.0, nu=1e-6, g=G,     # water, upward superficial velocity
    d=1e-3, rho_p=2500.0, spacing=1.05e-3, n_xy=9, n_layers=25, z0=0.5e-3,
    E=5e6, poisson=0.45, e=0.3, friction=0.5,  # Hertz, as our LIGGGHTS inputs
    dt=1e-4, resolution_steps=12,
)


def terminal_velocity_sn(d: float, rho_p: float, rho_f: float, nu: float,
                         g: float = G) -> tuple[float, float]:
    """(u_t, Re_t) of a sphere settling with Schiller-Naumann drag (Schiller & Naumann
    1933): cfddem.settling.terminal_velocity, the reference of the settling checks."""
    u_t = terminal_velocity(d, rho_p, rho_f, nu, g)
    return u_t, u_t * d / nu


def bed_eps_richardson_zaki(d: float, rho_p: float, rho_f: float, nu: float, U: float,
                            g: float = G, *, D: float | None = None
                            ) -> tuple[float, float, float]:
    """(eps, u_t, n): void fraction of a homogeneously fluidized bed at superficial
    velocity U by Richardson & Zaki (1954), U/u_t = eps^n, i.e.
        eps = (U/u_t)^(1/n),
    u_t the Schiller-Naumann terminal velocity (terminal_velocity_sn) and the
    exponent n from Garside & Al-Dibouni (1977),
        (5.1 - n)/(n - 2.7) = 0.1 Re_t^0.9,  Re_t = u_t d/nu.
    References: J.F. Richardson, W.N. Zaki, Trans. Inst. Chem. Eng. 32 (1954) 35-53;
    J. Garside, M.R. Al-Dibouni, Ind. Eng. Chem. Process Des. Dev. 16 (1977) 206-214.
    With D (column diameter, or width of a square column) the Richardson-Zaki wall
    correction log10 u_i = log10 u_t - d/D replaces u_t by u_i in eps (u_t is still
    the returned value); without it (the default) no wall effect, as in a
    simulation whose drag closure knows no walls. 1 mm glass in water at 0.03 m/s:
    u_t = 0.146 m/s, Re_t = 146, n = 2.94, eps = 0.584."""
    u_t, re_t = terminal_velocity_sn(d, rho_p, rho_f, nu, g)
    n = rz_exponent_garside_al_dibouni(re_t)
    u_i = richardson_zaki_wall_velocity(u_t, d, D) if D else u_t
    return richardson_zaki_void_fraction(U, u_i, n), u_t, n


def bed_eps_drag_balance(d: float, rho_p: float, rho_f: float, nu: float, U: float,
                         g: float = G) -> float:
    """Void fraction at which the Gidaspow drag (Ergun for eps < 0.8, Wen-Yu above:
    DPMFoam's ErgunWenYuDrag and our GidaspowErgunWenYu) of a uniform bed at
    superficial velocity U carries its buoyant weight,
        n F_drag = (1 - eps)(rho_p - rho_f) g;
    Ergun branch: 150 (1-eps)^2 mu U/(eps^3 d^2) + 1.75 (1-eps) rho U^2/(eps^3 d).
    The closure's own equilibrium (R-Z is the experiment's). Bisection on eps."""

    def resid(eps):
        # the bed's pressure gradient beta u/eps at interstitial slip u = U/eps
        slip = U / eps
        dpdz = gidaspow_beta(eps, slip, d, rho_f, nu, GIDASPOW_SWITCH) * slip / eps
        return dpdz - (1 - eps) * (rho_p - rho_f) * g

    lo, hi = 0.2, 0.999
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if resid(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def bed_dp_theory(n: int, d: float, rho_p: float, rho_f: float, W: float,
                  g: float = G) -> float:
    """Frictional pressure drop of a fully fluidized bed [Pa] in a W x W column: its
    buoyant weight per cross-section (cfddem.fluidbed, the reference of our case)."""
    return buoyant_weight_per_area(n, d, rho_p, rho_f, W * W, g)


def hertz_alpha(e: float) -> float:
    """Damping coefficient alpha of OpenFOAM's (pair|wall)SpringSliderDashpot,
    eta_N = alpha sqrt(m* k_N) delta^(1/4), k_N = 4/3 sqrt(R*) E*, that gives the
    same normal force as LIGGGHTS' `model hertz` with coefficientRestitution e:
    gamma_n = 2 sqrt(5/6) (-beta) sqrt(S_n m*), S_n = 2 E* sqrt(R* delta),
    beta = ln e / sqrt(ln^2 e + pi^2); equating gives alpha = sqrt(5) (-beta)
    (both codes use E* = E/(2(1-nu^2)), R* = R/2, m* = m/2 between equal spheres,
    and E*, R* = R, m* = m against a wall of the same material). e = 0.3: 0.800."""
    le = math.log(e)
    return math.sqrt(5.0) * (-le / math.sqrt(le * le + math.pi ** 2))


def bed_lattice(W: float, d: float, spacing: float, n_xy: int, n_layers: int,
                z0: float) -> np.ndarray:
    """Centres of a simple-cubic lattice, n_xy x n_xy per layer centred in the
    W x W column (at least d/2 from the walls), n_layers layers from z0 up."""
    span = (n_xy - 1) * spacing
    if span + d > W:
        raise ValueError(f"{n_xy} x {spacing} m lattice does not fit in {W} m")
    xy = W / 2 + (np.arange(n_xy) - (n_xy - 1) / 2) * spacing
    z = z0 + np.arange(n_layers) * spacing
    X, Y, Z = np.meshgrid(xy, xy, z, indexing="ij")
    return np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])


def write_bed_case(case: Path, t_end: float, n_layers: int, write_every: float,
                   b: dict = BED) -> np.ndarray:
    """A DPMFoam fluidized-bed case in `case`; returns the particle centres.

    Mesh: blockMesh, W x W x L, cubic cells. Patches: `inlet` (bottom) and `walls`
    (sides) are of type wall, so pairCollision's wall model holds the bed on the
    distributor as LIGGGHTS' zplane wall does in our case; the side walls are
    slip for the water; `outlet` (top) is a patch, p = 0, particles escape there.
    Inlet: DPMFoam's U.water is the *interstitial* velocity and the flux through a
    face is alpha_c,f U.f S (alpha_c at the inlet = that of the cell above it), so
    a fixedValue U_in would let in only alpha_c U_in (0.6 U_in under the packed
    bed). flowRateInletVelocity with massFlowRate U_in W^2 and `rho alpha.water`
    sets U_b = U_in W^2 / sum(alpha_c,b dA): the superficial inflow is U_in
    (checked by the flux_inlet function object, sum of alphaPhi.water)."""
    W, L, c = b["W"], b["L"], b["cell"]
    nx, nz = round(W / c), round(L / c)
    alpha = hertz_alpha(b["e"])
    _w(case, "system/blockMeshDict", f"""
vertices ( (0 0 0) ({W} 0 0) ({W} {W} 0) (0 {W} 0) (0 0 {L}) ({W} 0 {L}) ({W} {W} {L}) (0 {W} {L}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {nx} {nz}) simpleGrading (1 1 1) );
boundary
(
    inlet  {{ type wall;  faces ( (0 3 2 1) ); }}
    outlet {{ type patch; faces ( (4 5 6 7) ); }}
    walls  {{ type wall;  faces ( (0 4 7 3) (2 6 5 1) (1 5 4 0) (3 7 6 2) ); }}
);
""")
    fo = """    flux_inlet
    {
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        writeFields     false;
        regionType      patch;
        name            inlet;
        operation       sum;
        fields          (alphaPhi.water);
    }
""" + "\n".join(f"""    p_{patch}
    {{
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        writeFields     false;
        regionType      patch;
        name            {patch};
        operation       areaAverage;
        fields          (p);
    }}""" for patch in ("inlet", "outlet"))
    _w(case, "system/controlDict", f"""
application     DPMFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {t_end};
deltaT          {b["dt"]};
writeControl    runTime;
writeInterval   {write_every};
writeFormat     ascii;
writePrecision  10;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
adjustTimeStep  no;
functions
{{
{fo}
}}
""")
    _w(case, "system/fvSchemes", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default         none;
    div(alphaPhi.water,U.water)    Gauss linearUpwindV unlimited;
    div(((alpha.water*nuEff.water)*dev2(T(grad(U.water))))) Gauss linear;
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
}
PIMPLE
{
    nOuterCorrectors 1;
    nCorrectors     2;
    momentumPredictor yes;
    nNonOrthogonalCorrectors 0;
}
relaxationFactors {}
""")
    _w(case, "constant/g", f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 {-b['g']});\n",
       cls="uniformDimensionedVectorField")
    _w(case, "constant/transportProperties", f"""
continuousPhase water;
rho.water       {b["rho_f"]};
transportModel  Newtonian;
nu              {b["nu"]};
""")
    _w(case, "constant/turbulenceProperties.water", "simulationType laminar;\n")
    _w(case, "0/U.water", f"""
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{{
    inlet
    {{
        type            flowRateInletVelocity;
        massFlowRate    constant {b["U_in"] * W * W:.9g};
        rho             alpha.water;
        value           uniform (0 0 {b["U_in"]});
    }}
    outlet {{ type zeroGradient; }}
    walls  {{ type slip; }}
}}
""", cls="volVectorField")
    _w(case, "0/p", """
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    inlet  { type fixedFluxPressure; value uniform 0; }
    outlet { type fixedValue; value uniform 0; }
    walls  { type fixedFluxPressure; value uniform 0; }
}
""", cls="volScalarField")
    pos = bed_lattice(W, b["d"], b["spacing"], b["n_xy"], n_layers, b["z0"])
    (case / "constant/kinematicCloudPositions").write_text(
        HEADER.format(cls="vectorField", obj="kinematicCloudPositions")
        + f"{len(pos)}\n(\n" + "".join(f"({x:.9g} {y:.9g} {z:.9g})\n" for x, y, z in pos)
        + ")\n")
    contact = f"""useEquivalentSize no;
            alpha           {alpha:.6g};
            b               1.5;
            mu              {b["friction"]};
            cohesionEnergyDensity 0;
            collisionResolutionSteps {b["resolution_steps"]};"""
    _w(case, "constant/kinematicCloudProperties", f"""
solution
{{
    active          true;
    coupled         true;
    transient       yes;
    cellValueSourceCorrection off;
    maxCo           0.3;
    interpolationSchemes {{ rho.water cell; U.water cellPoint; mu.water cell; alpha.water cell; DUcDt cell; }}
    averagingMethod dual;
    integrationSchemes {{ U Euler; }}
    sourceTerms {{ schemes {{ U semiImplicit 1; }} }}
}}
constantProperties
{{
    parcelTypeId    1;
    rhoMin          1e-15;
    minParcelMass   1e-15;
    rho0            {b["rho_p"]};
    youngsModulus   {b["E"]};
    poissonsRatio   {b["poisson"]};
    constantVolume  false;
    alphaMax        0.99;
}}
subModels
{{
    particleForces
    {{
        ErgunWenYuDrag {{ alphac alpha.water; }}
        pressureGradient {{ U U.water; }}
        gravity;
    }}
{_injection(b["d"])}
    dispersionModel none;
    patchInteractionModel standardWallInteraction;
    standardWallInteractionCoeffs {{ type rebound; e {b["e"]}; mu {b["friction"]}; }}
    heatTransferModel none;
    surfaceFilmModel none;
    stochasticCollisionModel none;
    radiation off;
    collisionModel pairCollision;
    pairCollisionCoeffs
    {{
        maxInteractionDistance {b["d"]};
        writeReferredParticleCloud no;
        pairModel pairSpringSliderDashpot;
        pairSpringSliderDashpotCoeffs
        {{
            {contact}
        }}
        wallModel wallSpringSliderDashpot;
        wallSpringSliderDashpotCoeffs
        {{
            youngsModulus   {b["E"]};
            poissonsRatio   {b["poisson"]};
            {contact}
        }}
        U U.water;
    }}
}}
cloudFunctions {{}}
""")
    return pos


# ----------------------------------------------------------------------------
# running DPMFoam: wall time and peak RSS as bench/bench.py's `timed` (wait4)


def _env() -> dict[str, str]:
    """The project environment (`. etc/bashrc`), as bench.py and the tests use."""
    return project_env()


def timed(cmd: list[str], cwd: Path, log: str, timeout: float = 3600,
          marker: str | None = None) -> dict:
    """bench.process.timed in the project environment."""
    from bench.process import timed as run_timed
    return run_timed(cmd, cwd, log, _env(), timeout, marker)


def _series(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, value) of a surfaceFieldValue.dat."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    return data[:, 0], data[:, 1]


def parcel_positions(case: Path) -> list[tuple[float, np.ndarray]]:
    """(t, centres [n x 3]) of the cloud at every written time > 0 (DPMFoam v1912
    writes Cartesian `positions` beside the barycentric `coordinates`)."""
    out = []
    for tdir in case.iterdir():
        try:
            t = float(tdir.name)
        except ValueError:
            continue
        f = tdir / "lagrangian/kinematicCloud/positions"
        if t > 0 and f.exists():
            body = f.read_text().split("FoamFile", 1)[-1].split("}", 1)[-1]
            xyz = np.array([[float(a), float(b), float(c)] for a, b, c in _VEC.findall(body)])
            out.append((t, xyz.reshape(-1, 3)))
        elif t > 0:
            out.append((t, np.zeros((0, 3))))   # every parcel gone
    return sorted(out, key=lambda x: x[0])


def contact_force_z(case: Path) -> list[tuple[float, float]]:
    """(t, sum of the parcels' collision force f_z [N]) at every written time > 0:
    pair forces cancel, so this is what the walls and the distributor push up with
    (the `f` field of the last collision sub-step, a snapshot, not an average)."""
    out = []
    for tdir in case.iterdir():
        try:
            t = float(tdir.name)
        except ValueError:
            continue
        f = tdir / "lagrangian/kinematicCloud/f"
        if t > 0 and f.exists():
            body = f.read_text().split("FoamFile", 1)[-1].split("}", 1)[-1]
            out.append((t, float(sum(float(c) for _, _, c in _VEC.findall(body)))))
    return sorted(out)


def bed_height(z: np.ndarray, d: float) -> tuple[float, float]:
    """(H_mean, H_top) of a bed from its particle heights: H_mean = 2 mean(z) (exact
    for centres spread uniformly over [d/2, H - d/2]), H_top = the 99th percentile
    of z + d/2 (the surface, insensitive to a few ejected particles)."""
    if len(z) == 0:
        return float("nan"), float("nan")
    return 2.0 * float(np.mean(z)), float(np.percentile(z, 99)) + d / 2


def run_dpmfoam_bed(work: Path, t_end: float = 0.5, n_layers: int = 25,
                    quick: bool = False, *, cell: float | None = None) -> dict:
    """The fluidized bed of BED on DPMFoam (OpenFOAM v1912) in work/dpmfoam-bed:
    write the case, blockMesh, DPMFoam (serial, timed, peak RSS), then measure.

    quick: 3 layers (243 particles) and t_end = min(t_end, 0.02) s: a smoke run.
    cell: the cubic cell size [m] (default BED's 2 mm; W and L must be multiples),
    for the sensitivity of DPMFoam's cell-centred void fraction to d/dx.

    DPMFoam's p (applications/solvers/lagrangian/DPMFoam, UcEqn.H/pEqn.H) is
    *kinematic* [m^2/s^2] and *contains the hydrostatic part*: the momentum
    equation is alpha_c (dU/dt + U.grad U) - div(alpha_c nu_eff ...) = -grad p + g
    + F_c/rho_c, gravity enters via phicForces (g & Sf) and p is not p_rgh;
    F_c is the coupled particle force (drag + pressureGradient; the `gravity`
    force is the buoyant weight (1 - rho_c/rho_p) m g and is not fed back). So
    at steady fluidization rho_f (p_in - p_out) - rho_f g L = sum(drag)/W^2 =
    buoyant weight / W^2, which is what dp_fr vs dp_theory checks.

    Measured: dp_fr = rho_f (areaAverage(p) on inlet - on outlet) - rho_f g L at
    every fluid step (surfaceFieldValue function objects), averaged over
    t >= t_end/2; eps_bed = 1 - N_in V_p / (W^2 H), H = 2 mean(z) of the parcel
    centres written every write interval, averaged over t >= t_end/2 (eps_bed_top
    with H from the 99th percentile); dp_contacts = sum of the parcels' collision
    force f_z / W^2 at the written times of the last half (what the walls and the
    distributor carry; dp_fr + dp_contacts ~ dp_theory is the momentum check);
    eps_rz from bed_eps_richardson_zaki, eps_closure from bed_eps_drag_balance;
    loop_s the last ExecutionTime of the log (OpenFOAM's CPU time of the process;
    loop_clock_s its ClockTime, whole seconds; loop_wall_s the wall time from the
    log's "Starting time loop" to the exit), process_s the wall time of the DPMFoam process; the collision
    sub-steps per fluid step from the log's `N move-collide subCycles` (1 where
    absent); particle_steps = N_particles x total collision sub-steps;
    particle_steps_per_s = particle_steps / loop_s (CPU),
    particle_steps_per_wall_s = particle_steps / loop_wall_s.

    Found (t_end 0.5 s, 2 mm cells, 2025 particles, this shared 2-core machine):
    the lattice expands smoothly, eps 0.595 -> 0.636 (still creeping up at the
    end), dp_fr = 139 +- 3 Pa vs 156 Pa (-11 %; the walls and distributor carry
    ~4 Pa of it), 13 collision sub-steps per 1e-4 s fluid step (7.7e-6 s), about
    600 s CPU for 1.3e8 particle-steps. With a fixedValue inlet of 0.03 m/s (the
    interstitial velocity, 0.6 x 0.03 superficial) the bed never fluidizes
    (eps -> 0.55, dp_fr -19 %). With 1 mm spheres in 2 mm cells the cell-centred
    void fraction of the lattice alternates 0.48 .. 0.94 from cell to cell; see
    the `cell` option."""
    b = dict(BED)
    if cell:
        b["cell"] = cell
    if quick:
        n_layers, t_end = min(n_layers, 3), min(t_end, 0.02)
    case = Path(work) / ("dpmfoam-bed" + ("-quick" if quick else "")
                         + (f"-cell{b['cell'] * 1e3:g}mm" if cell else ""))
    shutil.rmtree(case, ignore_errors=True)
    write_every = t_end / 4 if quick else max(b["dt"], round(t_end / 50, 6))
    write_bed_case(case, t_end, n_layers, write_every, b)
    timed(["blockMesh"], case, "log.blockMesh")
    res = timed(["DPMFoam"], case, "log.DPMFoam", marker="Starting time loop")
    return measure_dpmfoam_bed(case, t_end, n_layers, res, b)


def measure_dpmfoam_bed(case: Path, t_end: float, n_layers: int, res: dict,
                        b: dict = BED) -> dict:
    """The numbers of run_dpmfoam_bed from a finished case; res: timed's
    {"wall", "rss", "after"} of the DPMFoam process."""
    pos0 = bed_lattice(b["W"], b["d"], b["spacing"], b["n_xy"], n_layers, b["z0"])
    n = len(pos0)
    log = (case / "log.DPMFoam").read_text(errors="replace")

    num = r"([-+0-9.eE]+)"
    exe = [float(x) for x in re.findall(r"ExecutionTime = " + num, log)]
    clock = [float(x) for x in re.findall(r"ClockTime = " + num, log)]
    # one "Time = " per fluid step; a sub-cycle line follows only when > 1
    steps = re.split(r"^Time = ", log, flags=re.M)[1:]
    subs = []
    for blk in steps:
        m = re.search(r"^\s*(\d+) move-collide subCycles", blk, re.M)
        subs.append(int(m.group(1)) if m else 1)
    subs = np.asarray(subs, dtype=float)
    parcels = [int(x) for x in re.findall(r"Current number of parcels\s*=\s*(\d+)", log)]

    rho_f, g, L, W, d = b["rho_f"], b["g"], b["L"], b["W"], b["d"]
    t_in, p_in = _series(case / "postProcessing/p_inlet/0/surfaceFieldValue.dat")
    t_out, p_out = _series(case / "postProcessing/p_outlet/0/surfaceFieldValue.dat")
    k = min(len(t_in), len(t_out))
    t_p, dp = t_in[:k], rho_f * (p_in[:k] - p_out[:k]) - rho_f * g * L
    late = t_p >= t_end / 2 - 1e-12
    dp_fr = float(np.mean(dp[late]))
    # step-to-step p is noisy (DPMFoam's ddt(alpha_c) of a cell-centred void fraction:
    # +-3 kPa at 2 mm cells); its mean converges as 1/T. Uncertainty from 5 block means.
    blocks = [float(np.mean(x)) for x in np.array_split(dp[late], 5) if len(x)]
    dp_sem = (float(np.std(blocks, ddof=1) / math.sqrt(len(blocks))) if len(blocks) > 1
              else float("nan"))
    dp_theory = bed_dp_theory(n, d, b["rho_p"], rho_f, W, g)
    t_q, q_in = _series(case / "postProcessing/flux_inlet/0/surfaceFieldValue.dat")
    u_sup = float(-np.mean(q_in[t_q >= t_end / 2 - 1e-12]) / (W * W))

    vp = math.pi / 6 * d ** 3
    hist = []
    for t, xyz in parcel_positions(case):
        inside = ((xyz[:, 0] >= 0) & (xyz[:, 0] <= W) & (xyz[:, 1] >= 0) & (xyz[:, 1] <= W)
                  & (xyz[:, 2] >= 0) & (xyz[:, 2] <= L)) if len(xyz) else np.zeros(0, bool)
        h_mean, h_top = bed_height(xyz[inside, 2], d)
        nin = int(inside.sum())
        hist.append(dict(t=t, n=len(xyz), inside=nin, H=h_mean, H_top=h_top,
                         eps=1 - nin * vp / (W * W * h_mean),
                         eps_top=1 - nin * vp / (W * W * h_top)))
    fz = [v for t, v in contact_force_z(case) if t >= t_end / 2 - 1e-12]
    dp_contacts = float(np.mean(fz)) / (W * W) if fz else float("nan")
    late_h = [h for h in hist if h["t"] >= t_end / 2 - 1e-12] or hist[-1:]
    eps_bed = float(np.mean([h["eps"] for h in late_h]))
    eps_top = float(np.mean([h["eps_top"] for h in late_h]))
    eps_rz, u_t, n_rz = bed_eps_richardson_zaki(d, b["rho_p"], rho_f, b["nu"], b["U_in"], g)
    eps_rz_wall = bed_eps_richardson_zaki(d, b["rho_p"], rho_f, b["nu"], b["U_in"], g, D=W)[0]
    eps_cl = bed_eps_drag_balance(d, b["rho_p"], rho_f, b["nu"], b["U_in"], g)

    loop = exe[-1] if exe else float("nan")
    particle_steps = float(n * subs.sum())
    sub_mean = float(subs.mean()) if len(subs) else float("nan")
    final = hist[-1] if hist else dict(n=0, inside=0)
    notes = [
        "DPMFoam p is kinematic and contains the hydrostatic part (g enters the "
        "momentum equation via phicForces; p is not p_rgh): dp_fr = rho_f dp - rho_f g L",
        "fluid side walls are slip; the inlet (bottom) is a wall-type patch with "
        "fixedValue U so pairCollision's wall model holds the bed on the distributor, "
        "as LIGGGHTS' zplane wall in our case; the top is an open outlet (particles escape)",
        f"contact: Hertz E = {b['E']:g} Pa, nu = {b['poisson']:g}, friction {b['friction']:g}, "
        f"damping alpha = {hertz_alpha(b['e']):.3f} chosen to "
        f"give LIGGGHTS' hertz damping for e = {b['e']:g} (hertz_alpha); OpenFOAM's tangential "
        "damping is eta_T = eta_N (LIGGGHTS scales it with k_t), the same wall material",
        f"collision sub-steps are adaptive (collisionResolutionSteps {b['resolution_steps']:d}: "
        f"the Hertz contact time at twice the fastest particle's speed / {b['resolution_steps']:d}); "
        f"mean {sub_mean:.2f}, max {int(subs.max()) if len(subs) else 0:d} per fluid step "
        f"of {b['dt']:g} s",
        "drag ErgunWenYuDrag (Gidaspow, in DPMFoam's form: the particle feels no -V grad p, "
        "so the force is Gidaspow's beta V/(1-eps)/eps), pressureGradient (from the fluid's "
        "DU/Dt), gravity with buoyancy; void fraction per cell (parcel volume / cell "
        f"volume of the cell holding the centre, {b['cell'] * 1e3:.3g} mm cells for {d * 1e3:g} mm "
        "spheres: no smoothing in DPMFoam), alphaMax 0.99",
        "loop_s is OpenFOAM's ExecutionTime (CPU seconds of the process) at the last "
        "step, loop_wall_s the wall time from 'Starting time loop' in the log to the "
        "exit, process_s the wall time of the process including start-up; "
        "the machine is shared, compare with runs of the same session only",
        "eps_bed from H = 2 mean(z) of the centres (uniform bed assumption), eps_bed_top "
        "from the 99th percentile; both averaged over written times in the last half",
    ]
    h0 = bed_height(pos0[:, 2], d)[0]
    eps0 = 1 - n * vp / (W * W * h0)
    if eps_bed < eps0 and dp_fr < 0.95 * dp_theory:
        notes.append(
            f"the bed did not fluidize: eps_bed {eps_bed:.3f} below the initial lattice's "
            f"{eps0:.3f}, dp_fr {100 * dp_fr / dp_theory:.0f} % of the buoyant weight (the walls "
            "and distributor carry the rest)")
    if final["inside"] != n or (parcels and parcels[-1] != n):
        notes.append(f"{n - final['inside']} particles left the column")
    return dict(
        solver="DPMFoam", particles=n, n_layers=n_layers, t_end=t_end, dt_fluid=b["dt"],
        cell=b["cell"], cells=[round(W / b["cell"])] * 2 + [round(L / b["cell"])],
        collision_substeps=sub_mean, collision_substeps_max=int(subs.max()) if len(subs) else 0,
        dt_collision=b["dt"] / sub_mean if sub_mean else float("nan"),
        dp_fr=dp_fr, dp_theory=dp_theory, dp_error=(dp_fr - dp_theory) / dp_theory,
        dp_fr_sem=dp_sem, dp_fr_step_std=float(np.std(dp[late])),
        U_superficial=u_sup, dp_contacts=dp_contacts,
        eps_bed=eps_bed, eps_bed_top=eps_top, eps_rz=eps_rz, eps_rz_wall=eps_rz_wall,
        eps_closure=eps_cl, u_t=u_t, n_rz=n_rz, eps_initial=eps0,
        eps_error=(eps_bed - eps_rz) / eps_rz,
        bed_height=float(np.mean([h["H"] for h in late_h])),
        particles_final=int(final["n"]), particles_inside=int(final["inside"]),
        loop_s=loop, loop_clock_s=clock[-1] if clock else float("nan"),
        loop_wall_s=res["after"],
        process_s=res["wall"], peak_rss_mib=res["rss"] / 2 ** 20,
        particle_steps=particle_steps,
        particle_steps_per_s=particle_steps / loop if loop > 0 else float("nan"),
        particle_steps_per_wall_s=(particle_steps / res["after"]
                                   if res["after"] > 0 else float("nan")),
        fluid_steps=len(subs),
        history=hist,
        dp_history=[[float(t), float(v)] for t, v in zip(t_p[::max(1, k // 100)],
                                                         dp[::max(1, k // 100)])],
        case=case.name, notes=notes,
    )
