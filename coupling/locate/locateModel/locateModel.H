/*---------------------------------------------------------------------------*\
    libcoupling: locateModel (run-time selectable: couplingProperties
    'locateModel')

    Finds the cell of this processor's mesh that contains a point, or -1.
    A hint (the particle's previous cell) lets a model start near the answer.
\*---------------------------------------------------------------------------*/

#ifndef locateModel_H
#define locateModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "boundBox.H"

namespace Foam
{

class locateModel
{
protected:

    const fvMesh& mesh_;

    //- This processor's own box (mesh.bounds() is global in parallel)
    boundBox localBox_;

    //- Octree search in the local mesh, after a cheap box test
    label search(const point& p) const;

public:

    TypeName("locateModel");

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

    const boundBox& localBox() const { return localBox_; }

    virtual word description() const = 0;
};

} // End namespace Foam

#endif
