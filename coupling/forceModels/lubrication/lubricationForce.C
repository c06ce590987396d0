#include "lubricationForce.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "HashTable.H"
#include "FixedList.H"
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

    // Hash grid with cells larger than the largest interaction distance
    scalar dMax = 0;
    forAll(d, i) dMax = max(dMax, d[i]);
    const scalar h = dMax*(1 + 0.5*cutoff_);
    typedef FixedList<label, 3> key;
    HashTable<DynamicList<label>, key, key::Hash<>> grid(2*x.size());
    auto keyOf = [h](const point& p)
    {
        key k;
        for (direction c = 0; c < 3; ++c) k[c] = label(std::floor(p[c]/h));
        return k;
    };
    forAll(x, i) grid(keyOf(x[i])).append(i);

    forAll(x, i)
    {
        const key ki = keyOf(x[i]);
        for (label a = -1; a <= 1; ++a)
        for (label b = -1; b <= 1; ++b)
        for (label c = -1; c <= 1; ++c)
        {
            key kj(ki);
            kj[0] += a; kj[1] += b; kj[2] += c;
            auto iter = grid.cfind(kj);
            if (!iter.found()) continue;
            for (const label j : iter.val())
            {
                if (j <= i) continue;
                const vector r = x[j] - x[i];
                const scalar dist = mag(r);
                const scalar ri = 0.5*d[i], rj = 0.5*d[j];
                const scalar rStar = ri*rj/(ri + rj);
                const scalar gap = dist - ri - rj;
                const scalar hc = cutoff_*rStar;
                if (gap >= hc || dist < VSMALL) continue;
                const vector n = r/dist;
                // approach speed (positive when closing)
                const scalar vn = (v[i] - v[j]) & n;
                const scalar hEff = max(gap, minGap_*rStar);
                const scalar Fn =
                    6*constant::mathematical::pi*mu*sqr(rStar)*vn*(1/hEff - 1/hc);
                // resists the relative normal motion
                F[i] -= Fn*n;
                F[j] += Fn*n;
            }
        }
    }
}


Foam::word Foam::lubricationForce::description() const
{
    return "lubrication between close pairs, cutoff " + Foam::name(cutoff_)
         + " r*, minimum gap " + Foam::name(minGap_) + " r*";
}
