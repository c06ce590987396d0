/*---------------------------------------------------------------------------*\
    libcoupling: normalisedDrag

    The common form of the drag laws written as a force normalised by the
    Stokes drag on the superficial slip: beta = 3 pi mu d eps F(eps, Re),
    Re = rho eps |Uf - v| d/mu. A law supplies F only (Beetstra, Di Felice).
\*---------------------------------------------------------------------------*/

#ifndef normalisedDrag_H
#define normalisedDrag_H

#include "forceModel.H"

namespace Foam
{

class normalisedDrag
:
    public forceModel
{
public:

    normalisedDrag
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    )
    :
        forceModel(name, dict, control, g)
    {}

    //- The normalised drag F(eps, Re) of the law
    virtual scalar normalisedForce(const scalar eps, const scalar Re) const = 0;

    void add(const particleSample& s, particleForce& f) const override;
};

} // End namespace Foam

#endif
