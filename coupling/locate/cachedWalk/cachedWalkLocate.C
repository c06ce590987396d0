#include "cachedWalkLocate.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(cachedWalkLocate, 0);
    addToRunTimeSelectionTable(locateModel, cachedWalkLocate, dictionary);
}


Foam::cachedWalkLocate::cachedWalkLocate
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    locateModel(dict, mesh)
{}


Foam::label Foam::cachedWalkLocate::locate
(
    const point& p,
    const label hint
) const
{
    scalar margin;
    return locate(p, hint, margin);
}


Foam::label Foam::cachedWalkLocate::locate
(
    const point& p0,
    const label hint,
    scalar& margin
) const
{
    // A point beyond a periodic face (a DEM atom between neighbour-list
    // rebuilds, a kernel part) is found at its image in the box
    const point p(periodic_.wrap(p0));
    margin = 0;
    if (hint < 0 || hint >= mesh_.nCells())
    {
        const label celli = search(p);
        if (celli >= 0) margin = insideMargin(p, celli);
        return celli;
    }

    label celli = hint;
    for (label step = 0; step < maxWalkSteps_; ++step)
    {
        // Cross the face the point lies furthest beyond; when it lies
        // beyond none, that largest distance is minus its margin
        label plane;
        const scalar dMax = planes_.maxDistance(p, celli, plane);
        if (dMax <= 0)
        {
            margin = -dMax;
            return celli;
        }
        const label next = planes_.across(plane);
        if (next < 0)
        {
            // Beyond a boundary or processor face of this mesh
            const label found = search(p);
            if (found >= 0) margin = insideMargin(p, found);
            return found;
        }
        celli = next;
    }
    const label found = search(p);
    if (found >= 0) margin = insideMargin(p, found);
    return found;
}
