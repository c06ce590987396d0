/*---------------------------------------------------------------------------*\
    libcoupling: particleSample

    What a force model sees of one particle and of the fluid around it
    (fluid values interpolated with the particle's kernel). SI units;
    gradP is the kinematic pressure gradient (p/rho).
\*---------------------------------------------------------------------------*/

#ifndef particleSample_H
#define particleSample_H

#include "vector.H"

namespace Foam
{

struct particleSample
{
    vector v;       //!< particle velocity
    scalar d;       //!< diameter
    scalar rho;     //!< particle density
    scalar V;       //!< particle volume
    vector Uf;      //!< fluid velocity at the particle
    vector gradP;   //!< kinematic pressure gradient at the particle
    scalar eps;     //!< void fraction at the particle
};

//- The forces on one particle, split as the fluid solver needs them
struct particleForce
{
    scalar beta = 0;                //!< implicit part: F = beta (Uf - v)
    vector explicitForce = Zero;    //!< explicit part felt by the particle
    vector fluidReaction = Zero;    //!< explicit part the fluid must feel (-F)
};

} // End namespace Foam

#endif
