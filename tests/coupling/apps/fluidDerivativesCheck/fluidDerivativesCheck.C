/*---------------------------------------------------------------------------*\
    fluidDerivativesCheck (test application)

    libcoupling's fluidDerivatives against OpenFOAM's own fvc operators on
    the case's mesh, serial or -parallel: smooth analytic p and U (fixed
    values on every wall, an old-time U that differs), then grad(p),
    laplacian(nu,U) and ddt(U) + (U & grad(U)) both ways (-DUDtOnly: the
    last alone, as addedMass asks). Prints the path
    fluidDerivatives took and, for each field, the largest difference
    relative to the largest magnitude (over all ranks).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fluidDerivatives.H"
#include "particleSample.H"

using namespace Foam;

namespace
{
    vector uOf(const point& x, const scalar L)
    {
        const scalar a = x.x()/L, b = x.y()/L, c = x.z()/L;
        return vector(std::sin(2*a)*std::cos(c) + b*b, a*c + std::cos(3*b), a*a*b - c);
    }

    scalar pOf(const point& x, const scalar L)
    {
        const scalar a = x.x()/L, b = x.y()/L, c = x.z()/L;
        return std::cos(a + 2*b)*std::exp(0.5*c) + a*b*c;
    }

    scalar relDiff(const vectorField& a, const vectorField& b)
    {
        scalar d = 0, m = VSMALL;
        forAll(a, i)
        {
            d = max(d, mag(a[i] - b[i]));
            m = max(m, mag(b[i]));
        }
        reduce(d, maxOp<scalar>());
        reduce(m, maxOp<scalar>());
        return d/m;
    }
}


int main(int argc, char *argv[])
{
    argList::addBoolOption("DUDtOnly", "ask for DU/Dt alone (no laplacian)");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar L = returnReduce(mag(mesh.bounds().span()), maxOp<scalar>());
    const scalar nu = 1.3e-3;

    // Fixed values on every wall (the snGrad of the boundary faces counts);
    // constraint patches (processor) get their own type
    wordList uTypes(mesh.boundary().size(), fixedValueFvPatchVectorField::typeName);
    wordList pTypes(mesh.boundary().size(), fixedValueFvPatchScalarField::typeName);
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh, dimensionedVector(dimVelocity, Zero), uTypes
    );
    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh),
        mesh, dimensionedScalar(sqr(dimVelocity), Zero), pTypes
    );
    forAll(U, c)
    {
        U[c] = uOf(mesh.C()[c], L);
        p[c] = pOf(mesh.C()[c], L);
    }
    forAll(mesh.boundary(), pi)
    {
        if (mesh.boundary()[pi].coupled()) continue;
        const vectorField& Cf = mesh.C().boundaryField()[pi];
        forAll(Cf, i)
        {
            U.boundaryFieldRef()[pi][i] = uOf(Cf[i], L);
            p.boundaryFieldRef()[pi][i] = pOf(Cf[i], L);
        }
    }
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();
    U.oldTime();
    U.oldTime().primitiveFieldRef() = 0.7*U.primitiveField() + vector(0.1, -0.2, 0.3);
    U.oldTime().correctBoundaryConditions();

    const bool DUDtOnly = args.found("DUDtOnly");
    fluidDerivatives fd(mesh);
    fd.update(U, p, nu, DUDtOnly ? sampleDUDt : (sampleGradP | sampleDivTau | sampleDUDt));
    Info<< "path " << fd.description().c_str() << endl;

    const dimensionedScalar nuD("nu", dimViscosity, nu);
    const vectorField DUDt((fvc::ddt(U) + (U & fvc::grad(U)))().primitiveField());
    if (!DUDtOnly)
    {
        const vectorField gradP(fvc::grad(p)().primitiveField());
        const vectorField divTau(fvc::laplacian(nuD, U)().primitiveField());
        Info<< "field gradP diff " << relDiff(fd.gradP(), gradP)
            << " size " << returnReduce(max(mag(gradP)), maxOp<scalar>()) << nl
            << "field divTau diff " << relDiff(fd.divTau(), divTau)
            << " size " << returnReduce(max(mag(divTau)), maxOp<scalar>()) << nl;
    }
    Info<< "field DUDt diff " << relDiff(fd.DUDt(), DUDt)
        << " size " << returnReduce(max(mag(DUDt)), maxOp<scalar>()) << endl;

    Info<< "End" << endl;
    return 0;
}
