#include "dividedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "processorPolyPatch.H"

namespace Foam
{
    defineTypeNameAndDebug(dividedVoidFraction, 0);
    addToRunTimeSelectionTable
    (
        voidFractionModel, dividedVoidFraction, dictionary
    );
}


Foam::dividedVoidFraction::dividedVoidFraction
(
    const dictionary& dict,
    const fvMesh& mesh,
    const locateModel& locate
)
:
    voidFractionModel(dict, mesh, locate),
    unitPoints_(),
    reach_(0),
    cells_(),
    nearStart_(),
    near_(),
    farMargin_(),
    partsInCell_(),
    landed_()
{
    // 14 directions: 6 along the axes, 8 along the diagonals
    List<vector> dirs;
    for (direction c = 0; c < 3; ++c)
    {
        vector e(Zero);
        e[c] = 1;
        dirs.append(e);
        dirs.append(-e);
    }
    for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
    for (int sz = -1; sz <= 1; sz += 2)
    {
        dirs.append(vector(sx, sy, sz)/Foam::sqrt(3.0));
    }

    // Equal-volume parts: core (1/29), shell 1 (14/29), shell 2 (14/29);
    // each shell's point at the radius that halves its volume
    const scalar r1 = Foam::cbrt(8.0/29.0);
    const scalar r2 = Foam::cbrt(22.0/29.0);
    unitPoints_.append(vector::zero);
    for (const vector& d : dirs) unitPoints_.append(r1*d);
    for (const vector& d : dirs) unitPoints_.append(r2*d);
    reach_ = r2;
    if (unitPoints_.size() != nParts)
    {
        FatalErrorInFunction << unitPoints_.size() << " parts, not " << nParts
            << abort(FatalError);
    }
    forAll(unitPoints_, i)
    {
        ux_[i] = unitPoints_[i].x();
        uy_[i] = unitPoints_[i].y();
        uz_[i] = unitPoints_[i].z();
    }
}


Foam::label Foam::dividedVoidFraction::visit
(
    const label celli,
    const point& p,
    const scalar reach
) const
{
    forAll(cells_, j)
    {
        if (cells_[j] == celli) return j;
    }
    // A plane the centre lies further than reach inside of is beyond every
    // part's reach; it only bounds the margin (by -(d0 + reach))
    const cellFacePlanes& planes = locate_.planes();
    scalar farMargin = GREAT;
    for (label k = planes.begin(celli); k < planes.end(celli); ++k)
    {
        const scalar d0 = planes.distance(p, k);
        if (d0 + reach > 0)
        {
            near_.append(k);
        }
        else
        {
            farMargin = min(farMargin, -(d0 + reach));
        }
    }
    cells_.append(celli);
    nearStart_.append(near_.size());
    farMargin_.append(farMargin);
    partsInCell_.append(0);
    return cells_.size() - 1;
}


Foam::label Foam::dividedVoidFraction::acrossProcessorFace
(
    const label celli,
    const label plane
) const
{
    // The planes of a cell are its faces in mesh.cells() order
    const label facei =
        mesh_.cells()[celli][plane - locate_.planes().begin(celli)];
    if (mesh_.isInternalFace(facei)) return -1;
    const label patchi = mesh_.boundaryMesh().whichPatch(facei);
    if (!isA<processorPolyPatch>(mesh_.boundaryMesh()[patchi])) return -1;
    return particleKernel::remote(facei - mesh_.nInternalFaces());
}


Foam::scalar Foam::dividedVoidFraction::addParticle
(
    const point& p,
    const scalar r,
    const label celli,
    particleKernel& kernel
) const
{
    // The parts move with the particle: the kernel holds while every part
    // stays in its cell; a part outside the local mesh forbids reuse.
    // Each part walks from the particle's cell as the locate walk would,
    // but is tested only against the planes of a cell that some part can
    // lie beyond (those the centre lies within reach of): usually none to
    // three of six, found once per cell for all 29 parts.
    const cellFacePlanes& planes = locate_.planes();
    const scalar reach = r*reach_;
    cells_.clear();
    near_.clear();
    nearStart_.clear();
    nearStart_.append(0);
    farMargin_.clear();
    partsInCell_.clear();
    landed_.clear();
    visit(celli, p, reach);
    if (nearStart_[1] == 0)
    {
        // The whole particle lies in its cell
        kernel.add(celli, 1);
        kernel.close();
        return farMargin_[0];
    }

    // All parts against the particle's own cell first, plane by plane:
    // a part's distance beyond plane k is d0 + r (n & u)
    for (label i = 0; i < nParts; ++i) dFirst_[i] = -GREAT;
    for (label n = nearStart_[0]; n < nearStart_[1]; ++n)
    {
        const label k = near_[n];
        const vector& nk = planes.normal(k);
        const scalar d0 = planes.distance(p, k);
        const scalar rx = r*nk.x(), ry = r*nk.y(), rz = r*nk.z();
        for (label i = 0; i < nParts; ++i)
        {
            dFirst_[i] = max(dFirst_[i], d0 + (rx*ux_[i] + ry*uy_[i] + rz*uz_[i]));
        }
    }

    const scalar w = 1.0/nParts;
    const label maxSteps = locate_.maxWalkSteps();
    scalar margin = GREAT;
    for (label i = 0; i < nParts; ++i)
    {
        if (dFirst_[i] <= 0)
        {
            // In the particle's own cell (most parts)
            if (partsInCell_[0]++ == 0) landed_.append(0);
            margin = min(margin, min(-dFirst_[i], farMargin_[0]));
            continue;
        }
        const point q = p + r*unitPoints_[i];
        label j = 0;
        label c = -1;       // a cell found by the locate model, if it is asked
        scalar m = 0;
        for (label step = 0; step <= maxSteps; ++step)
        {
            scalar dMax = -GREAT;
            label plane = -1;
            for (label n = nearStart_[j]; n < nearStart_[j + 1]; ++n)
            {
                const scalar d = planes.distance(q, near_[n]);
                if (d > dMax)
                {
                    dMax = d;
                    plane = near_[n];
                }
            }
            if (dMax <= 0 && j > 0)
            {
                if (partsInCell_[j]++ == 0) landed_.append(j);
                m = min(-dMax, farMargin_[j]);
                break;
            }
            // (in the first cell the batch above found the part beyond a
            // near plane: it crosses the furthest, even if round-off puts
            // it a hair inside here)
            const label next = planes.across(plane);
            if (next < 0 || step == maxSteps)
            {
                // Beyond the local mesh, or far: the locate model decides;
                // beyond a processor face the part goes to the cell across
                // it, on the neighbouring rank; beyond the mesh it stays here
                c = locate_.locate(q, cells_[j], m);
                if (c < 0)
                {
                    c = next < 0 ? acrossProcessorFace(cells_[j], plane) : -1;
                    if (c == -1) c = celli;
                    m = 0;
                }
                break;
            }
            j = visit(next, p, reach);
        }
        margin = min(margin, m);
        if (c != -1) kernel.add(c, w);     // -1: landed among the reach's cells
    }
    // The parts found among the cells of the reach, each cell once, in
    // the order the parts reached them (the same kernel, entry for entry,
    // wherever within its margin the particle lies)
    for (const label j : landed_)
    {
        kernel.add(cells_[j], partsInCell_[j]*w);
    }
    kernel.close();
    return margin;
}
