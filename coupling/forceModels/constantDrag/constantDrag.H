/*---------------------------------------------------------------------------*\
    libcoupling: constantDrag ('constantDrag')

    F = beta (Uf - v) with a constant beta [kg/s] from the dictionary: the
    verification drag (exponential relaxation with time constant m/beta).
\*---------------------------------------------------------------------------*/

#ifndef constantDrag_H
#define constantDrag_H

#include "forceModel.H"

namespace Foam
{

class constantDrag
:
    public forceModel
{
    scalar beta_;

public:

    TypeName("constantDrag");

    constantDrag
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
