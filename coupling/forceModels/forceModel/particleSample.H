/*---------------------------------------------------------------------------*\
    libcoupling: particleSample

    What a force model sees of one particle and of the fluid around it
    (fluid values interpolated with the particle's kernel). SI units;
    gradP is the kinematic pressure gradient (p/rho), divTau the kinematic
    viscous-stress divergence nu lap(U), DUDt the fluid's material
    acceleration. The optional fields are filled only when a selected model
    asks for them (forceModel::needs).
\*---------------------------------------------------------------------------*/

#ifndef particleSample_H
#define particleSample_H

#include "vector.H"

namespace Foam
{

struct particleSample
{
    vector v;       //!< particle velocity
    vector a;       //!< particle acceleration over the last coupling interval
    scalar d;       //!< diameter
    scalar rho;     //!< particle density
    scalar V;       //!< particle volume
    vector Uf;      //!< fluid velocity at the particle
    vector gradP;   //!< kinematic pressure gradient at the particle
    vector divTau;  //!< kinematic viscous-stress divergence at the particle
    vector DUDt;    //!< fluid material acceleration at the particle
    scalar eps;     //!< void fraction at the particle
};

//- The forces on one particle, split as the fluid solver needs them
struct particleForce
{
    scalar beta = 0;                //!< implicit part: F = beta (Uf - v)
    vector explicitForce = Zero;    //!< explicit part felt by the particle
    vector fluidReaction = Zero;    //!< explicit part the fluid must feel
    scalar addedMass = 0;           //!< mass the particle carries along [kg]
};

//- Optional fluid fields a force model may need
enum sampleField : unsigned
{
    sampleGradP = 1,
    sampleDivTau = 2,
    sampleDUDt = 4
};

} // End namespace Foam

#endif
