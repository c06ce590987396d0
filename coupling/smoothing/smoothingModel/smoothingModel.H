/*---------------------------------------------------------------------------*\
    libcoupling: smoothingModel (run-time selectable: couplingProperties
    'smoothing { model ...; }', none when the entry is absent)

    Spreads the exchanged cell fields over a length set by the particles, not
    by the cells: the particles' solid fraction (1 - eps) and the drag and
    reaction fields they deposit, and, with the same operator, the fluid
    fields they sample. The operator conserves sum(V f) and is self-adjoint
    in the volume-weighted inner product, so that what the particles gain
    the fluid still loses.
\*---------------------------------------------------------------------------*/

#ifndef smoothingModel_H
#define smoothingModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class smoothingModel
{
protected:

    const fvMesh& mesh_;

public:

    TypeName("smoothingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        smoothingModel,
        dictionary,
        (
            const dictionary& dict,
            const fvMesh& mesh
        ),
        (dict, mesh)
    );

    smoothingModel(const dictionary&, const fvMesh& mesh)
    :
        mesh_(mesh)
    {}

    virtual ~smoothingModel() = default;

    //- The model of couplingProperties' 'smoothing' sub-dictionary
    static autoPtr<smoothingModel> New
    (
        const dictionary& couplingDict,
        const fvMesh& mesh
    );

    //- Does it change any field?
    virtual bool active() const = 0;

    //- The largest particle diameter of this step (all ranks): the length
    //  the bandwidth is counted in
    virtual void setDiameter(const scalar d) = 0;

    //- Smooth a field of cell values in place (a density: sum(V f) kept);
    //  collective: every rank calls it
    virtual void smooth(scalarField& f) const = 0;

    //- Each component as a scalar field
    void smooth(vectorField& f) const;

    virtual word description() const = 0;
};

} // End namespace Foam

#endif
