#include "constantDrag.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(constantDrag, 0);
    addToRunTimeSelectionTable(forceModel, constantDrag, dictionary);
}


Foam::constantDrag::constantDrag
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g),
    beta_(dimensionedScalar("beta", dimMass/dimTime, dict).value())
{
    if (beta_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "beta " << beta_ << " must not be negative" << exit(FatalIOError);
    }
}


void Foam::constantDrag::add(const particleSample&, particleForce& f) const
{
    f.beta += beta_;
}


Foam::word Foam::constantDrag::description() const
{
    return "constant drag coefficient beta = " + Foam::name(beta_) + " kg/s";
}
