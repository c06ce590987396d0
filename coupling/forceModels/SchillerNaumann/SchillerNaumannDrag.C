#include "SchillerNaumannDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
    defineTypeNameAndDebug(SchillerNaumannDrag, 0);
    addToRunTimeSelectionTable(forceModel, SchillerNaumannDrag, dictionary);
}


Foam::SchillerNaumannDrag::SchillerNaumannDrag
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g)
{}


void Foam::SchillerNaumannDrag::add
(
    const particleSample& s,
    particleForce& f
) const
{
    const scalar nu = control_.nuFluid();
    const scalar rho = control_.rhoFluid();
    const scalar ur = mag(s.Uf - s.v);
    const scalar Re = ur*s.d/nu;
    if (Re < 1000)
    {
        // 3 pi mu d (1 + 0.15 Re^0.687): finite as Re -> 0
        f.beta += 3*constant::mathematical::pi*rho*nu*s.d
                 *(1 + 0.15*Foam::pow(Re, 0.687));
    }
    else
    {
        f.beta += 0.5*rho*0.44*0.25*constant::mathematical::pi*sqr(s.d)*ur;
    }
}


Foam::word Foam::SchillerNaumannDrag::description() const
{
    return "single-sphere drag, Cd = 24/Re (1 + 0.15 Re^0.687)";
}
