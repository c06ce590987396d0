/*---------------------------------------------------------------------------*\
    libcoupling: viscousStressForce ('viscousStress')

    F = V_p rho div(tau) = V_p rho nu lap(U): the divergence of the fluid's
    viscous stress on the particle (formulation A; its reaction is in the
    fluid's own viscous term, so none is added to the fluid).
\*---------------------------------------------------------------------------*/

#ifndef viscousStressForce_H
#define viscousStressForce_H

#include "forceModel.H"

namespace Foam
{

class viscousStressForce
:
    public forceModel
{

public:

    TypeName("viscousStress");

    viscousStressForce
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    void add(const particleSample& s, particleForce& f) const override;

    word description() const override;

    unsigned needs() const override { return sampleDivTau; }
};

} // End namespace Foam

#endif
