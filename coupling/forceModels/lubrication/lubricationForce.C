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
    const periodicBox& periodic,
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

    // The force of pair (i, j), r = x_j - x_i
    const auto pairForce = [&]
    (
        const label i, const label j, const vector& r, const scalar dist2
    )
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
    };

    if (!periodic.any())
    {
        pairs_.forAllPairs(x, h, pairForce);
        return;
    }

    // Periodic: the particles within h of a periodic face get images a
    // period away (every combination of the axes whose faces they are near),
    // so that a pair across a face is a particle and an image. Of its two
    // such pairs (a with b's image, b with a's) the one whose particle has
    // the lower index counts; two images never pair
    const label n = x.size();
    const boundBox& box = periodic.box();
    DynamicList<point> xs(x);
    DynamicList<label> original(identity(n));
    for (label i = 0; i < n; ++i)
    {
        FixedList<FixedList<scalar, 3>, 3> shifts;
        FixedList<label, 3> nShifts(1);
        for (direction c = 0; c < 3; ++c)
        {
            shifts[c][0] = 0;
            if (!periodic.periodic(c)) continue;
            const scalar L = periodic.period(c);
            if (x[i][c] - box.min()[c] < h) shifts[c][nShifts[c]++] = L;
            if (box.max()[c] - x[i][c] < h) shifts[c][nShifts[c]++] = -L;
        }
        for (label a = 0; a < nShifts[0]; ++a)
        for (label b = 0; b < nShifts[1]; ++b)
        for (label c = 0; c < nShifts[2]; ++c)
        {
            if (a + b + c == 0) continue;
            xs.append(x[i] + vector(shifts[0][a], shifts[1][b], shifts[2][c]));
            original.append(i);
        }
    }
    pairs_.forAllPairs
    (
        xs, h,
        [&](const label a, const label b, const vector& r, const scalar dist2)
        {
            const bool imageA = a >= n, imageB = b >= n;
            if (!imageA && !imageB)
            {
                pairForce(a, b, r, dist2);
                return;
            }
            if (imageA && imageB) return;
            const label i = original[a], j = original[b];
            const label own = imageA ? j : i;
            const label image = imageA ? i : j;
            if (own >= image) return;
            pairForce(i, j, r, dist2);
        }
    );
}


Foam::word Foam::lubricationForce::description() const
{
    return "lubrication between close pairs, cutoff " + Foam::name(cutoff_)
         + " r*, minimum gap " + Foam::name(minGap_) + " r*";
}
