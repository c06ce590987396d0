#include "forceModel.H"

namespace Foam
{
    defineTypeNameAndDebug(forceModel, 0);
    defineRunTimeSelectionTable(forceModel, dictionary);
}


Foam::autoPtr<Foam::forceModel> Foam::forceModel::New
(
    const word& name,
    const dictionary& dict,
    const couplingControl& control,
    const vector& g
)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, "type", modelType, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    autoPtr<forceModel> model(cstrIter()(name, dict, control, g));
    Info<< "Coupling: force " << name << " (" << modelType << "): "
        << model->description() << nl;
    return model;
}
