#include "fluidDerivatives.H"
#include "particleSample.H"


Foam::fluidDerivatives::fluidDerivatives(const fvMesh& mesh)
:
    reported_(false),
    gradP_(mesh.nCells(), Zero),
    divTau_(mesh.nCells(), Zero),
    DUDt_(mesh.nCells(), Zero)
{}


void Foam::fluidDerivatives::update
(
    const volVectorField& U,
    const volScalarField& p,
    const scalar nu,
    const unsigned needs
)
{
    if (!reported_)
    {
        reported_ = true;
        Info<< "Coupling: fluid derivatives for the force models: "
            << description().c_str() << endl;
    }

    const dimensionedScalar nuD("nu", dimViscosity, nu);
    if (needs & sampleGradP) gradP_ = fvc::grad(p)().primitiveField();
    if (needs & sampleDivTau) divTau_ = fvc::laplacian(nuD, U)().primitiveField();
    if (needs & sampleDUDt)
    {
        DUDt_ = (fvc::ddt(U) + (U & fvc::grad(U)))().primitiveField();
    }
}


Foam::string Foam::fluidDerivatives::description() const
{
    return "OpenFOAM's fvc operators (the case's fvSchemes)";
}
