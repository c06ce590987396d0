#include "couplingDiagnostics.H"
#include "OSspecific.H"
#include <algorithm>

const unsigned Foam::couplingDiagnostics::minPrecision;

Foam::couplingDiagnostics::couplingDiagnostics(const Time& runTime)
:
    runTime_(runTime),
    dir_
    (
        runTime.globalPath()/"postProcessing"/"coupling"
       /runTime.timeName(runTime.startTime().value())
    ),
    table_(),
    pending_(),
    hasPending_(false),
    nSteps_(0)
{
    // The folders of later start times hold steps this run redoes: a
    // run that starts at t supersedes every earlier run's rows after t
    if (Pstream::master() && isDir(dir_.path()))
    {
        const scalar t0 = runTime.startTime().value();
        for (const fileName& d : readDir(dir_.path(), fileName::DIRECTORY))
        {
            scalar t;
            if (readScalar(d, t) && t > t0 && d != dir_.name())
            {
                Info<< "Coupling: diagnostics of start time " << d
                    << " removed (this run redoes the steps after "
                    << runTime.timeName(t0) << ")" << nl;
                rmDir(dir_.path()/d);
            }
        }
    }
}


Foam::scalarList Foam::couplingDiagnostics::slowest
(
    const FixedList<scalar, stageTimers::nStages>& times
)
{
    scalarList out(times.size());
    forAll(out, i)
    {
        out[i] = times[i];
    }
    Pstream::listCombineGather(out, maxEqOp<scalar>());
    return out;
}


void Foam::couplingDiagnostics::openTable()
{
    mkDir(dir_);
    table_.reset(new OFstream(dir_/"coupling.dat"));
    OFstream& os = table_();
    // times of steps far apart from zero stay distinct
    os.precision(std::max(IOstream::defaultPrecision(), minPrecision));
    os  << "# vansDemFoam coupling diagnostics, one row per coupling step;"
        << " stage times: wall seconds of the slowest rank" << nl
        << "# time demAtoms particles misfits reused Fx Fy Fz epsMin epsMax"
        << " volumeError momentumError flooredCells clippedFraction";
    for (label s = 0; s < stageTimers::nStages; ++s)
    {
        os  << ' ' << stageTimers::key(static_cast<stageTimers::stage>(s));
    }
    os  << endl;
}


void Foam::couplingDiagnostics::setStep(const step& s)
{
    pending_ = s;
    hasPending_ = true;
}


void Foam::couplingDiagnostics::writeStep(const stageTimers& timers)
{
    if (!hasPending_)
    {
        return;
    }
    hasPending_ = false;
    ++nSteps_;
    const scalarList t(slowest(timers.last()));
    if (!Pstream::master())
    {
        return;
    }
    if (!table_.valid())
    {
        openTable();
    }
    OFstream& os = table_();
    const step& s = pending_;
    os  << s.time << ' ' << s.demAtoms << ' ' << s.particles << ' '
        << s.misfits << ' ' << s.reused << ' '
        << s.force.x() << ' ' << s.force.y() << ' ' << s.force.z() << ' '
        << s.epsMin << ' ' << s.epsMax << ' '
        << s.volumeError << ' ' << s.momentumError << ' '
        << s.flooredCells << ' ' << s.clippedFraction;
    for (const scalar seconds : t)
    {
        os  << ' ' << seconds;
    }
    // flushed per row: a killed run keeps the rows it made
    os  << endl;
}


void Foam::couplingDiagnostics::writeSummary
(
    const stageTimers& timers,
    const summary& s
)
{
    writeStep(timers);
    const scalarList slow(slowest(timers.total()));
    if (!Pstream::master())
    {
        return;
    }
    mkDir(dir_);
    OFstream os(dir_/"timing.json");
    const scalar wall = max(s.wallTime, VSMALL);
    const scalar demTime = max(timers.total(stageTimers::dem), VSMALL);
    os  << "{" << nl
        << "  \"startTime\": " << runTime_.startTime().value() << "," << nl
        << "  \"endTime\": " << runTime_.value() << "," << nl
        << "  \"ranks\": " << Pstream::nProcs() << "," << nl
        << "  \"wallTime\": " << s.wallTime << "," << nl
        << "  \"couplingSteps\": " << nSteps_ << "," << nl
        << "  \"demSteps\": " << s.demSteps << "," << nl
        << "  \"demAtoms\": " << s.demAtoms << "," << nl
        << "  \"demThroughput\": " << s.demSteps*scalar(s.demAtoms)/demTime
        << "," << nl
        << "  \"stages\": {" << nl;
    for (label i = 0; i < stageTimers::nStages; ++i)
    {
        const stageTimers::stage st = static_cast<stageTimers::stage>(i);
        os  << "    \"" << stageTimers::key(st) << "\": {\"seconds\": "
            << timers.total(st) << ", \"share\": " << timers.total(st)/wall
            << ", \"slowestRank\": " << slow[i] << "}"
            << (i + 1 < stageTimers::nStages ? "," : "") << nl;
    }
    os  << "  }," << nl
        << "  \"coupling\": {\"seconds\": " << timers.couplingTotal()
        << ", \"share\": " << timers.couplingTotal()/wall << "}";
    if (s.smoothing >= 0)
    {
        os  << "," << nl << "  \"smoothing\": {\"seconds\": " << s.smoothing
            << ", \"share\": " << s.smoothing/wall << "}";
    }
    os  << nl << "}" << endl;
}
