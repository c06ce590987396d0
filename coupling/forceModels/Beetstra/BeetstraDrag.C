#include "BeetstraDrag.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(BeetstraDrag, 0);
    addToRunTimeSelectionTable(forceModel, BeetstraDrag, dictionary);
}


Foam::BeetstraDrag::BeetstraDrag
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    normalisedDrag(name, dict, control, g)
{}


Foam::scalar Foam::BeetstraDrag::F(const scalar eps, const scalar Re)
{
    const scalar phi = 1 - eps;
    const scalar lowRe = 10*phi/sqr(eps) + sqr(eps)*(1 + 1.5*Foam::sqrt(phi));
    if (Re <= 0)
    {
        return lowRe;
    }
    // Re^-0.343 and 10^(3 phi) Re^(-(1 + 4 phi)/2) from one log and two
    // exps: the three pows were a third of the per-particle force cost
    static const scalar ln10 = Foam::log(10.0);
    const scalar lnRe = Foam::log(Re);
    const scalar inertial =
        0.413*Re/(24*sqr(eps))
       *(1/eps + 3*eps*phi + 8.4*Foam::exp(-0.343*lnRe))
       /(1 + Foam::exp(3*phi*ln10 - 0.5*(1 + 4*phi)*lnRe));
    return lowRe + inertial;
}


Foam::word Foam::BeetstraDrag::description() const
{
    return "Beetstra et al. (2007) monodisperse drag";
}
