// 2. Fluid Courant number of the flux of this step's start (superficial
//    velocity eps U): the momentum equation's explicit parts and the single
//    outer corrector are not stable far above 1. Stops the run above
//    maxCourant with where it happened, instead of the floating-point
//    exception a few steps later.
if (coupling.solveFluid())
{
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi))().primitiveField()
    );
    const scalarField Co(0.5*sumPhi/mesh.V().field()*runTime.deltaTValue());
    const scalar meanCo =
        0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*runTime.deltaTValue();
    const scalar maxCo = gMax(Co);
    Info<< "Courant Number mean: " << meanCo << " max: " << maxCo << endl;
    if (maxCo > coupling.maxCourant())
    {
        const label c = findMax(Co);
        if (c >= 0 && Co[c] == maxCo)
        {
            FatalErrorInFunction
                << "fluid Courant number " << maxCo << " > maxCourant "
                << coupling.maxCourant() << " (constant/couplingProperties)"
                << " at time " << runTime.value() << " s in cell " << c
                << " at " << mesh.C()[c] << " (|U| " << mag(U[c])
                << " m/s, eps " << voidfractionFluid[c] << ", deltaT "
                << runTime.deltaTValue() << " s)" << nl
                << "    Reduce deltaT (with dem.stepsPerCoupling), or"
                << " maxVoidFractionChange if the flow is driven by the"
                << " particles' void fraction" << exit(FatalError);
        }
        returnReduce(true, andOp<bool>());
    }
}
