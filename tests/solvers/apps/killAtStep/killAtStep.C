#include "killAtStep.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"

#include <csignal>
#include <unistd.h>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(killAtStep, 0);
    addToRunTimeSelectionTable(functionObject, killAtStep, dictionary);
}
}


Foam::functionObjects::killAtStep::killAtStep
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    step_(-1),
    signal_(SIGKILL)
{
    read(dict);
}


bool Foam::functionObjects::killAtStep::read(const dictionary& dict)
{
    step_ = dict.get<label>("step");
    signal_ = dict.lookupOrDefault<label>("signal", SIGKILL);
    if (step_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "step " << step_ << ": the time index to die after must be >= 1"
            << exit(FatalIOError);
    }
    return true;
}


bool Foam::functionObjects::killAtStep::execute()
{
    if (time_.timeIndex() == step_)
    {
        Info<< name() << ": signal " << signal_ << " after step " << step_ << endl;
        ::kill(::getpid(), signal_);
    }
    return true;
}


bool Foam::functionObjects::killAtStep::write()
{
    return true;
}
