/*---------------------------------------------------------------------------*\
    libcoupling: BeetstraDrag ('Beetstra')

    Beetstra, van der Hoef & Kuipers (2007), monodisperse: beta = 3 pi mu d eps F
      F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
        + 0.413 Re/(24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343)
          / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2)),
      phi = 1 - eps, Re = rho eps |Uf - v| d/mu.
    The normalised force F is exposed for the reference tests.
\*---------------------------------------------------------------------------*/

#ifndef BeetstraDrag_H
#define BeetstraDrag_H

#include "normalisedDrag.H"

namespace Foam
{

class BeetstraDrag
:
    public normalisedDrag
{

public:

    TypeName("Beetstra");

    BeetstraDrag
    (
        const word& name,
        const dictionary& dict,
        const couplingControl& control,
        const vector& g
    );

    word description() const override;

    scalar normalisedForce(const scalar eps, const scalar Re) const override
    {
        return F(eps, Re);
    }

    //- The normalised drag F(eps, Re)
    static scalar F(const scalar eps, const scalar Re);
};

} // End namespace Foam

#endif
