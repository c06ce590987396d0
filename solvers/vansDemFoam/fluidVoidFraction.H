// The fluid's void fraction of this CFD step, from the particles' one.
//
// The particles' void fraction (voidfraction) changes in steps: a particle
// inserted by the DEM appears at once, and a big particle's staircase
// (bigParticle) or a particle crossing a face (centre) switches cells in one
// coupling step. Seen as it is by the fluid, d(eps)/dt in the pressure
// equation displaces the fluid of those cells within one CFD step: the
// displaced volume per step, sum(delta eps V), leaves through the outlets,
// independent of deltaT, and its Courant number there is
// sum(delta eps V)/(A_outlet h). Ten 4 mm particles inserted at once into
// cases/bridging drove 53 m/s (Courant 2.7) through the 16 mm throat in the
// next step, and a floating-point exception in the U solve after it.
//
// So the fluid's eps follows the particles' at a bounded rate: each cell
// changes by at most maxVoidFractionChange per CFD step, and a change is
// spread evenly over the CFD steps of its coupling interval. The particle
// side (drag, volume accounting, written voidfraction) keeps the exact eps;
// the volume the fluid still has to displace is printed when the limit acts.
// On a fresh start the particles the first coupling step finds were there at
// the start time: the fluid takes their eps as its initial value (no
// displacement; a frozen bed too). Frozen particles, prescribedFluid and dry
// then take the particles' eps as it is.
{
    const scalarField& eP = voidfraction.primitiveField();
    scalarField& eF = voidfractionFluid.primitiveFieldRef();
    const scalarField& eOld = voidfractionFluid.oldTime().primitiveField();

    if (fluidVoidFractionInitial && coupling.solveFluid())
    {
        fluidVoidFractionInitial = false;
        eF = eP;
        voidfractionFluid.oldTime().primitiveFieldRef() = eP;
        voidfractionFluid.oldTime().correctBoundaryConditions();
        Info<< "Coupling: fluid void fraction initialised from the particles"
            << " of the start time" << nl;
    }
    else if (coupling.mode() != couplingControl::couplingMode::coupled)
    {
        eF = eP;
    }
    else
    {
        const label n = coupling.cfdStepsPerCoupling();
        const label k = (runTime.timeIndex() - runTime.startTimeIndex() - 1) % n;
        const label stepsLeft = n - k;
        const scalar dMax = coupling.maxVoidFractionChange();
        const scalarField& V = mesh.V();

        label nLimited = 0;
        scalar maxWanted = 0;
        scalar toDisplace = 0;      // fluid volume the fluid still holds too much
        scalar toFill = 0;          // fluid volume it still holds too little
        scalar solid = 0;
        forAll(eF, c)
        {
            const scalar want = (eP[c] - eOld[c])/stepsLeft;
            if (mag(want) > dMax)
            {
                eF[c] = eOld[c] + sign(want)*dMax;
                ++nLimited;
                maxWanted = max(maxWanted, mag(want));
            }
            else
            {
                eF[c] = (stepsLeft == 1 ? eP[c] : eOld[c] + want);
            }
            const scalar lag = (eF[c] - eP[c])*V[c];
            if (lag > 0) toDisplace += lag; else toFill -= lag;
            solid += (1 - eP[c])*V[c];
        }
        reduce(nLimited, sumOp<label>());
        if (nLimited)
        {
            reduce(maxWanted, maxOp<scalar>());
            reduce(toDisplace, sumOp<scalar>());
            reduce(toFill, sumOp<scalar>());
            reduce(solid, sumOp<scalar>());
            Info<< "Coupling: fluid void fraction rate-limited in " << nLimited
                << " cells (change wanted up to " << maxWanted
                << " per CFD step, maxVoidFractionChange " << dMax
                << "); the fluid lags the particles by " << toDisplace
                << " m3 to displace and " << toFill << " m3 to fill ("
                << (toDisplace + toFill)/max(solid, VSMALL)
                << " of the particle volume)" << nl;
        }
    }
    voidfractionFluid.correctBoundaryConditions();
}
