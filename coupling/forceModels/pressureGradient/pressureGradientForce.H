/*---------------------------------------------------------------------------*\
    libcoupling: pressureGradientForce ('pressureGradient')

    F = -V_p rho grad(p): the fluid pressure (including its hydrostatic
    part, hence the buoyancy) on the particle. Formulation A: its reaction is
    already in the fluid's -eps grad(p) term, so none is added to the fluid.
\*---------------------------------------------------------------------------*/

#ifndef pressureGradientForce_H
#define pressureGradientForce_H

#include "forceModel.H"

namespace Foam
{

class pressureGradientForce
:
    public forceModel
{

public:

    TypeName("pressureGradient");

    pressureGradientForce
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    void add(const particleSample& s, particleForce& f) const override;

    word description() const override;

    unsigned needs() const override { return sampleGradP; }
};

} // End namespace Foam

#endif
