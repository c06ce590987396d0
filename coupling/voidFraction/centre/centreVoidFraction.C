#include "centreVoidFraction.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(centreVoidFraction, 0);
    addToRunTimeSelectionTable
    (
        voidFractionModel, centreVoidFraction, dictionary
    );
}
