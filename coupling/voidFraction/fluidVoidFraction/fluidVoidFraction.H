/*---------------------------------------------------------------------------*\
    libcoupling: fluidVoidFraction

    The void fraction the fluid equations use (voidfractionFluid), following
    the particles' one (voidfraction) at a bounded rate.

    The particles' void fraction changes in steps: a particle inserted by
    the DEM appears at once, and a big particle's staircase (bigParticle) or
    a particle crossing a face (centre) switches cells in one coupling step.
    Seen as it is by the fluid, d(eps)/dt in the pressure equation displaces
    the fluid of those cells within one CFD step: the displaced volume per
    step, sum(delta eps V), leaves through the outlets whatever deltaT is,
    with a Courant number there of sum(delta eps V)/(A_outlet h), which a
    few large particles inserted at once next to a narrow outlet drive far
    above 1.

    So each cell changes by at most maxVoidFractionChange per CFD step, and
    a change is spread evenly over the CFD steps of its coupling interval.
    The particle side (drag, volume accounting, written voidfraction) keeps
    the exact eps; the volume the fluid still has to displace is printed
    when the limit acts. On a fresh start the particles the first coupling
    step finds were there at the start time: the fluid takes their eps as
    its initial value (no displacement; a frozen bed too). Frozen particles,
    prescribedFluid and dry take the particles' eps as it is. A restart
    reads voidfractionFluid.
\*---------------------------------------------------------------------------*/

#ifndef fluidVoidFraction_H
#define fluidVoidFraction_H

#include "volFields.H"
#include "couplingControl.H"
#include "stageTimers.H"

namespace Foam
{

class fluidVoidFraction
{
    const couplingControl& control_;

    //- No voidfractionFluid at the start time: the first update takes the
    //  particles' eps as the initial condition
    bool initial_;

    volScalarField eps_;

    //- Did the start time hold a voidfractionFluid?
    static bool found(const volScalarField& particleEps);

public:

    //- Read voidfractionFluid of the start time, or start from the
    //  particles' eps (its boundary conditions too)
    fluidVoidFraction
    (
        const volScalarField& particleEps,
        const couplingControl& control
    );

    fluidVoidFraction(const fluidVoidFraction&) = delete;
    void operator=(const fluidVoidFraction&) = delete;

    //- The fluid's void fraction
    volScalarField& eps() { return eps_; }
    const volScalarField& eps() const { return eps_; }

    //- The fluid's eps of this CFD step from the particles'; the time it
    //  takes goes to the 'checks' stage of timers
    void update(const volScalarField& particleEps, stageTimers& timers);
};

} // End namespace Foam

#endif
