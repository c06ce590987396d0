#include "liggghtsEngine.H"
#include "library.h"
#include "liggghtsInternals.H"
#include "particlePositions.H"
#include "library_cfd_coupling.h"
#include <cstdlib>
#include <fstream>
#include <deque>

namespace
{
    // Relative difference of LIGGGHTS's time step from dem.timeStep taken
    // for round-off of the printed value
    constexpr double timeStepTolerance = 1e-12;

    // LIGGGHTS reports an input error by MPI_Finalize + exit(1): the only
    // trace is in its screen file. An exit handler prints that file's tail.
    bool insideDem = false;
    std::string screenFileName;
    //- The dem.variables given as words, named when LIGGGHTS stops
    std::string wordVariables;

    void reportDemExit()
    {
        if (!insideDem) return;
        std::ifstream in(screenFileName);
        std::deque<std::string> tail;
        std::string line;
        while (std::getline(in, line))
        {
            // a file cut off mid-write may end in garbage: keep it printable
            for (char& ch : line)
            {
                if (static_cast<unsigned char>(ch) < 32 || static_cast<unsigned char>(ch) > 126)
                {
                    ch = '?';
                }
            }
            tail.push_back(line);
            if (tail.size() > 15) tail.pop_front();
        }
        std::fprintf
        (
            stderr,
            "\n--> FOAM FATAL ERROR: LIGGGHTS stopped the run. Last lines of %s:\n",
            screenFileName.c_str()
        );
        bool stiffness = false;
        for (const auto& l : tail)
        {
            std::fprintf(stderr, "    %s\n", l.c_str());
            stiffness = stiffness
             || l.find("soft_particles") != std::string::npos
             || l.find("hard_particles") != std::string::npos;
        }
        if (stiffness)
        {
            std::fprintf
            (
                stderr,
                "    A Young's modulus outside LIGGGHTS' range [5e6, 1e9] Pa: libcoupling"
                " gives 'soft_particles yes' / 'hard_particles yes' itself for a"
                " value in constant/couplingProperties dem/variables whose key starts"
                " with youngsModulus; a value typed in the LIGGGHTS input is not seen:"
                " move it there.\n"
            );
        }
        if (!wordVariables.empty())
        {
            std::fprintf
            (
                stderr,
                "    dem/variables given as words (constant/couplingProperties): %s\n",
                wordVariables.c_str()
            );
        }
        std::fflush(stderr);
    }
}


Foam::liggghtsEngine::liggghtsEngine
(
    const couplingControl& control,
    const fvMesh& mesh
)
:
    lmp_(nullptr),
    comm_(MPI_COMM_NULL),
    inputFile_(control.demDict().get<fileName>("input")),
    screenFile_(control.demDict().getOrDefault<fileName>("screen", "log.liggghts")),
    firstRun_(true),
    restartFile_(),
    periodicEvery_(0),
    periodicInput_(),
    lastPeriodic_(-1),
    nLocal_(0),
    x_(nullptr), v_(nullptr), radius_(nullptr), density_(nullptr), rmass_(nullptr),
    tag_(nullptr), type_(nullptr), force_(nullptr)
{
    const Time& runTime = mesh.time();
    // $VARIABLES allowed (an input shared by scenes lives outside the case)
    inputFile_.expand();
    const fileName input =
        inputFile_.isAbsolute() ? inputFile_ : runTime.globalPath()/inputFile_;

    // A run that starts from a written time continues from its checkpoint;
    // a written time without a complete one was cut off while writing
    if (runTime.value() > 0)
    {
        const word t(runTime.timeName());
        if (!isFile(runTime.globalPath()/checkpointMarker(t)))
        {
            FatalErrorInFunction
                << "time " << t << " has no complete DEM checkpoint ("
                << checkpointMarker(t) << " is missing): the run that wrote it"
                << " was stopped while writing, or it was not written by"
                << " vansDemFoam." << nl << "    Restart from the last complete"
                << " checkpoint with 'Allrun -restart' (it sets startTime), or"
                << " start from 0." << exit(FatalError);
        }
        restartFile_ = checkpointFile(t);
    }
    if (!isFile(input))
    {
        FatalIOErrorInFunction(control.demDict())
            << "input: LIGGGHTS input file " << input << " not found"
            << exit(FatalIOError);
    }

    // A serial OpenFOAM run never initialises MPI: LIGGGHTS needs it
    if (!Pstream::parRun())
    {
        UPstream::initNull();
    }
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);

    screenFileName = screenFile_;

    std::string a0("liggghts"), a1("-screen"), a2(screenFile_),
        a3("-log"), a4(screenFile_ + ".full");
    char* args[] = {&a0[0], &a1[0], &a2[0], &a3[0], &a4[0]};

    insideDem = true;
    lammps_open(5, args, comm_, &lmp_);
    // Registered after MPI and LIGGGHTS are up, so that it runs before
    // their own exit handlers
    std::atexit(reportDemExit);
    insideDem = false;
    defineVariables(control, mesh);

    // Particles from a file (dem.positionsFile), added after the input
    autoPtr<particlePositions> positions;
    if (control.demDict().found("positionsFile") && !restarted())
    {
        positions.reset(new particlePositions(control.demDict(), runTime, mesh.bounds()));
    }
    // the input creates its own particles only without a file
    command("variable nPositions equal " + std::to_string(positions ? positions->size() : 0));
    Info<< "DEM: reading LIGGGHTS input " << inputFile_
        << " (screen output in " << screenFile_ << ")" << endl;
    insideDem = true;
    lammps_file(lmp_, const_cast<char*>(input.c_str()));
    insideDem = false;

    if (!liggghtsInternals::boxExists(lmp_))
    {
        FatalIOErrorInFunction(control.demDict())
            << "input: the LIGGGHTS input " << inputFile_ << " creates no"
            << " simulation box (create_box, or read_restart ${restartFile}"
            << " on a restart): is it empty?" << exit(FatalIOError);
    }
    if (positions)
    {
        const label before = nGlobal();
        const fileName data(runTime.globalPath()/"dem/out/positions.data");
        positions->writeData(data, liggghts_get_maxtag(lmp_) + 1);
        command("read_data " + data + " add");
        if (nGlobal() - before != positions->size())
        {
            FatalIOErrorInFunction(control.demDict())
                << "positionsFile " << positions->file() << ": LIGGGHTS added "
                << nGlobal() - before << " of its " << positions->size()
                << " particles (" << data << ")" << exit(FatalIOError);
        }
        Info<< "DEM: " << positions->size() << " particles from "
            << positions->file() << endl;
        if (before > 0)
        {
            // wall particles, say; or an input that ignores nPositions
            Info<< "DEM: and " << before << " the input created itself" << endl;
        }
    }
    readPeriodic(control.demDict());

    // One source for the time step: the input must use ${dt_dem}
    const double dt = *static_cast<double*>(lammps_extract_global(lmp_, const_cast<char*>("dt")));
    if (mag(dt - control.demTimeStep()) > timeStepTolerance*control.demTimeStep())
    {
        FatalIOErrorInFunction(control.demDict())
            << "timeStep " << control.demTimeStep() << " differs from the"
            << " LIGGGHTS time step " << dt << " set in " << inputFile_
            << " (write 'timestep ${dt_dem}' there)" << exit(FatalIOError);
    }

    // The coupling fixes are libcoupling's: couple_every comes from the
    // coupling interval, so the two sides cannot disagree
    if (control.dry())
    {
        // DEM alone: exactly the LIGGGHTS run of the input, nothing added
        run(0);
        return;
    }
    if
    (
        liggghtsInternals::nFixesOfStyle(lmp_, "couple/cfd")
      + liggghtsInternals::nFixesOfStyle(lmp_, "couple/cfd/force")
      + liggghtsInternals::nFixesOfStyle(lmp_, "couple/cfd/force/implicit") > 0
    )
    {
        FatalIOErrorInFunction(control.demDict())
            << "the LIGGGHTS input " << inputFile_ << " defines a couple/cfd"
            << " fix itself: remove it; libcoupling adds 'couple/cfd"
            << " couple_every " << control.demStepsPerCoupling()
            << " mpi' and 'couple/cfd/force'" << exit(FatalIOError);
    }
    command
    (
        "fix cfdCoupling all couple/cfd couple_every "
      + std::to_string(control.demStepsPerCoupling()) + " mpi"
    );
    command("fix cfdForce all couple/cfd/force");

    // LIGGGHTS needs one run before its coupling arrays exist
    run(0);
    if (!force_)
    {
        FatalIOErrorInFunction(control.demDict())
            << "LIGGGHTS created no per-atom array 'dragforce' for"
            << " fix couple/cfd/force (input " << inputFile_ << ")"
            << exit(FatalIOError);
    }
}


Foam::liggghtsEngine::~liggghtsEngine()
{
    if (lmp_)
    {
        lammps_close(lmp_);
        lmp_ = nullptr;
    }
    if (comm_ != MPI_COMM_NULL)
    {
        MPI_Comm_free(&comm_);
    }
}


void Foam::liggghtsEngine::defineVariables
(
    const couplingControl& control,
    const fvMesh& mesh
)
{
    const Time& runTime = mesh.time();
    auto define = [this](const word& name, const scalar value)
    {
        OStringStream os;
        os.precision(17);
        os << "variable " << name << " equal " << value;
        command(os.str());
    };

    define("dt_dem", control.demTimeStep());
    // the input's own folder, for the files it includes (an input shared by
    // scenes lives outside the case)
    {
        fileName input(inputFile_);
        input.expand();
        if (!input.isAbsolute()) input = runTime.globalPath()/input;
        command("variable inputDir string \"" + std::string(input.path()) + "\"");
    }
    define("couple_every", control.demStepsPerCoupling());

    // Restart: the input reads the checkpoint instead of creating the box
    // and its particles ('if "${restart} == 1" then "read_restart ${restartFile}"')
    define("restart", restarted() ? 1 : 0);
    command
    (
        "variable restartFile string "
      + (restarted() ? std::string(restartFile_) : std::string("none"))
    );
    define("rho_f", control.rhoFluid());
    define("nu_f", control.nuFluid());

    const vector& g = control.g().value();
    const scalar gMag = mag(g);
    const vector gDir = gMag > 0 ? g/gMag : vector(0, 0, -1);
    define("g_mag", gMag);
    define("g_x", gDir.x());
    define("g_y", gDir.y());
    define("g_z", gDir.z());

    // The fluid mesh's box: the DEM domain and walls are built from it
    const boundBox& bb = mesh.bounds();
    define("mesh_xmin", bb.min().x());
    define("mesh_ymin", bb.min().y());
    define("mesh_zmin", bb.min().z());
    define("mesh_xmax", bb.max().x());
    define("mesh_ymax", bb.max().y());
    define("mesh_zmax", bb.max().z());

    // The processor grid of a simple/hierarchical decomposition, so that
    // 'processors ${procs_x} ${procs_y} ${procs_z}' cuts where OpenFOAM cuts
    Vector<label> grid(1, 1, 1);
    bool known = !Pstream::parRun();
    if (Pstream::parRun())
    {
        IOdictionary decomp
        (
            IOobject
            (
                "decomposeParDict", runTime.system(), runTime,
                IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
            )
        );
        const word method(decomp.getOrDefault<word>("method", "none"));
        const dictionary* coeffs = decomp.findDict("coeffs");
        if (!coeffs) coeffs = decomp.findDict(method + "Coeffs");
        if ((method == "simple" || method == "hierarchical") && coeffs)
        {
            grid = coeffs->get<Vector<label>>("n");
            known = (grid.x()*grid.y()*grid.z() == Pstream::nProcs());
        }
    }
    for (direction c = 0; c < 3; ++c)
    {
        command
        (
            "variable procs_" + word(vector::componentNames[c]) + " string "
          + (known ? Foam::name(grid[c]) : word("*"))
        );
    }

    // Scene parameters shared with the DEM input (particle size, density...)
    const dictionary* varsPtr = control.demDict().findDict("variables");
    if (varsPtr)
    {
        scalar eMin = GREAT, eMax = -GREAT;
        for (const entry& e : *varsPtr)
        {
            const word& key = e.keyword();
            const ITstream* is = e.isStream() ? &e.stream() : nullptr;
            if (is && is->size() == 1 && (*is)[0].isNumber())
            {
                const scalar value = (*is)[0].number();
                define(key, value);
                if (key.compare(0, 13, "youngsModulus") == 0)
                {
                    eMin = min(eMin, value);
                    eMax = max(eMax, value);
                }
                continue;
            }
            // a word or a quoted string: a LIGGGHTS string variable (a file name)
            if (is && is->size() == 1 && (*is)[0].isStringType())
            {
                const std::string value =
                    (*is)[0].isWord() ? std::string((*is)[0].wordToken())
                                      : std::string((*is)[0].stringToken());
                if (!value.empty() && value.find_first_of("\"\n\r") == std::string::npos)
                {
                    command("variable " + key + " string \"" + value + "\"");
                    wordVariables += (wordVariables.empty() ? "" : ", ") + key + " = " + value;
                    continue;
                }
            }
            FatalIOErrorInFunction(*varsPtr)
                << "dem/variables/" << key << ": a LIGGGHTS variable is one number,"
                << " or one word or quoted string without '\"' (a file name; quote"
                << " one with '/': \"dir/file\"), not "
                << (is ? (Foam::name(is->size()) + " tokens").c_str() : "a dictionary")
                << exit(FatalIOError);
        }
        // LIGGGHTS refuses a modulus outside [5e6, 1e9] Pa unless told
        if (eMin < 5e6)
        {
            Info<< "DEM: soft_particles yes (dem/variables youngsModulus " << eMin
                << " < 5e6 Pa)" << endl;
            command("soft_particles yes");
        }
        if (eMax > 1e9)
        {
            Info<< "DEM: hard_particles yes (dem/variables youngsModulus " << eMax
                << " > 1e9 Pa)" << endl;
            command("hard_particles yes");
        }
    }
}


void Foam::liggghtsEngine::command(const std::string& cmd)
{
    insideDem = true;
    lammps_command(lmp_, const_cast<char*>(cmd.c_str()));
    insideDem = false;
}


void Foam::liggghtsEngine::runSteps(const label nSteps)
{
    // The first run needs LIGGGHTS's set-up; later ones skip it (nothing
    // is changed between runs but the force array and what the periodic
    // input does, which sets up again itself)
    OStringStream os;
    os << "run " << nSteps;
    if (!firstRun_) os << " pre no post no";
    command(os.str());
    firstRun_ = false;
}


void Foam::liggghtsEngine::run(const label nSteps)
{
    label left = nSteps;
    do
    {
        label chunk = left;
        if (periodicEvery_ > 0 && left > 0)
        {
            const long step = liggghtsInternals::timestep(lmp_);
            if (step % periodicEvery_ == 0 && step != lastPeriodic_)
            {
                // read as a file (an 'include' command from the library
                // only queues it), so that its jumps and loops work
                insideDem = true;
                lammps_file(lmp_, const_cast<char*>(periodicInput_.c_str()));
                insideDem = false;
                command("run 0 post no");
                firstRun_ = false;
                lastPeriodic_ = step;
            }
            chunk = min(left, label(periodicEvery_ - step % periodicEvery_));
        }
        runSteps(chunk);
        left -= chunk;
    } while (left > 0);
    fetch();
}


void Foam::liggghtsEngine::readPeriodic(const dictionary& demDict)
{
    const std::string every = liggghtsInternals::variable(lmp_, "periodicEvery");
    if (every.empty()) return;
    const double n = std::atof(every.c_str());
    periodicInput_ = liggghtsInternals::variable(lmp_, "periodicInput");
    if (n < 1 || n != std::floor(n) || periodicInput_.empty())
    {
        FatalIOErrorInFunction(demDict)
            << "the LIGGGHTS input " << inputFile_ << " sets periodicEvery "
            << every << ": it must be a whole number of steps >= 1, with"
            << " periodicInput the file to include (it is '" << periodicInput_
            << "')" << exit(FatalIOError);
    }
    if (!isFile(periodicInput_))
    {
        FatalIOErrorInFunction(demDict)
            << "the LIGGGHTS input " << inputFile_ << " sets periodicInput "
            << periodicInput_ << ", which does not exist" << exit(FatalIOError);
    }
    periodicEvery_ = label(n);
    Info<< "DEM: including " << periodicInput_ << " every " << periodicEvery_
        << " steps" << endl;
}


void Foam::liggghtsEngine::fetch()
{
    auto atom = [this](const char* name)
    {
        return lammps_extract_atom(lmp_, const_cast<char*>(name));
    };
    nLocal_ = *static_cast<int*>(lammps_extract_global(lmp_, const_cast<char*>("nlocal")));
    x_ = static_cast<double**>(atom("x"));
    v_ = static_cast<double**>(atom("v"));
    radius_ = static_cast<double*>(atom("radius"));
    density_ = static_cast<double*>(atom("density"));
    rmass_ = static_cast<double*>(atom("rmass"));
    tag_ = static_cast<int*>(atom("id"));
    type_ = static_cast<int*>(atom("type"));
    force_ = static_cast<double**>
    (
        lammps_extract_fix(lmp_, const_cast<char*>("dragforce"), 1, 2, 0, 0)
    );
}


Foam::fileName Foam::liggghtsEngine::checkpointFile(const word& timeName)
{
    return fileName("dem/restart")/(timeName + ".restart");
}


Foam::fileName Foam::liggghtsEngine::checkpointMarker(const word& timeName)
{
    return fileName("dem/restart")/(timeName + ".complete");
}


void Foam::liggghtsEngine::checkpoint(const fileName& file)
{
    if (Pstream::master())
    {
        mkDir(file.path());
    }
    const fileName tmp(file + ".writing");
    command("write_restart " + tmp);
    if (Pstream::master())
    {
        Foam::mv(tmp, file);
    }
    // The same set-up a restarted run does first (neighbour lists built
    // afresh): continued and restarted runs stay identical
    command("run 0 post no");
    fetch();
}


Foam::label Foam::liggghtsEngine::nGlobal() const
{
    return lammps_get_natoms(lmp_);
}


void Foam::liggghtsEngine::box
(
    FixedList<bool, 3>& periodic,
    FixedList<scalar, 3>& lo,
    FixedList<scalar, 3>& hi
) const
{
    bool p[3];
    double l[3], h[3];
    liggghtsInternals::periodicBox(lmp_, p, l, h);
    for (direction d = 0; d < 3; ++d)
    {
        periodic[d] = p[d];
        lo[d] = l[d];
        hi[d] = h[d];
    }
}
