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
#include "responseTimeCheck.H"
#include "fluidVoidFraction.H"
#include "progressMeter.H"
#include "meanPressureGradient.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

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
    #include "createCoupling.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl;

        #include "couple.H"

        if (coupling.solveFluid())
        {
            stageTimers::scope fluidSolve(cloud.timers(), stageTimers::fluid);

            #include "CourantNo.H"

            // --- Pressure-velocity PIMPLE corrector loop
            while (pimple.loop())
            {
                #include "UEqn.H"

                // --- Pressure corrector loop
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
            }
        }

        // The end time is always written: write times count from the start time,
        // so a run continued from a checkpoint between them (a stop on request, a
        // job's time limit) would otherwise end without writing its final state
        const bool lastStep =
            runTime.value() > runTime.endTime().value() - 0.5*runTime.deltaTValue();
        if (lastStep && !runTime.writeTime())
        {
            runTime.writeNow();
        }
        else
        {
            runTime.write();
        }
        cloud.write();

        progress.write(cloud.engine().nGlobal());
    }

    cloud.summary(progress.elapsed());

    Info<< "End\n" << endl;

    return 0;
}
