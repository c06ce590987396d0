#include "fluidVoidFraction.H"

bool Foam::fluidVoidFraction::found(const volScalarField& particleEps)
{
    const fvMesh& mesh = particleEps.mesh();
    IOobject io
    (
        "voidfractionFluid", mesh.time().timeName(), mesh, IOobject::NO_READ
    );
    return io.typeHeaderOk<volScalarField>(true);
}


Foam::fluidVoidFraction::fluidVoidFraction
(
    const volScalarField& particleEps,
    const couplingControl& control
)
:
    control_(control),
    initial_(!found(particleEps)),
    eps_
    (
        IOobject
        (
            "voidfractionFluid",
            particleEps.mesh().time().timeName(),
            particleEps.mesh(),
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        particleEps
    )
{
    eps_.correctBoundaryConditions();
    eps_.oldTime();
}


void Foam::fluidVoidFraction::update
(
    const volScalarField& particleEps,
    stageTimers& timers
)
{
    stageTimers::scope timed(timers, stageTimers::checks);

    const scalarField& eP = particleEps.primitiveField();
    scalarField& eF = eps_.primitiveFieldRef();
    const scalarField& eOld = eps_.oldTime().primitiveField();

    if (initial_ && control_.solveFluid())
    {
        initial_ = false;
        eF = eP;
        eps_.oldTime().primitiveFieldRef() = eP;
        eps_.oldTime().correctBoundaryConditions();
        Info<< "Coupling: fluid void fraction initialised from the particles"
            << " of the start time" << nl;
    }
    else if (control_.mode() != couplingControl::couplingMode::coupled)
    {
        eF = eP;
    }
    else
    {
        const Time& runTime = eps_.mesh().time();
        const label n = control_.cfdStepsPerCoupling();
        const label k =
            (runTime.timeIndex() - runTime.startTimeIndex() - 1) % n;
        const label stepsLeft = n - k;
        const scalar dMax = control_.maxVoidFractionChange();
        const scalarField& V = eps_.mesh().V();

        label nLimited = 0;
        scalar maxWanted = 0;
        scalar toDisplace = 0;      // fluid volume the fluid still holds too much
        scalar toFill = 0;          // fluid volume it still holds too little
        scalar solid = 0;
        forAll(eF, c)
        {
            const scalar want = (eP[c] - eOld[c])/stepsLeft;
            if (mag(want) > dMax)
            {
                eF[c] = eOld[c] + sign(want)*dMax;
                ++nLimited;
                maxWanted = max(maxWanted, mag(want));
            }
            else
            {
                eF[c] = (stepsLeft == 1 ? eP[c] : eOld[c] + want);
            }
            const scalar lag = (eF[c] - eP[c])*V[c];
            if (lag > 0) toDisplace += lag; else toFill -= lag;
            solid += (1 - eP[c])*V[c];
        }
        reduce(nLimited, sumOp<label>());
        if (nLimited)
        {
            reduce(maxWanted, maxOp<scalar>());
            reduce(toDisplace, sumOp<scalar>());
            reduce(toFill, sumOp<scalar>());
            reduce(solid, sumOp<scalar>());
            Info<< "Coupling: fluid void fraction rate-limited in " << nLimited
                << " cells (change wanted up to " << maxWanted
                << " per CFD step, maxVoidFractionChange " << dMax
                << "); the fluid lags the particles by " << toDisplace
                << " m3 to displace and " << toFill << " m3 to fill ("
                << (toDisplace + toFill)/max(solid, VSMALL)
                << " of the particle volume)" << nl;
        }
    }
    eps_.correctBoundaryConditions();
}
