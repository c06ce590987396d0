// Volume-averaged momentum, per unit fluid density. The drag is split into
// its implicit part (Ksl U, in the matrix) and explicit parts; the body
// forces enter the pressure equation on faces (see pEqn.H).
fvVectorMatrix UEqn
(
    fvm::ddt(voidfractionFluid, U)
  + fvm::div(phi, U)
  - fvm::laplacian(voidfractionFluid*nu, U)
  - fvc::div(voidfractionFluid*nu*dev2(T(fvc::grad(U))))
  + fvm::Sp(Ksl, U)
);

UEqn.relax();

// eps g + Ksl Us + reactions of the explicit particle forces, and the mean
// pressure gradient a periodic box cannot hold (meanPressureGradient)
volVectorField bodyForce("bodyForce", voidfractionFluid*g + KslUs + fExplicit);
if (drive.active())
{
    bodyForce += drive.force(voidfractionFluid, U, p, Ksl, KslUs, fExplicit, g);
}

if (pimple.momentumPredictor())
{
    if (formulationA)
    {
        solve(UEqn == bodyForce - voidfractionFluid*fvc::grad(p));
    }
    else
    {
        solve(UEqn == bodyForce - fvc::grad(p));
    }
}
