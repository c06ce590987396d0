#include "lubricationForce.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include <cmath>

namespace Foam
{
    defineTypeNameAndDebug(lubricationForce, 0);
    addToRunTimeSelectionTable(forceModel, lubricationForce, dictionary);
}


Foam::lubricationForce::lubricationForce
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
:
    forceModel(name, dict, control, g),
    cutoff_(dimensionedScalar::getOrDefault("cutoff", dict, dimless, 0.5).value()),
    minGap_(dimensionedScalar::getOrDefault("minGap", dict, dimless, 0.01).value())
{
    if (!(minGap_ > 0) || !(cutoff_ > minGap_))
    {
        FatalIOErrorInFunction(dict)
            << "need 0 < minGap < cutoff (minGap " << minGap_ << ", cutoff "
            << cutoff_ << ")" << exit(FatalIOError);
    }
}


void Foam::lubricationForce::add(const particleSample&, particleForce&) const
{}


void Foam::lubricationForce::addPairForces
(
    const UList<point>& x,
    const UList<vector>& v,
    const UList<scalar>& d,
    UList<vector>& F
) const
{
    if (x.empty()) return;
    const scalar mu = control_.rhoFluid()*control_.nuFluid();

    // Bins no smaller than the largest interaction distance,
    // ri + rj + cutoff r* <= dMax (1 + cutoff/4)
    scalar dMax = 0;
    forAll(d, i) dMax = max(dMax, d[i]);
    const scalar h = dMax*(1 + 0.25*cutoff_);

    pairs_.forAllPairs
    (
        x, h,
        [&](const label i, const label j, const vector& r, const scalar dist2)
        {
            const scalar ri = 0.5*d[i], rj = 0.5*d[j];
            const scalar rSum = ri + rj;
            const scalar rStar = ri*rj/rSum;
            const scalar hc = cutoff_*rStar;
            if (dist2 >= sqr(rSum + hc) || dist2 < VSMALL) return;
            const scalar dist = std::sqrt(dist2);
            const vector n = r*(1/dist);
            // approach speed (positive when closing)
            const scalar vn = (v[i] - v[j]) & n;
            const scalar hEff = max(dist - rSum, minGap_*rStar);
            // 1/hEff - 1/hc in one division
            const scalar Fn =
                6*constant::mathematical::pi*mu*sqr(rStar)*vn
               *(hc - hEff)/(hEff*hc);
            // resists the relative normal motion
            F[i] -= Fn*n;
            F[j] += Fn*n;
        }
    );
}


Foam::word Foam::lubricationForce::description() const
{
    return "lubrication between close pairs, cutoff " + Foam::name(cutoff_)
         + " r*, minimum gap " + Foam::name(minGap_) + " r*";
}
