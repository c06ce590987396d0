#include "noSmoothing.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(noSmoothing, 0);
    addToRunTimeSelectionTable(smoothingModel, noSmoothing, dictionary);
}
