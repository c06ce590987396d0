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
    unitPoints_()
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
    // Most parts lie in the particle's own cell: test them against its face
    // planes first, and walk only from the face a part lies beyond
    const cellFacePlanes& planes = locate_.planes();
    const scalar w = 1.0/unitPoints_.size();
    scalar margin = GREAT;
    for (const vector& u : unitPoints_)
    {
        const point q = p + r*u;
        label plane;
        const scalar dMax = planes.maxDistance(q, celli, plane);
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
