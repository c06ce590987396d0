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
    locateModel(dict, mesh),
    maxSteps_(dict.getOrDefault<label>("maxWalkSteps", 8))
{}


Foam::label Foam::cachedWalkLocate::locate
(
    const point& p,
    const label hint
) const
{
    if (hint < 0 || hint >= mesh_.nCells())
    {
        return search(p);
    }

    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();

    label celli = hint;
    for (label step = 0; step < maxSteps_; ++step)
    {
        // The face the point lies furthest beyond (outward normals)
        label exitFace = -1;
        scalar exitDist = 0;
        for (const label facei : mesh_.cells()[celli])
        {
            const scalar sign = (own[facei] == celli) ? 1 : -1;
            const scalar d =
                sign*((p - Cf[facei]) & Sf[facei])/mag(Sf[facei]);
            if (d > exitDist)
            {
                exitDist = d;
                exitFace = facei;
            }
        }
        if (exitFace < 0)
        {
            return celli;
        }
        if (!mesh_.isInternalFace(exitFace))
        {
            // Beyond a boundary or processor face of this mesh
            return search(p);
        }
        celli = (own[exitFace] == celli) ? nei[exitFace] : own[exitFace];
    }
    return search(p);
}
