#include "responseTimeCheck.H"

Foam::responseTimeCheck::responseTimeCheck(const particleCloud& cloud)
:
    control_(cloud.control()),
    apparentMassCoefficient_(cloud.apparentMassCoefficient()),
    warned_(false)
{}


void Foam::responseTimeCheck::check
(
    particleCloud& cloud,
    const volScalarField& Ksl,
    const volScalarField& eps
)
{
    if (control_.mode() != couplingControl::couplingMode::coupled)
    {
        return;
    }
    stageTimers::scope timed(cloud.timers(), stageTimers::checks);

    const liggghtsEngine& engine = cloud.engine();
    scalar rhoP = GREAT;
    for (int i = 0; i < engine.nLocal(); ++i)
    {
        rhoP = min(rhoP, scalar(engine.density(i)));
    }
    reduce(rhoP, minOp<scalar>());
    if (!(rhoP < GREAT))
    {
        return;
    }

    const scalar rhoF = control_.rhoFluid();
    const scalar dtc = control_.couplingInterval();
    const scalarField& K = Ksl.primitiveField();
    const scalarField& eP = eps.primitiveField();
    scalar worst = 0;
    label worstCell = -1;
    forAll(K, c)
    {
        // a smoothed drag reaches cells whose eps rounds to 1: no particle
        // there to respond
        if (K[c] > 0 && eP[c] < 1)
        {
            const scalar tau =
                (rhoP + apparentMassCoefficient_*rhoF)*(1 - eP[c])
               /(rhoF*K[c]);
            if (dtc/tau > worst)
            {
                worst = dtc/tau;
                worstCell = c;
            }
        }
    }
    const scalar worstAll = returnReduce(worst, maxOp<scalar>());
    if (!(worstAll > 1))
    {
        return;
    }

    const scalar maxRatio = control_.maxIntervalToResponseTime();
    const scalar tau = dtc/worstAll;
    if (worstAll > maxRatio)
    {
        // the rank holding the worst cell reports it
        if (worst == worstAll && worstCell >= 0)
        {
            const label maxSteps = label(maxRatio*tau/control_.demTimeStep());
            FatalErrorInFunction
                << "coupling interval " << dtc << " s = "
                << worstAll << " x the particle response time"
                << " (m_p + m_added)/beta = " << tau << " s (cell "
                << worstCell << " at " << eps.mesh().C()[worstCell]
                << ", eps " << eP[worstCell] << ", Ksl "
                << K[worstCell] << " 1/s, rho_p " << rhoP << ")"
                << nl << "    The DEM integrates the drag of the"
                << " start of the interval explicitly: unstable above"
                << " maxIntervalToResponseTime " << maxRatio
                << " (constant/couplingProperties)." << nl
                << "    Use dem.stepsPerCoupling <= " << maxSteps
                << " (or a shorter dem.timeStep)"
                << exit(FatalError);
        }
        // the others wait for the reporting rank to abort the job
        returnReduce(true, andOp<bool>());
    }
    else if (!warned_)
    {
        warned_ = true;
        WarningInFunction
            << "coupling interval " << dtc << " s = " << worstAll
            << " x the particle response time " << tau
            << " s: the particle slip overshoots each interval"
            << " (stable below maxIntervalToResponseTime " << maxRatio
            << ")" << endl;
    }
}
