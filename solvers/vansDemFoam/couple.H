// The coupling step at the start of each coupling interval: particles
// located, eps, forces exchanged, the DEM advanced over the interval; then
// the fluid's void fraction of this CFD step
if (coupling.couplingStep(runTime))
{
    cloud.evolve(voidfraction, U, p, Ksl, KslUs, fExplicit);
    cloud.report();
    responseTime.check(cloud, Ksl, voidfraction);
}
fluidEps.update(voidfraction, cloud.timers());
