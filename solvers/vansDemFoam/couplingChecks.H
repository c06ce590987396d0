// Limits of the explicit coupling, checked where a violation shows first,
// so that an unstable setting stops with the limit it violates instead of a
// floating-point exception some steps later.
//
// 1. Particle response time. The DEM integrates the fluid force of the start
//    of the interval, beta (U - v), unchanged over the coupling interval dtc:
//    the slip w obeys w_{n+1} = (1 - dtc/tau) w_n with tau = (m_p + m_a)/beta,
//    which overshoots above dtc/tau = 1 and grows above 2. Per cell,
//    tau = (rho_p + C_a rho_f)(1 - eps)/(rho_f Ksl) (Ksl = sum of beta over
//    rho_f V), with the smallest particle density and the constant C_a of an
//    addedMass model (Zuber's is larger): an estimate on the short side.
if (coupling.mode() == couplingControl::couplingMode::coupled)
{
    scalar rhoP = GREAT;
    for (int i = 0; i < cloud.engine().nLocal(); ++i)
    {
        rhoP = min(rhoP, scalar(cloud.engine().density(i)));
    }
    reduce(rhoP, minOp<scalar>());

    if (rhoP < GREAT)
    {
        const scalar rhoF = coupling.rhoFluid();
        const scalar dtc = coupling.couplingInterval();
        const scalarField& K = Ksl.primitiveField();
        const scalarField& eP = voidfraction.primitiveField();
        scalar worst = 0;
        label worstCell = -1;
        forAll(K, c)
        {
            // a smoothed drag reaches cells whose eps rounds to 1: no
            // particle there to respond
            if (K[c] > 0 && eP[c] < 1)
            {
                const scalar tau =
                    (rhoP + addedMassCa*rhoF)*(1 - eP[c])/(rhoF*K[c]);
                if (dtc/tau > worst)
                {
                    worst = dtc/tau;
                    worstCell = c;
                }
            }
        }
        const scalar worstAll = returnReduce(worst, maxOp<scalar>());
        if (worstAll > 1)
        {
            // the rank holding the worst cell reports it
            const bool mine = (worst == worstAll && worstCell >= 0);
            const scalar tau = dtc/worstAll;
            const label maxSteps = label
            (
                coupling.maxIntervalToResponseTime()*tau/coupling.demTimeStep()
            );
            if (worstAll > coupling.maxIntervalToResponseTime())
            {
                if (mine)
                {
                    FatalErrorInFunction
                        << "coupling interval " << dtc << " s = "
                        << worstAll << " x the particle response time"
                        << " (m_p + m_added)/beta = " << tau << " s (cell "
                        << worstCell << " at " << mesh.C()[worstCell]
                        << ", eps " << eP[worstCell] << ", Ksl "
                        << K[worstCell] << " 1/s, rho_p " << rhoP << ")"
                        << nl << "    The DEM integrates the drag of the"
                        << " start of the interval explicitly: unstable above"
                        << " maxIntervalToResponseTime "
                        << coupling.maxIntervalToResponseTime()
                        << " (constant/couplingProperties)." << nl
                        << "    Use dem.stepsPerCoupling <= " << maxSteps
                        << " (or a shorter dem.timeStep)"
                        << exit(FatalError);
                }
                // the others wait for the reporting rank to abort the job
                returnReduce(true, andOp<bool>());
            }
            else if (!responseTimeWarned)
            {
                responseTimeWarned = true;
                WarningInFunction
                    << "coupling interval " << dtc << " s = " << worstAll
                    << " x the particle response time " << tau
                    << " s: the particle slip overshoots each interval"
                    << " (stable below maxIntervalToResponseTime "
                    << coupling.maxIntervalToResponseTime() << ")" << endl;
            }
        }
    }
}
