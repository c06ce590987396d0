#include "locateModel.H"

namespace Foam
{
    defineTypeNameAndDebug(locateModel, 0);
    defineRunTimeSelectionTable(locateModel, dictionary);
}

const Foam::label Foam::locateModel::defaultMaxWalkSteps;


Foam::locateModel::locateModel(const dictionary& dict, const fvMesh& mesh)
:
    mesh_(mesh),
    localBox_(mesh.points(), false),
    planes_(mesh),
    periodic_(mesh),
    maxWalkSteps_(dict.getOrDefault<label>("maxWalkSteps", defaultMaxWalkSteps))
{
    if (maxWalkSteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "maxWalkSteps " << maxWalkSteps_ << " must be at least 1"
            << exit(FatalIOError);
    }

    // A small margin: points on the boundary must pass the box test
    localBox_.inflate(boxTolerance);

    // findCell needs the tet base points, whose first construction is a
    // collective operation: build them now on every rank, so that a later
    // search on one rank alone cannot deadlock
    (void)mesh.tetBasePtIs();

    // Build the search tree at start-up, not inside the first coupling step
    (void)mesh.cellTree();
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
        << model->description() << nl
        << "Coupling: periodic axes: " << model->periodic().description().c_str()
        << nl;
    return model;
}


Foam::label Foam::locateModel::search(const point& p) const
{
    const point q(periodic_.wrap(p));
    if (!localBox_.contains(q)) return -1;
    return mesh_.findCell(q);
}


Foam::label Foam::locateModel::locate
(
    const point& p0,
    const label hint,
    scalar& margin
) const
{
    const point p(periodic_.wrap(p0));
    const label celli = locate(p, hint);
    margin = celli >= 0 ? insideMargin(p, celli) : 0;
    return celli;
}


Foam::scalar Foam::locateModel::insideMargin
(
    const point& p,
    const label celli
) const
{
    label plane;
    return max(-planes_.maxDistance(p, celli, plane), scalar(0));
}
