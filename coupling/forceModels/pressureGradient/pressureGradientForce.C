#include "pressureGradientForce.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(pressureGradientForce, 0);
    addToRunTimeSelectionTable(forceModel, pressureGradientForce, dictionary);
}


Foam::pressureGradientForce::pressureGradientForce
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g)
{
    if (control.formulation() != couplingControl::formulationType::A)
    {
        WarningInFunction
            << "force " << name << ": pressureGradient belongs to formulation"
            << " A; formulation B carries buoyancy with 'archimedes'" << endl;
    }
}


void Foam::pressureGradientForce::add
(
    const particleSample& s,
    particleForce& f
) const
{
    f.explicitForce -= s.V*control_.rhoFluid()*s.gradP;
}


Foam::word Foam::pressureGradientForce::description() const
{
    return "pressure-gradient force -V_p rho grad(p)";
}
