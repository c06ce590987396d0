#include "cellFacePlanes.H"

Foam::cellFacePlanes::cellFacePlanes(const polyMesh& mesh)
:
    offsets_(mesh.nCells() + 1, 0),
    normal_(),
    offset_(),
    across_(),
    maxPlanes_(0)
{
    const cellList& cells = mesh.cells();
    const labelUList& own = mesh.faceOwner();
    const labelUList& nei = mesh.faceNeighbour();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();

    forAll(cells, celli)
    {
        offsets_[celli + 1] = offsets_[celli] + cells[celli].size();
        maxPlanes_ = max(maxPlanes_, cells[celli].size());
    }
    const label n = offsets_.last();
    normal_.setSize(n);
    offset_.setSize(n);
    across_.setSize(n);

    forAll(cells, celli)
    {
        label k = offsets_[celli];
        for (const label facei : cells[celli])
        {
            const bool owner = (own[facei] == celli);
            const vector nf = (owner ? 1 : -1)*Sf[facei]/mag(Sf[facei]);
            normal_[k] = nf;
            offset_[k] = nf & Cf[facei];
            across_[k] =
                mesh.isInternalFace(facei)
              ? (owner ? nei[facei] : own[facei])
              : -1;
            ++k;
        }
    }
}
