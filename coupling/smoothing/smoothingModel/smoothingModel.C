#include "smoothingModel.H"

namespace Foam
{
    defineTypeNameAndDebug(smoothingModel, 0);
    defineRunTimeSelectionTable(smoothingModel, dictionary);
}


Foam::autoPtr<Foam::smoothingModel> Foam::smoothingModel::New
(
    const dictionary& couplingDict,
    const fvMesh& mesh
)
{
    // Default: none, the kernels of the void-fraction model alone
    dictionary noneDict;
    noneDict.add("model", word("none"));
    const entry* ePtr = couplingDict.findEntry("smoothing", keyType::LITERAL);
    if (ePtr && !ePtr->isDict())
    {
        FatalIOErrorInFunction(couplingDict)
            << "smoothing must be a dictionary, e.g."
            << " smoothing { model diffusion; bandwidth 3; }"
            << exit(FatalIOError);
    }
    const dictionary& dict = ePtr ? ePtr->dict() : noneDict;
    const word modelType(dict.get<word>("model"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, "smoothing model", modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    autoPtr<smoothingModel> model(cstrIter()(dict, mesh));
    Info<< "Coupling: smoothing " << modelType << ": "
        << model->description() << nl;
    return model;
}


void Foam::smoothingModel::smooth(vectorField& f) const
{
    scalarField c(f.size());
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        c = f.component(d);
        smooth(c);
        f.replace(d, c);
    }
}
