#include "dividedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"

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
    near_()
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
    // Only the planes of the particle's cell that its centre lies within
    // reach of can have parts beyond them: test the parts against those
    // alone (usually none to three of six), and walk only from the plane a
    // part lies beyond. A far plane stays at least -(d0 + reach) from every
    // part: that bounds the margin it allows.
    const cellFacePlanes& planes = locate_.planes();
    const scalar reach = r*reach_;
    near_.clear();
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
    if (near_.empty())
    {
        // The whole particle lies in its cell
        kernel.add(celli, 1);
        kernel.close();
        return farMargin;
    }

    const scalar w = 1.0/unitPoints_.size();
    scalar margin = farMargin;
    for (const vector& u : unitPoints_)
    {
        const point q = p + r*u;
        scalar dMax = -GREAT;
        label plane = -1;
        for (const label k : near_)
        {
            const scalar d = planes.distance(q, k);
            if (d > dMax)
            {
                dMax = d;
                plane = k;
            }
        }
        label c = celli;
        scalar m = -dMax;
        if (dMax > 0)
        {
            const label next = planes.across(plane);
            c = locate_.locate(q, next >= 0 ? next : celli, m);
            if (c < 0) c = celli;   // outside the local mesh: keep it here
        }
        margin = min(margin, m);
        kernel.add(c, w);
    }
    kernel.close();
    return margin;
}
