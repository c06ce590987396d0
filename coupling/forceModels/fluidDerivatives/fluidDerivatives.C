#include "fluidDerivatives.H"
#include "particleSample.H"
#include "calculatedFvPatchFields.H"
#include "OStringStream.H"

namespace
{
    //- A scheme entry as one line ("Gauss linear corrected")
    Foam::string schemeText(const Foam::ITstream& is)
    {
        Foam::OStringStream os;
        forAll(is, i)
        {
            if (i) os << ' ';
            os << is[i];
        }
        return os.str();
    }
}


Foam::fluidDerivatives::fluidDerivatives(const fvMesh& mesh)
:
    mesh_(mesh),
    decided_(false),
    fused_(false),
    correctLaplacian_(true),
    reason_()
{}


void Foam::fluidDerivatives::decide
(
    const volVectorField& U,
    const volScalarField& p,
    const unsigned needs
)
{
    decided_ = true;
    fused_ = false;
    if (mesh_.moving())
    {
        reason_ = "a moving mesh";
        return;
    }
    auto mismatch = [&](const string& what, const string& got, const string& want)
    {
        reason_ = what + " is '" + got + "', not " + want;
        return true;
    };
    const string gaussLinear("Gauss linear");
    if (needs & sampleGradP)
    {
        const word name("grad(" + p.name() + ')');
        const string s = schemeText(mesh_.gradScheme(name));
        if (s != gaussLinear && mismatch(name, s, gaussLinear)) return;
    }
    if (needs & (sampleDivTau | sampleDUDt))
    {
        // The laplacian's non-orthogonal correction uses grad(U) too
        const word name("grad(" + U.name() + ')');
        const string s = schemeText(mesh_.gradScheme(name));
        if (s != gaussLinear && mismatch(name, s, gaussLinear)) return;
    }
    if (needs & sampleDivTau)
    {
        const word name("laplacian(nu," + U.name() + ')');
        const string s = schemeText(mesh_.laplacianScheme(name));
        if (s == "Gauss linear corrected") correctLaplacian_ = true;
        else if (s == "Gauss linear uncorrected") correctLaplacian_ = false;
        else
        {
            mismatch(name, s, "Gauss linear corrected or uncorrected");
            return;
        }
    }
    if (needs & sampleDUDt)
    {
        const word name("ddt(" + U.name() + ')');
        const string s = schemeText(mesh_.ddtScheme(name));
        if (s != "Euler" && mismatch(name, s, "Euler")) return;
    }
    fused_ = true;
    reason_.clear();
}


template<class Type>
void Foam::fluidDerivatives::gaussLinearGrad
(
    const GeometricField<Type, fvPatchField, volMesh>& vf,
    Field<typename outerProduct<vector, Type>::type>& grad
) const
{
    // fv::gaussGrad::gradf on linear face values, term for term
    typedef typename outerProduct<vector, Type>::type GradType;
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const vectorField& Sf = mesh_.Sf();
    const scalarField& w = mesh_.weights();

    grad.setSize(mesh_.nCells());
    grad = Zero;
    forAll(own, f)
    {
        const Type vfF = w[f]*(vf[own[f]] - vf[nei[f]]) + vf[nei[f]];
        const GradType g = Sf[f]*vfF;
        grad[own[f]] += g;
        grad[nei[f]] -= g;
    }
    forAll(mesh_.boundary(), pi)
    {
        const fvPatchField<Type>& pvf = vf.boundaryField()[pi];
        const labelUList& fc = mesh_.boundary()[pi].faceCells();
        const vectorField& pSf = mesh_.Sf().boundaryField()[pi];
        if (pvf.coupled())
        {
            const scalarField& pw = mesh_.weights().boundaryField()[pi];
            const Field<Type> pif(pvf.patchInternalField());
            const Field<Type> pnf(pvf.patchNeighbourField());
            forAll(fc, i)
            {
                grad[fc[i]] += pSf[i]*(pw[i]*pif[i] + (1.0 - pw[i])*pnf[i]);
            }
        }
        else
        {
            forAll(fc, i)
            {
                grad[fc[i]] += pSf[i]*pvf[i];
            }
        }
    }
    grad /= mesh_.V();
}


void Foam::fluidDerivatives::fusedLaplacian
(
    const volVectorField& U,
    const scalar nu
)
{
    // fv::gaussLaplacianScheme: div(nu snGrad(U) |Sf|), snGrad corrected by
    // nonOrthCorrectionVectors & linear(grad(U)) (v1912 corrects always)
    const bool correct = correctLaplacian_;
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& dc = mesh_.nonOrthDeltaCoeffs();
    const surfaceScalarField& magSf = mesh_.magSf();
    const surfaceScalarField& w = mesh_.weights();

    divTau_.setSize(mesh_.nCells());
    divTau_ = Zero;
    if (correct)
    {
        const surfaceVectorField& cv = mesh_.nonOrthCorrectionVectors();
        const tensorField& G = gradU_().primitiveField();
        forAll(own, f)
        {
            const label P = own[f], N = nei[f];
            vector sn = dc[f]*(U[N] - U[P]);
            sn += cv[f] & (w[f]*(G[P] - G[N]) + G[N]);
            const vector flux = nu*sn*magSf[f];
            divTau_[P] += flux;
            divTau_[N] -= flux;
        }
    }
    else
    {
        forAll(own, f)
        {
            const label P = own[f], N = nei[f];
            const vector flux = nu*(dc[f]*(U[N] - U[P]))*magSf[f];
            divTau_[P] += flux;
            divTau_[N] -= flux;
        }
    }
    forAll(mesh_.boundary(), pi)
    {
        const fvPatchVectorField& pU = U.boundaryField()[pi];
        const labelUList& fc = mesh_.boundary()[pi].faceCells();
        const scalarField& pMagSf = magSf.boundaryField()[pi];
        vectorField sn
        (
            pU.coupled() ? pU.snGrad(dc.boundaryField()[pi]) : pU.snGrad()
        );
        if (correct && pU.coupled())
        {
            // Correction vectors are zero on the other patches
            const fvPatchTensorField& pG = gradU_().boundaryField()[pi];
            const scalarField& pw = w.boundaryField()[pi];
            const tensorField pif(pG.patchInternalField());
            const tensorField pnf(pG.patchNeighbourField());
            const vectorField& pcv = mesh_.nonOrthCorrectionVectors().boundaryField()[pi];
            forAll(sn, i)
            {
                sn[i] += pcv[i] & (pw[i]*pif[i] + (1.0 - pw[i])*pnf[i]);
            }
        }
        forAll(fc, i)
        {
            divTau_[fc[i]] += nu*sn[i]*pMagSf[i];
        }
    }
    divTau_ /= mesh_.V();
}


void Foam::fluidDerivatives::update
(
    const volVectorField& U,
    const volScalarField& p,
    const scalar nu,
    const unsigned needs
)
{
    if (!decided_)
    {
        decide(U, p, needs);
        Info<< "Coupling: fluid derivatives for the force models: "
            << description().c_str() << endl;
    }

    if (!fused_)
    {
        const dimensionedScalar nuD("nu", dimViscosity, nu);
        if (needs & sampleGradP) gradP_ = fvc::grad(p)().primitiveField();
        if (needs & sampleDivTau) divTau_ = fvc::laplacian(nuD, U)().primitiveField();
        if (needs & sampleDUDt)
        {
            DUDt_ = (fvc::ddt(U) + (U & fvc::grad(U)))().primitiveField();
        }
        return;
    }

    if (needs & sampleGradP) gaussLinearGrad(p, gradP_);

    const bool needGradU =
        (needs & sampleDUDt)
     || ((needs & sampleDivTau) && correctLaplacian_);
    if (needGradU)
    {
        if (!gradU_.valid())
        {
            gradU_.reset
            (
                new volTensorField
                (
                    IOobject
                    (
                        "fluidDerivatives:grad(" + U.name() + ')',
                        mesh_.time().timeName(),
                        mesh_,
                        IOobject::NO_READ,
                        IOobject::NO_WRITE,
                        false
                    ),
                    mesh_,
                    dimensionedTensor(U.dimensions()/dimLength, Zero),
                    calculatedFvPatchTensorField::typeName
                )
            );
        }
        gaussLinearGrad(U, gradU_->primitiveFieldRef());
        if ((needs & sampleDivTau) && correctLaplacian_)
        {
            // processor and cyclic values, for the correction on those
            // faces (DU/Dt reads the cells only: no swap for it alone)
            gradU_->correctBoundaryConditions();
        }
    }

    if (needs & sampleDivTau) fusedLaplacian(U, nu);

    if (needs & sampleDUDt)
    {
        // fv::EulerDdtScheme::fvcDdt + (U & grad(U))
        const scalar rDeltaT = 1.0/mesh_.time().deltaTValue();
        const vectorField& U0 = U.oldTime().primitiveField();
        const tensorField& G = gradU_().primitiveField();
        DUDt_.setSize(mesh_.nCells());
        forAll(DUDt_, c)
        {
            DUDt_[c] = rDeltaT*(U[c] - U0[c]) + (U[c] & G[c]);
        }
    }
}


Foam::string Foam::fluidDerivatives::description() const
{
    if (!decided_) return "not computed yet";
    if (fused_)
    {
        return "fused face passes (OpenFOAM's Gauss linear, Gauss linear "
            + string(correctLaplacian_ ? "corrected" : "uncorrected")
            + " and Euler)";
    }
    return "OpenFOAM's fvc operators (" + reason_ + ")";
}
