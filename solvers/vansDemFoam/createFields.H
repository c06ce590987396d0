// The coupling settings (constant/couplingProperties), the fluid's
// properties (transportProperties) and gravity (constant/g), read once
couplingControl coupling(runTime);
const dimensionedScalar nu(coupling.nu());
const uniformDimensionedVectorField& g = coupling.g();

// A dry scene (the DEM alone) needs no fluid: p and U are then optional
// (zero when absent)
const IOobject::readOption fluidRead =
    coupling.dry() ? IOobject::READ_IF_PRESENT : IOobject::MUST_READ;

// Read like the read constructor when the file exists (its boundary
// conditions included); a missing file is an error unless the scene is dry
const auto fieldIO = [&](const word& name)
{
    IOobject io
    (
        name, runTime.timeName(), mesh, IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    );
    if (fluidRead == IOobject::MUST_READ && !io.typeHeaderOk<regIOobject>(false))
    {
        FatalErrorInFunction
            << "cannot find the field file " << io.objectPath()
            << " (needed unless constant/couplingProperties has mode dry)"
            << exit(FatalError);
    }
    return io;
};

Info<< "Reading field p (kinematic)" << endl;
volScalarField p
(
    fieldIO("p"),
    mesh,
    dimensionedScalar("zero", dimVelocity*dimVelocity, 0),
    zeroGradientFvPatchScalarField::typeName
);

Info<< "Reading field U" << endl;
volVectorField U
(
    fieldIO("U"),
    mesh,
    dimensionedVector(dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// Fluid volume fraction, from the particles. Its boundary conditions come
// from <time>/voidfraction when the case has one (an inlet fed from a plenum
// of clear fluid: fixedValue 1, so that a fixed inlet velocity is the
// superficial one even where a bed touches the inlet), else zeroGradient on
// every patch; on a restart it is read (the old-time value of the first step)
volScalarField voidfraction
(
    IOobject("voidfraction", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
voidfraction.correctBoundaryConditions();
voidfraction.oldTime();

// The fluid's void fraction: the particles' (voidfraction, exact: sum of
// particle volumes = sum of (1 - eps) V) reached at a bounded rate
// (fluidVoidFraction); same boundary conditions, read on a restart
fluidVoidFraction fluidEps(voidfraction, coupling);
volScalarField& voidfractionFluid = fluidEps.eps();

// Fluid-particle exchange, per unit fluid mass: the implicit coefficient
// Ksl [1/s], Ksl times the averaged particle velocity, explicit reactions
volScalarField Ksl
(
    IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("zero", dimless/dimTime, 0.0),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField KslUs
(
    IOobject("KslUs", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector(dimAcceleration, Zero),
    zeroGradientFvPatchVectorField::typeName
);
volVectorField fExplicit
(
    IOobject("fExplicit", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector(dimAcceleration, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// Flux of eps*U (continuity: d(eps)/dt + div(phi) = 0)
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::interpolate(voidfractionFluid)*fvc::flux(U)
);

// The mean pressure gradient of a periodic box (none by default)
meanPressureGradient drive(coupling, mesh);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// Coefficient of grad(p) in the momentum equation: eps (A) or 1 (B)
const bool formulationA =
    coupling.formulation() == couplingControl::formulationType::A;
