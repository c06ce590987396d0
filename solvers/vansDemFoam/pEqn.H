// Pressure equation of the volume-averaged continuity
//   d(eps)/dt + div(epsf phiU) = 0,  phiU = phiHbyA - rAUf pCoeff snGrad(p) |Sf|
// with the body forces (gravity, drag towards Us, explicit reactions) on
// faces, like the buoyancy of buoyantPimpleFoam: no checkerboarding where
// the drag is large. The cell velocity is corrected with cell gradients: the
// face-reconstructed correction (fvc::reconstruct) is inaccurate next to
// outlets and in the tapered cells of gmsh meshes.
{
    const volScalarField rAU("rAU", 1.0/UEqn.A());
    const surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
    const surfaceScalarField epsf("epsf", fvc::interpolate(voidfractionFluid));
    surfaceScalarField pCoeff("pCoeff", epsf);
    if (!formulationA)
    {
        pCoeff = dimensionedScalar("one", dimless, 1.0);
    }

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
    const surfaceScalarField phiForces("phiForces", rAUf*fvc::flux(bodyForce));
    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA) + phiForces);

    // Walls: the pressure gradient that keeps their flux zero
    setSnGrad<fixedFluxPressureFvPatchScalarField>
    (
        p.boundaryFieldRef(),
        (phiHbyA.boundaryField() - (mesh.Sf().boundaryField() & U.boundaryField()))
       /(mesh.magSf().boundaryField()*rAUf.boundaryField()*pCoeff.boundaryField())
    );

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(epsf*pCoeff*rAUf, p)
         ==
            fvc::div(epsf*phiHbyA) + fvc::ddt(voidfractionFluid)
        );

        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve();

        if (pimple.finalNonOrthogonalIter())
        {
            phi = epsf*phiHbyA - pEqn.flux();
            U = HbyA + rAU*(bodyForce - (formulationA ? voidfractionFluid*fvc::grad(p) : fvc::grad(p)));
            U.correctBoundaryConditions();
        }
    }

    // Continuity error of the volume-averaged equation
    const volScalarField contErr(fvc::ddt(voidfractionFluid) + fvc::div(phi));
    const scalar sumLocalContErr = runTime.deltaTValue()
       *mag(contErr)().weightedAverage(mesh.V()).value();
    Info<< "time step continuity errors : sum local = " << sumLocalContErr << endl;
}
