#include "normalisedDrag.H"
#include "mathematicalConstants.H"

void Foam::normalisedDrag::add(const particleSample& s, particleForce& f) const
{
    const scalar rho = control_.rhoFluid();
    const scalar mu = rho*control_.nuFluid();
    const scalar Re = rho*s.eps*mag(s.Uf - s.v)*s.d/mu;
    f.beta += 3*constant::mathematical::pi*mu*s.d*s.eps*normalisedForce(s.eps, Re);
}
