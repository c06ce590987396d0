#include "GidaspowErgunWenYuDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
    defineTypeNameAndDebug(GidaspowErgunWenYuDrag, 0);
    addToRunTimeSelectionTable(forceModel, GidaspowErgunWenYuDrag, dictionary);
}


Foam::GidaspowErgunWenYuDrag::GidaspowErgunWenYuDrag
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g),
    switchVoidFraction_
    (
        dimensionedScalar::getOrDefault("switchVoidFraction", dict, dimless, 0.8).value()
    )
{}


void Foam::GidaspowErgunWenYuDrag::add
(
    const particleSample& s,
    particleForce& f
) const
{
    const scalar rho = control_.rhoFluid();
    const scalar mu = rho*control_.nuFluid();
    const scalar ur = mag(s.Uf - s.v);
    const scalar eps = s.eps;

    // Per particle: beta_mixture V_p/(1-eps), the (1-eps) factor cancelled
    if (eps < switchVoidFraction_)
    {
        f.beta += s.V*(150*(1 - eps)*mu/(eps*sqr(s.d)) + 1.75*rho*ur/s.d);
    }
    else
    {
        // 0.75 Cd eps rho ur/d eps^-2.65 V_p written with Cd Re, finite at Re=0
        const scalar Re = eps*rho*ur*s.d/mu;
        const scalar CdRe =
            Re < 1000 ? 24*(1 + 0.15*Foam::pow(Re, 0.687)) : 0.44*Re;
        f.beta += s.V*0.75*CdRe*mu/sqr(s.d)*Foam::pow(eps, -2.65);
    }
}


Foam::word Foam::GidaspowErgunWenYuDrag::description() const
{
    return "Gidaspow: Ergun below eps = " + Foam::name(switchVoidFraction_)
         + ", Wen-Yu above";
}
