#include "addedMassForce.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(addedMassForce, 0);
    addToRunTimeSelectionTable(forceModel, addedMassForce, dictionary);
}


Foam::addedMassForce::addedMassForce
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g),
    law_(law::constant),
    Ca_(dimensionedScalar::getOrDefault("Ca", dict, dimless, 0.5).value())
{
    const word lawName(dict.getOrDefault<word>("coefficient", "constant"));
    if (lawName == "Zuber")
    {
        law_ = law::Zuber;
    }
    else if (lawName != "constant")
    {
        FatalIOErrorInFunction(dict)
            << "coefficient " << lawName << " unknown: valid are constant, Zuber"
            << exit(FatalIOError);
    }
    if (Ca_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Ca " << Ca_ << " must not be negative" << exit(FatalIOError);
    }
}


Foam::scalar Foam::addedMassForce::coefficient(const scalar eps) const
{
    if (law_ == law::Zuber)
    {
        const scalar phi = min(max(1 - eps, 0.0), 0.9);
        return 0.5*(1 + 2*phi)/(1 - phi);
    }
    return Ca_;
}


Foam::scalar Foam::addedMassForce::apparentMassCoefficient() const
{
    return coefficient(1);
}


void Foam::addedMassForce::add(const particleSample& s, particleForce& f) const
{
    const scalar mf = coefficient(s.eps)*control_.rhoFluid()*s.V;
    f.addedMass += mf;
    f.explicitForce += mf*(s.DUDt - g_);
    f.fluidReaction -= mf*(s.DUDt - s.a);
}


Foam::word Foam::addedMassForce::description() const
{
    return law_ == law::Zuber
        ? word("added mass, Zuber C_a = 0.5 (1 + 2 phi)/(1 - phi)")
        : word("added mass, C_a = " + Foam::name(Ca_));
}
