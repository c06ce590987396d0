#include "meshSearchLocate.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(meshSearchLocate, 0);
    addToRunTimeSelectionTable(locateModel, meshSearchLocate, dictionary);
}
