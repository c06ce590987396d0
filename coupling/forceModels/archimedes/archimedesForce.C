#include "archimedesForce.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(archimedesForce, 0);
    addToRunTimeSelectionTable(forceModel, archimedesForce, dictionary);
}


Foam::archimedesForce::archimedesForce
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g)
{}


void Foam::archimedesForce::add
(
    const particleSample& s,
    particleForce& f
) const
{
    const vector F = -control_.rhoFluid()*s.V*g_;
    f.explicitForce += F;
    f.fluidReaction -= F;
}


Foam::word Foam::archimedesForce::description() const
{
    return "buoyancy -rho V_p g, reaction on the fluid";
}
