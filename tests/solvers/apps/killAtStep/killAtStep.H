/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::killAtStep

Description
    Fault injection for the restart tests: the process sends itself a signal
    (SIGKILL by default) once the run has completed a given time step, so that
    a test cuts a run at a chosen, reproducible step instead of racing a
    polling loop. On several ranks every rank kills itself at that step.

    \verbatim
    functions
    {
        kill
        {
            type    killAtStep;
            libs    ("libkillAtStep.so");
            step    57;          // the time index after which the run dies
            signal  9;           // optional, SIGKILL
        }
    }
    \endverbatim

SourceFiles
    killAtStep.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_killAtStep_H
#define functionObjects_killAtStep_H

#include "timeFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

class killAtStep
:
    public timeFunctionObject
{
    label step_;
    int signal_;

public:

    TypeName("killAtStep");

    killAtStep(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~killAtStep() = default;

    virtual bool read(const dictionary& dict);

    //- Called at the start of the step after timeIndex: kills the process
    //  when the step that just completed is the chosen one
    virtual bool execute();

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
