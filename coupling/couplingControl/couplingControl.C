#include "couplingControl.H"

const Foam::Enum<Foam::couplingControl::couplingMode>
Foam::couplingControl::couplingModeNames
({
    { couplingMode::coupled, "coupled" },
    { couplingMode::frozenParticles, "frozenParticles" },
    { couplingMode::prescribedFluid, "prescribedFluid" },
    { couplingMode::dry, "dry" },
});

const Foam::Enum<Foam::couplingControl::formulationType>
Foam::couplingControl::formulationNames
({
    { formulationType::A, "A" },
    { formulationType::B, "B" },
});

namespace
{
    // Defaults of the stability limits
    constexpr Foam::scalar defaultMaxVoidFractionChange = 0.05;
    constexpr Foam::scalar defaultMaxCourant = 5;
    constexpr Foam::scalar defaultMaxIntervalToResponseTime = 2;

    // Relative round-off allowed in coupling interval/deltaT
    constexpr Foam::scalar stepRatioTolerance = 1e-6;
}


Foam::couplingControl::couplingControl(const Time& runTime)
:
    IOdictionary
    (
        IOobject
        (
            "couplingProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    mode_(couplingModeNames.get("mode", *this)),
    formulation_(formulationNames.get("formulation", *this)),
    voidFractionFloor_(get<scalar>("voidFractionFloor")),
    demTimeStep_(subDict("dem").get<scalar>("timeStep")),
    demStepsPerCoupling_(subDict("dem").get<label>("stepsPerCoupling")),
    cfdStepsPerCoupling_(1),
    rhoFluid_(0),
    nuFluid_(0),
    ignoreOutsideParticles_(getOrDefault<bool>("ignoreOutsideParticles", false)),
    uncoupledTypes_
    (
        subDict("dem").getOrDefault<labelList>("uncoupledTypes", labelList())
    ),
    maxVoidFractionChange_(getOrDefault<scalar>("maxVoidFractionChange", defaultMaxVoidFractionChange)),
    maxCourant_(getOrDefault<scalar>("maxCourant", defaultMaxCourant)),
    maxIntervalToResponseTime_
    (
        getOrDefault<scalar>
        (
            "maxIntervalToResponseTime", defaultMaxIntervalToResponseTime
        )
    ),
    g_
    (
        IOobject
        (
            "g",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    )
{
    if (!(maxVoidFractionChange_ > 0) || maxVoidFractionChange_ > 1)
    {
        FatalIOErrorInFunction(*this)
            << "maxVoidFractionChange " << maxVoidFractionChange_
            << " must lie in (0, 1] (1: the fluid sees every change at once)"
            << exit(FatalIOError);
    }
    if (!(maxCourant_ > 0))
    {
        FatalIOErrorInFunction(*this)
            << "maxCourant " << maxCourant_ << " must be positive"
            << exit(FatalIOError);
    }
    if (!(maxIntervalToResponseTime_ > 0))
    {
        FatalIOErrorInFunction(*this)
            << "maxIntervalToResponseTime " << maxIntervalToResponseTime_
            << " must be positive" << exit(FatalIOError);
    }
    if (voidFractionFloor_ <= 0 || voidFractionFloor_ >= 1)
    {
        FatalIOErrorInFunction(*this)
            << "voidFractionFloor " << voidFractionFloor_
            << " must lie in (0, 1)" << exit(FatalIOError);
    }
    if (demTimeStep_ <= 0)
    {
        FatalIOErrorInFunction(subDict("dem"))
            << "timeStep " << demTimeStep_ << " must be positive"
            << exit(FatalIOError);
    }
    for (const label t : uncoupledTypes_)
    {
        if (t < 1)
        {
            FatalIOErrorInFunction(subDict("dem"))
                << "uncoupledTypes: LIGGGHTS atom types start at 1, got " << t
                << exit(FatalIOError);
        }
    }
    if (demStepsPerCoupling_ < 1)
    {
        FatalIOErrorInFunction(subDict("dem"))
            << "stepsPerCoupling " << demStepsPerCoupling_
            << " must be at least 1" << exit(FatalIOError);
    }

    // The fluid properties come from transportProperties (one source); a dry
    // scene has no fluid and needs none (rho_f = nu_f = 0 for the DEM input)
    IOdictionary transport
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            runTime,
            dry() ? IOobject::READ_IF_PRESENT : IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    if (!dry() || (transport.found("rho") && transport.found("nu")))
    {
        // OpenFOAM aborts on wrong dimensions: turn that into a clean exit
        const bool throwing = FatalIOError.throwExceptions();
        try
        {
            rhoFluid_ = dimensionedScalar("rho", dimDensity, transport).value();
            nuFluid_ = dimensionedScalar("nu", dimViscosity, transport).value();
        }
        catch (const Foam::IOerror& err)
        {
            FatalIOError.throwExceptions(throwing);
            FatalIOErrorInFunction(transport)
                << "rho [kg/m3] and nu [m2/s]: " << err.message().c_str()
                << exit(FatalIOError);
        }
        FatalIOError.throwExceptions(throwing);
        if (rhoFluid_ <= 0 || nuFluid_ <= 0)
        {
            FatalIOErrorInFunction(transport)
                << "rho and nu must be positive (rho " << rhoFluid_
                << ", nu " << nuFluid_ << ")" << exit(FatalIOError);
        }
    }

    // The CFD time step must divide the coupling interval: a longer one
    // would silently skip coupling, a non-integer ratio would drift.
    const scalar dtCfd = runTime.deltaTValue();
    const scalar ratio = couplingInterval()/dtCfd;
    cfdStepsPerCoupling_ = label(ratio + 0.5);
    if (cfdStepsPerCoupling_ < 1 || mag(ratio - cfdStepsPerCoupling_) > stepRatioTolerance*ratio)
    {
        FatalIOErrorInFunction(*this)
            << "the coupling interval dem.timeStep*dem.stepsPerCoupling = "
            << couplingInterval() << " s is not a whole multiple of the CFD"
            << " time step deltaT = " << dtCfd << " s of system/controlDict"
            << nl << "    (a CFD time step longer than the coupling interval"
            << " is not allowed)" << exit(FatalIOError);
    }

    Info<< "Coupling: mode " << couplingModeNames[mode_]
        << ", formulation " << formulationNames[formulation_]
        << ", interval " << couplingInterval() << " s = "
        << demStepsPerCoupling_ << " DEM steps of " << demTimeStep_
        << " s = " << cfdStepsPerCoupling_ << " CFD steps"
        << ", void-fraction floor " << voidFractionFloor_ << nl
        << "Coupling: limits: fluid void-fraction change per CFD step "
        << maxVoidFractionChange_ << ", Courant number " << maxCourant_
        << ", coupling interval/particle response time "
        << maxIntervalToResponseTime_ << nl;
}


bool Foam::couplingControl::couplingStep(const Time& runTime) const
{
    // timeIndex counts from the start time; couple on the first step of
    // every interval (index 1, 1+n, 1+2n, ...)
    return ((runTime.timeIndex() - runTime.startTimeIndex() - 1)
          % cfdStepsPerCoupling_) == 0;
}


bool Foam::couplingControl::intervalEnd(const Time& runTime) const
{
    return ((runTime.timeIndex() - runTime.startTimeIndex())
          % cfdStepsPerCoupling_) == 0;
}
