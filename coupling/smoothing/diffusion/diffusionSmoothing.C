#include "diffusionSmoothing.H"
#include "addToRunTimeSelectionTable.H"
#include "gaussLaplacianScheme.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
    defineTypeNameAndDebug(diffusionSmoothing, 0);
    addToRunTimeSelectionTable(smoothingModel, diffusionSmoothing, dictionary);
}

namespace
{
    //- Values below this share of the field's largest are round-off tails
    constexpr Foam::scalar roundOffShare = 1e-15;

    //- Default tolerance of the implicit steps' solves
    constexpr Foam::scalar defaultTolerance = 1e-10;
    constexpr Foam::label defaultMaxIter = 1000;
}


Foam::diffusionSmoothing::diffusionSmoothing
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    smoothingModel(dict, mesh),
    bandwidth_(dict.get<scalar>("bandwidth")),
    nSteps_(dict.getOrDefault<label>("steps", 4)),
    solverDict_(),
    T_(0),
    psi_
    (
        IOobject
        (
            "smoothing", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    matrix_(),
    matrixDTau_(-1),
    interfaces_(),
    warned_(false)
{
    if (!(bandwidth_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "smoothing: bandwidth " << bandwidth_
            << " must be positive (the smoothing length in particle"
            << " diameters)" << exit(FatalIOError);
    }
    if (nSteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "smoothing: steps " << nSteps_ << " must be at least 1"
            << exit(FatalIOError);
    }

    // The tolerance bounds how far sampling is from the exact adjoint of
    // depositing (the momentum error); the sum of V f is restored exactly
    solverDict_.add("solver", word("PCG"));
    solverDict_.add("preconditioner", word("DIC"));
    solverDict_.add("tolerance", defaultTolerance);
    solverDict_.add("relTol", 0.0);
    solverDict_.add("maxIter", defaultMaxIter);
    if (dict.found("solver"))
    {
        solverDict_.merge(dict.subDict("solver"));
    }
}


void Foam::diffusionSmoothing::setDiameter(const scalar d)
{
    T_ = sqr(bandwidth_*d)/4;
}


void Foam::diffusionSmoothing::buildMatrix(const scalar dTau) const
{
    // Unit diffusivity: gamma |Sf| = |Sf|
    matrix_.reset
    (
        fv::gaussLaplacianScheme<scalar, scalar>::fvmLaplacianUncorrected
        (
            mesh_.magSf(), mesh_.nonOrthDeltaCoeffs(), psi_
        ).ptr()
    );
    fvScalarMatrix& m = matrix_();
    m.negate();
    m.diag() += mesh_.V()/dTau;

    // What fvMatrix::solve adds before each solve, once for all: the
    // coupled patches' diagonal part (the others' coefficients are zero,
    // zero gradient)
    scalarField& diag = m.diag();
    forAll(m.internalCoeffs(), patchi)
    {
        const labelUList& cells = m.lduAddr().patchAddr(patchi);
        const scalarField& c = m.internalCoeffs()[patchi];
        forAll(cells, i)
        {
            diag[cells[i]] += c[i];
        }
    }
    interfaces_ = psi_.boundaryField().scalarInterfaces();
    matrixDTau_ = dTau;
}


void Foam::diffusionSmoothing::smooth(scalarField& f) const
{
    if (!(T_ > 0))
    {
        return;
    }
    const scalar dTau = T_/nSteps_;
    if (!matrix_.valid() || dTau != matrixDTau_)
    {
        buildMatrix(dTau);
    }
    const fvScalarMatrix& m = matrix_();
    const scalarField rV(mesh_.V()/dTau);

    const scalarField& V = mesh_.V();
    const scalar total = gSum(V*f);

    scalarField& x = psi_.primitiveFieldRef();
    x = f;
    scalarField source(f.size());
    for (label s = 0; s < nSteps_; ++s)
    {
        source = rV*x;
        const solverPerformance perf = lduMatrix::solver::New
        (
            psi_.name(),
            m,
            m.boundaryCoeffs(),
            m.internalCoeffs(),
            interfaces_,
            solverDict_
        )->solve(x, source);

        if (debug)
        {
            Info<< "diffusionSmoothing: step " << s << ": " << perf.nIterations()
                << " iterations, residual " << perf.initialResidual() << " -> "
                << perf.finalResidual() << endl;
        }
        if (!perf.converged() && !warned_)
        {
            WarningInFunction
                << "the smoothing solve stopped at residual "
                << perf.finalResidual() << " after " << perf.nIterations()
                << " iterations, short of its tolerance "
                << solverDict_.get<scalar>("tolerance")
                << ": sampling is the adjoint of depositing only to about"
                << " that (smoothing/solver in couplingProperties)" << endl;
            warned_ = true;
        }
    }

    // Diffusion reaches every cell: tails below round-off of the largest
    // value are dropped (denormal numbers slow every later operation)
    const scalar cut = roundOffShare*gMax(mag(x));
    forAll(x, c)
    {
        if (mag(x[c]) < cut) x[c] = 0;
    }

    // The solve keeps sum(V f) only to its tolerance (the residual's sum is
    // what it loses): the defect goes back in proportion to |f|, so that the
    // particle volume and the exchanged momentum are kept to round-off
    const scalar weight = gSum(V*mag(x));
    if (weight > 0)
    {
        x += (total - gSum(V*x))/weight*mag(x);
    }
    f = x;
}


Foam::word Foam::diffusionSmoothing::description() const
{
    return
        "implicit diffusion over the pseudo-time b^2/4, b = "
      + Foam::name(bandwidth_) + " particle diameters, in "
      + Foam::name(nSteps_) + " steps";
}
