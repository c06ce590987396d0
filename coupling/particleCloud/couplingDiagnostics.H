/*---------------------------------------------------------------------------*\
    libcoupling: couplingDiagnostics

    The coupling's numbers as files, beside the log's human lines, in the
    manner of OpenFOAM's function objects: a folder per start time,
    postProcessing/coupling/<startTime>/, so that a restart starts a new one;
    the rows of an earlier run past the restart's start time are left for
    the reader to drop (cfddem.diagnostics), and the folders of later start
    times are removed (their steps are redone).

      coupling.dat  one row per coupling step, written when its interval
                    ends (so that the fluid solve of the interval is in
                    it): the columns are named in the '#' header line;
                    counts and forces are global, stage times are wall
                    seconds of the slowest rank
      timing.json   where the time went, at the end of the run (also at a
                    clean stop: stopAt in controlDict)

    The master rank writes both; every rank takes part in the reductions.
\*---------------------------------------------------------------------------*/

#ifndef couplingDiagnostics_H
#define couplingDiagnostics_H

#include "OFstream.H"
#include "Time.H"
#include "stageTimers.H"

namespace Foam
{

class couplingDiagnostics
{
public:

    //- What one coupling step did (global values)
    struct step
    {
        scalar time = 0;            //!< the coupling step's time [s]
        label demAtoms = 0;         //!< atoms in the DEM
        label particles = 0;        //!< particles located in the mesh
        label misfits = 0;          //!< routed to another rank's cells
        label reused = 0;           //!< kept their cell and kernel
        vector force = Zero;        //!< force of the fluid on the particles [N]
        scalar epsMin = 1;          //!< particles' void fraction, after the floor
        scalar epsMax = 1;
        scalar volumeError = 0;     //!< |sum V_p - sum (1 - eps) V|/sum V_p
        scalar momentumError = 0;   //!< |particles' + fluid's|/|particles'|
        label flooredCells = 0;
        scalar clippedFraction = 0; //!< particle volume the floor removed
    };

    //- What the run's summary holds
    struct summary
    {
        scalar wallTime = 0;
        label demSteps = 0;
        label demAtoms = 0;
        scalar smoothing = -1;      //!< part of two stages (<0: inactive)
    };

private:

    const Time& runTime_;

    //- postProcessing/coupling/<startTime> of the case
    const fileName dir_;

    //- The table (master only, opened on the first row)
    autoPtr<OFstream> table_;

    //- Significant digits of the table at least (the case's
    //  writePrecision when larger)
    static const unsigned minPrecision = 10;

    step pending_;
    bool hasPending_;
    label nSteps_;

    //- Every stage's seconds, the slowest rank's (on the master)
    static scalarList slowest
    (
        const FixedList<scalar, stageTimers::nStages>& times
    );

    void openTable();

public:

    explicit couplingDiagnostics(const Time& runTime);

    //- Record the coupling step just made; written by writeStep
    void setStep(const step& s);

    //- Is a recorded step still to be written?
    bool pending() const { return hasPending_; }

    //- Write the recorded step with the times of its interval (collective)
    void writeStep(const stageTimers& timers);

    //- Write the last recorded step, if any, and the timing summary
    //  (collective)
    void writeSummary(const stageTimers& timers, const summary& s);

    //- Where the files go
    const fileName& path() const { return dir_; }
};

} // End namespace Foam

#endif
