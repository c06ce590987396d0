/*---------------------------------------------------------------------------*\
    libcoupling: responseTimeCheck

    The stability limit of the explicit coupling in the DEM, checked at each
    coupling step, so that an unstable setting stops with the limit it
    violates instead of a floating-point exception some steps later.

    The DEM integrates the fluid force of the start of the interval,
    beta (U - v), unchanged over the coupling interval dtc: the slip w obeys
    w_{n+1} = (1 - dtc/tau) w_n with tau = (m_p + m_a)/beta, which overshoots
    above dtc/tau = 1 and grows above 2. Per cell,
    tau = (rho_p + C_a rho_f)(1 - eps)/(rho_f Ksl) (Ksl = sum of beta over
    rho_f V), with the smallest particle density and the smallest
    apparent-mass coefficient of the force models: an estimate on the short
    side. Above maxIntervalToResponseTime the run stops (FatalError naming
    the cell and the largest stable dem.stepsPerCoupling); above 1 it warns
    once.
\*---------------------------------------------------------------------------*/

#ifndef responseTimeCheck_H
#define responseTimeCheck_H

#include "particleCloud.H"

namespace Foam
{

class responseTimeCheck
{
    const couplingControl& control_;

    //- C_a of the apparent mass the force models add (0: none)
    const scalar apparentMassCoefficient_;

    //- The warning above an interval of one response time is given once
    bool warned_;

public:

    responseTimeCheck(const particleCloud& cloud);

    //- Check the coupling step the cloud has just made (its Ksl and eps);
    //  the time it takes goes to the cloud's 'checks' stage
    void check
    (
        particleCloud& cloud,
        const volScalarField& Ksl,
        const volScalarField& eps
    );
};

} // End namespace Foam

#endif
