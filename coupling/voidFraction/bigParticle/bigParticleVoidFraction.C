#include "bigParticleVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "HashSet.H"
#include "processorPolyPatch.H"
#include "syncTools.H"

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
    radiusFactor_(dict.getOrDefault<scalar>("radiusFactor", 1.0)),
    nbrProc_(mesh.nBoundaryFaces(), -1),
    anyProcessor_(false)
{
    if (radiusFactor_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "radiusFactor " << radiusFactor_ << " must be positive"
            << exit(FatalIOError);
    }
    syncTools::swapBoundaryCellList(mesh, mesh.cellCentres(), nbrCentre_);
    syncTools::swapBoundaryCellList(mesh, mesh.cellVolumes(), nbrVolume_);
    syncTools::swapBoundaryCellList(mesh, identity(mesh.nCells()), nbrCell_);
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!isA<processorPolyPatch>(pp)) continue;
        anyProcessor_ = anyProcessor_ || pp.size() > 0;
        const label proc = refCast<const processorPolyPatch>(pp).neighbProcNo();
        for (label f = 0; f < pp.size(); ++f)
        {
            nbrProc_[pp.start() + f - mesh.nInternalFaces()] = proc;
        }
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
    DynamicList<label> coveredAcross;       // boundary faces of processor patches
    HashSet<labelPair, labelPair::Hash<>> seenAcross;   // (rank, cell) once
    DynamicList<label> front(1, celli);
    labelHashSet visited;
    visited.insert(celli);
    const label nInternal = mesh_.nInternalFaces();
    static const labelList noFaces;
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
            for (const label f : anyProcessor_ ? mesh_.cells()[c] : noFaces)
            {
                if (f < nInternal || nbrProc_[f - nInternal] < 0) continue;
                const label bf = f - nInternal;
                const scalar d2 =
                    magSqr(periodic.minimumImage(nbrCentre_[bf] - p));
                margin = min(margin, mag(Foam::sqrt(d2) - R));
                if
                (
                    d2 <= R2
                 && seenAcross.insert(labelPair(nbrProc_[bf], nbrCell_[bf]))
                )
                {
                    coveredAcross.append(bf);
                }
            }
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

    if (covered.empty() && coveredAcross.empty())
    {
        kernel.add(celli, 1);
    }
    else
    {
        scalar sumV = 0;
        for (const label c : covered) sumV += V[c];
        for (const label bf : coveredAcross) sumV += nbrVolume_[bf];
        for (const label c : covered) kernel.add(c, V[c]/sumV);
        for (const label bf : coveredAcross)
        {
            kernel.add(particleKernel::remote(bf), nbrVolume_[bf]/sumV);
        }
    }
    kernel.close();
    return margin;
}
