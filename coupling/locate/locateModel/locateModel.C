#include "locateModel.H"

namespace Foam
{
    defineTypeNameAndDebug(locateModel, 0);
    defineRunTimeSelectionTable(locateModel, dictionary);
}


Foam::locateModel::locateModel(const dictionary& dict, const fvMesh& mesh)
:
    mesh_(mesh),
    localBox_(mesh.points(), false)
{
    // A small margin: points on the boundary must pass the box test
    localBox_.inflate(1e-9);

    // findCell needs the tet base points, whose first construction is a
    // collective operation: build them now on every rank, so that a later
    // search on one rank alone cannot deadlock
    (void)mesh.tetBasePtIs();
}


Foam::autoPtr<Foam::locateModel> Foam::locateModel::New
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    const word modelType(dict.getOrDefault<word>("locateModel", "cachedWalk"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, "locateModel", modelType, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    autoPtr<locateModel> model(cstrIter()(dict, mesh));
    Info<< "Coupling: locateModel " << modelType << ": "
        << model->description() << nl;
    return model;
}


Foam::label Foam::locateModel::search(const point& p) const
{
    if (!localBox_.contains(p)) return -1;
    return mesh_.findCell(p);
}
