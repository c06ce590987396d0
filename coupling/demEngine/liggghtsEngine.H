/*---------------------------------------------------------------------------*\
    libcoupling: liggghtsEngine

    One LIGGGHTS instance in this process, opened through LIGGGHTS's library
    interface (library.h) on a duplicate of the solver's MPI communicator.
    It defines the LIGGGHTS variables that come from the case (dt_dem,
    couple_every, rho_f, nu_f, g_mag/g_x/g_y/g_z, the mesh box mesh_xmin ...
    mesh_zmax, the processor grid procs_x/y/z, and every dem.variables entry)
    before it reads the input, so that no parameter is typed twice, and gives
    access to this rank's own atoms (the scalable owned-atoms path) and the
    writable per-atom force array of fix couple/cfd/force.

    An input that defines the variables periodicEvery (steps) and
    periodicInput (a file) gets that file read at every step that is a
    multiple of periodicEvery, followed by a set-up (run 0): LIGGGHTS has no
    fix that runs commands during a run, and atoms created between runs
    must be seen by the neighbour lists and every fix (the chute's lattice
    inflow, cases/chuteShared/inflow.lattice).
\*---------------------------------------------------------------------------*/

#ifndef liggghtsEngine_H
#define liggghtsEngine_H

#include "fvCFD.H"
#include "couplingControl.H"
#include <mpi.h>
#include <string>

namespace Foam
{

class liggghtsEngine
{
    void* lmp_;
    MPI_Comm comm_;
    fileName inputFile_;
    fileName screenFile_;
    bool firstRun_;

    //- The checkpoint this run starts from (empty: a fresh start)
    fileName restartFile_;

    //- Include periodicInput_ every this many steps (0: never)
    label periodicEvery_;
    std::string periodicInput_;
    //- The step it was last included at (-1: never)
    long lastPeriodic_;

    //- One LIGGGHTS run command of nSteps steps
    void runSteps(label nSteps);

    //- Read periodicEvery and periodicInput from the input, if it set them
    void readPeriodic(const dictionary& demDict);

    // Owned-atom arrays, valid until the next run
    int nLocal_;
    double** x_;
    double** v_;
    double* radius_;
    double* density_;
    double* rmass_;
    int* tag_;
    int* type_;
    double** force_;

    void defineVariables(const couplingControl& control, const fvMesh& mesh);

public:

    //- Where the checkpoint of a time goes (relative to the case)
    static fileName checkpointFile(const word& timeName);
    static fileName checkpointMarker(const word& timeName);

public:

    liggghtsEngine(const couplingControl& control, const fvMesh& mesh);
    ~liggghtsEngine();

    liggghtsEngine(const liggghtsEngine&) = delete;
    void operator=(const liggghtsEngine&) = delete;

    //- Pass one command to LIGGGHTS
    void command(const std::string& cmd);

    //- Advance the DEM by nSteps steps (0: set-up only)
    void run(label nSteps);

    //- Re-extract the owned-atom pointers (atoms migrate and reorder)
    void fetch();

    //- Write the DEM state of this instant as a checkpoint, atomically
    //  (a temporary file renamed when complete), then set LIGGGHTS up again
    //  so that the run goes on exactly as a run restarted from it would
    void checkpoint(const fileName& file);

    //- Did this run start from a checkpoint?
    bool restarted() const { return !restartFile_.empty(); }

    int nLocal() const { return nLocal_; }
    const double* x(int i) const { return x_[i]; }
    const double* v(int i) const { return v_[i]; }
    double radius(int i) const { return radius_[i]; }
    double density(int i) const { return density_[i]; }
    //- The mass LIGGGHTS integrates with (writable: apparent mass)
    double& rmass(int i) { return rmass_[i]; }
    int tag(int i) const { return tag_[i]; }
    int type(int i) const { return type_[i]; }
    double* force(int i) { return force_[i]; }

    //- Total number of atoms in the DEM
    label nGlobal() const;

    //- The input file (for messages)
    const fileName& inputFile() const { return inputFile_; }

    //- The DEM box: periodic along each axis ('boundary p'), its bounds
    void box
    (
        FixedList<bool, 3>& periodic,
        FixedList<scalar, 3>& lo,
        FixedList<scalar, 3>& hi
    ) const;
};

} // End namespace Foam

#endif
