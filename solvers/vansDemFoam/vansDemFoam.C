/*---------------------------------------------------------------------------*\
Application
    vansDemFoam

Description
    Unresolved CFD-DEM: the volume-averaged incompressible Navier-Stokes
    equations (PIMPLE) of a liquid carrying particles, coupled in the same
    process and MPI job to LIGGGHTS through libcoupling.

    The coupling mode of constant/couplingProperties selects what runs:
      coupled          two-way: DEM and fluid advance together
      frozenParticles  particles fixed in place, fluid solved (fixed beds)
      prescribedFluid  the fluid fields of the start time are given and kept;
                       particles feel them (one-way, no fluid solve)
    Formulation A (-eps grad p on the fluid, -V grad p on particles) or B
    (-grad p on the fluid only, buoyancy on particles).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "particleCloud.H"
#include "clockTime.H"
#include "progressMeter.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Volume-averaged incompressible PIMPLE solver coupled to LIGGGHTS"
    );

    #include "postProcess.H"
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    pimpleControl pimple(mesh);

    #include "createFields.H"

    particleCloud cloud(mesh, coupling);

    const scalar tStart = runTime.startTime().value();
    const scalar tEnd = runTime.endTime().value();
    clockTime wallClock;
    progressMeter progress(tStart, tEnd);

    // C_a of an addedMass model (its lower bound for Zuber), for the
    // particle response time of couplingChecks.H
    scalar addedMassCa = 0;
    for (const entry& e : coupling.subDict("forceModels"))
    {
        if (e.isDict() && e.dict().getOrDefault<word>("type", "") == "addedMass")
        {
            addedMassCa = e.dict().getOrDefault<scalar>("Ca", 0.5);
        }
    }
    bool responseTimeWarned = false;
    scalar lastProgress = -GREAT;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl;

        if (coupling.couplingStep(runTime))
        {
            cloud.evolve(voidfraction, U, p, Ksl, KslUs, fExplicit);
            clockTime checksClock;
            cloud.report();
            #include "couplingChecks.H"
            cloud.timers().add(stageTimers::checks, checksClock.elapsedTime());
        }
        {
            clockTime checksClock;
            #include "fluidVoidFraction.H"
            cloud.timers().add(stageTimers::checks, checksClock.elapsedTime());
        }

        if (coupling.solveFluid())
        {
            clockTime fluidClock;
            #include "CourantNo.H"
            while (pimple.loop())
            {
                #include "UEqn.H"

                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
            }
            cloud.timers().add(stageTimers::fluid, fluidClock.elapsedTime());
        }

        runTime.write();
        if (runTime.writeTime())
        {
            cloud.checkpoint();
        }

        // Progress (read by cfddem.progress for the terminal): simulated
        // time, share done, particles, wall time and time left, h:mm:ss
        const scalar done = (runTime.value() - tStart)/max(tEnd - tStart, VSMALL);
        const scalar elapsed = wallClock.elapsedTime();
        if (elapsed - lastProgress < 5 && !runTime.writeTime() && runTime.run())
        {
            continue;
        }
        lastProgress = elapsed;
        const scalar left = progress.secondsLeft(elapsed, runTime.value());
        Info<< "Progress: t = " << runTime.value() << " s, "
            << label(100*done + 1e-6) << " % done, particles " << cloud.engine().nGlobal()
            << ", elapsed " << progressMeter::hms(elapsed)
            << ", ETA " << progressMeter::hms(left)
            << nl << endl;
    }

    cloud.summary(wallClock.elapsedTime());
    Info<< "End\n" << endl;
    return 0;
}
