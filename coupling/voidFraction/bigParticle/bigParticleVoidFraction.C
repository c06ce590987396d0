#include "bigParticleVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "HashSet.H"

namespace Foam
{
    defineTypeNameAndDebug(bigParticleVoidFraction, 0);
    addToRunTimeSelectionTable
    (
        voidFractionModel, bigParticleVoidFraction, dictionary
    );
}


Foam::bigParticleVoidFraction::bigParticleVoidFraction
(
    const dictionary& dict,
    const fvMesh& mesh,
    const locateModel& locate
)
:
    voidFractionModel(dict, mesh, locate),
    radiusFactor_(dict.getOrDefault<scalar>("radiusFactor", 1.0))
{
    if (radiusFactor_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "radiusFactor " << radiusFactor_ << " must be positive"
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::bigParticleVoidFraction::addParticle
(
    const point& p,
    const scalar r,
    const label celli,
    particleKernel& kernel
) const
{
    const vectorField& C = mesh_.cellCentres();
    const scalarField& V = mesh_.cellVolumes();
    const labelListList& cc = mesh_.cellCells();
    // Across periodic faces too: distances to the nearest image
    const periodicBox& periodic = locate_.periodic();
    const scalar R = radiusFactor_*r;
    const scalar R2 = sqr(R);

    // The covered set holds while no visited cell centre crosses the
    // sphere: the margin is the smallest | |C - p| - R | seen
    scalar margin = GREAT;

    // Breadth-first walk over face neighbours, keeping covered centres.
    // The own cell is always visited, so the walk starts even when the
    // particle covers no centre at all.
    DynamicList<label> covered;
    DynamicList<label> front(1, celli);
    labelHashSet visited;
    visited.insert(celli);
    while (front.size())
    {
        DynamicList<label> next;
        for (const label c : front)
        {
            const scalar dist2 = magSqr(periodic.minimumImage(C[c] - p));
            const bool in = dist2 <= R2;
            margin = min(margin, mag(Foam::sqrt(dist2) - R));
            if (in) covered.append(c);
            if (!in && c != celli) continue;
            for (const label n : cc[c])
            {
                if (visited.insert(n)) next.append(n);
            }
            for (const label n : periodic.cyclicNeighbours(c))
            {
                if (visited.insert(n)) next.append(n);
            }
        }
        front.transfer(next);
    }

    if (covered.empty())
    {
        kernel.add(celli, 1);
    }
    else
    {
        scalar sumV = 0;
        for (const label c : covered) sumV += V[c];
        for (const label c : covered) kernel.add(c, V[c]/sumV);
    }
    kernel.close();
    return margin;
}
