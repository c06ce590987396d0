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
    const scalar inertial =
        0.413*Re/(24*sqr(eps))
       *(1/eps + 3*eps*phi + 8.4*Foam::pow(Re, -0.343))
       /(1 + Foam::pow(10.0, 3*phi)*Foam::pow(Re, -0.5*(1 + 4*phi)));
    return lowRe + inertial;
}


Foam::word Foam::BeetstraDrag::description() const
{
    return "Beetstra et al. (2007) monodisperse drag";
}
