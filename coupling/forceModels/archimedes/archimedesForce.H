/*---------------------------------------------------------------------------*\
    libcoupling: archimedesForce ('archimedes')

    F = -rho V_p g, the buoyancy of formulation B (pressure in the fluid
    only); its reaction goes to the fluid, which keeps the mixture's
    hydrostatic balance.
\*---------------------------------------------------------------------------*/

#ifndef archimedesForce_H
#define archimedesForce_H

#include "forceModel.H"

namespace Foam
{

class archimedesForce
:
    public forceModel
{

public:

    TypeName("archimedes");

    archimedesForce
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    void add(const particleSample& s, particleForce& f) const override;

    word description() const override;
};

} // End namespace Foam

#endif
