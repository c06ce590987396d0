/*---------------------------------------------------------------------------*\
    libcoupling: DiFeliceDrag ('DiFelice')

    Di Felice (1994): F = 1/2 Cd rho pi d^2/4 eps^2 |Uf - v| (Uf - v) eps^-chi,
      Cd = (0.63 + 4.8/sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2),
      Re = rho eps |Uf - v| d/mu.
\*---------------------------------------------------------------------------*/

#ifndef DiFeliceDrag_H
#define DiFeliceDrag_H

#include "normalisedDrag.H"

namespace Foam
{

class DiFeliceDrag
:
    public normalisedDrag
{

public:

    TypeName("DiFelice");

    DiFeliceDrag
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

    //- beta/(3 pi mu d eps), the drag normalised like Beetstra's F
    static scalar F(const scalar eps, const scalar Re);
};

} // End namespace Foam

#endif
