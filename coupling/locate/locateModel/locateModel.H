/*---------------------------------------------------------------------------*\
    libcoupling: locateModel (run-time selectable: couplingProperties
    'locateModel')

    Finds the cell of this processor's mesh that contains a point, or -1.
    A hint (the particle's previous cell) lets a model start near the answer.
    With a margin it also says how far the point may move and stay in that
    cell (its distance to the nearest face plane): the particle cache reuses
    a cell and a kernel until a particle has moved that far.
\*---------------------------------------------------------------------------*/

#ifndef locateModel_H
#define locateModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "boundBox.H"
#include "cellFacePlanes.H"
#include "periodicBox.H"

namespace Foam
{

class locateModel
{
protected:

    const fvMesh& mesh_;

    //- This processor's own box (mesh.bounds() is global in parallel)
    boundBox localBox_;

    //- The cells' face planes, for the walk and the margins
    cellFacePlanes planes_;

    //- The mesh's periodic axes: points are wrapped into the box before
    //  they are searched for
    periodicBox periodic_;

    //- Faces a walk crosses before it gives up and searches
    //  (couplingProperties 'maxWalkSteps')
    label maxWalkSteps_;

    //- Relative inflation of the local box, so that points on the
    //  boundary pass the box test
    static constexpr scalar boxTolerance = 1e-9;

    //- Octree search in the local mesh for p wrapped into the periodic
    //  box, after a cheap box test
    label search(const point& p) const;

public:

    TypeName("locateModel");

    //- maxWalkSteps when the dictionary does not set it
    static const label defaultMaxWalkSteps = 8;

    declareRunTimeSelectionTable
    (
        autoPtr,
        locateModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    locateModel(const dictionary& dict, const fvMesh& mesh);
    virtual ~locateModel() = default;

    static autoPtr<locateModel> New(const dictionary& dict, const fvMesh& mesh);

    //- Cell containing p, or -1; hint is a nearby cell or -1
    virtual label locate(const point& p, const label hint) const = 0;

    //- As above, and the distance p may move staying in the cell (0 when
    //  not found); p is wrapped into the periodic box first
    virtual label locate
    (
        const point& p,
        const label hint,
        scalar& margin
    ) const;

    //- Distance from p to the nearest face plane of celli (0 if p lies
    //  beyond one: warped faces, or a cell found by tet decomposition)
    scalar insideMargin(const point& p, const label celli) const;

    const boundBox& localBox() const { return localBox_; }

    const cellFacePlanes& planes() const { return planes_; }

    const periodicBox& periodic() const { return periodic_; }

    //- Faces a walk from a known cell crosses at most (this model's walk
    //  and the walks of the void-fraction parts)
    label maxWalkSteps() const { return maxWalkSteps_; }

    virtual word description() const = 0;
};

} // End namespace Foam

#endif
