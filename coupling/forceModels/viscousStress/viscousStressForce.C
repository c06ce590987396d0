#include "viscousStressForce.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(viscousStressForce, 0);
    addToRunTimeSelectionTable(forceModel, viscousStressForce, dictionary);
}


Foam::viscousStressForce::viscousStressForce
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g)
{}


void Foam::viscousStressForce::add
(
    const particleSample& s,
    particleForce& f
) const
{
    f.explicitForce += s.V*control_.rhoFluid()*s.divTau;
}


Foam::word Foam::viscousStressForce::description() const
{
    return "viscous-stress divergence V_p rho nu lap(U)";
}
