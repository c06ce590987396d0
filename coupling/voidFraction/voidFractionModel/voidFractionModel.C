#include "voidFractionModel.H"

namespace Foam
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}


Foam::autoPtr<Foam::voidFractionModel> Foam::voidFractionModel::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const locateModel& locate
)
{
    // Default: the cheapest model that stays within 1 % on the settling
    // sphere, the Ergun bed and the fluidized bed
    const word modelType
    (
        dict.getOrDefault<word>("voidFractionModel", "divided")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, "voidFractionModel", modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    autoPtr<voidFractionModel> model(cstrIter()(dict, mesh, locate));
    Info<< "Coupling: voidFractionModel " << modelType << ": "
        << model->description() << nl;
    return model;
}
