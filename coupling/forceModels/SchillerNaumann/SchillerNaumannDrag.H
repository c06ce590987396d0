/*---------------------------------------------------------------------------*\
    libcoupling: SchillerNaumannDrag ('SchillerNaumann')

    Drag on a single sphere in an unbounded fluid (Schiller & Naumann 1933):
    Cd = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above, Re = |Uf-v| d/nu.
    No void-fraction correction: for dilute suspensions and verification.
\*---------------------------------------------------------------------------*/

#ifndef SchillerNaumannDrag_H
#define SchillerNaumannDrag_H

#include "forceModel.H"

namespace Foam
{

class SchillerNaumannDrag
:
    public forceModel
{

public:

    TypeName("SchillerNaumann");

    SchillerNaumannDrag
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
